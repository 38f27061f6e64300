"""planar-arm figures, printed (this machine):

1. learner cost per iteration (choose + absorb, without the arm) of SAGG-RIAC
   and random goal babbling with 1k, 5k and 50k executions stored, beside a
   plain numpy nearest-neighbour query over the same number of points;
2. the dynamic mode (Drake plant, PD, 1 ms) against the closed form on the
   same 50 joint configurations: hand distance, and executions per second;
3. Nelder-Mead as the learner runs it (learning.models.nelder_mead) against
   scipy.optimize.minimize on the same SAGG-RIAC problems: time per call
   (interleaved, so load on the machine affects both) and equal results.

    python benchmarks/planar_arm.py
"""

from __future__ import annotations

import time

import numpy as np

from drake_curio.experiments.planar_arm.arm import MAX_ANGLE, PlanarArm, PlanarArmConfig, hand_position
from drake_curio.experiments.planar_arm.experiment import EXPERIMENT
from drake_curio.learning.sgim import Learner, LearnerConfig


def filled(algorithm: str, n: int, seed: int = 0) -> tuple[Learner, PlanarArm]:
    """A learner after n executions of its own on the closed-form arm."""
    config = PlanarArmConfig()
    policy_space, task_spaces = EXPERIMENT.spaces(config)
    learner = Learner(LearnerConfig(algorithm=algorithm), policy_space, task_spaces, seed=seed)
    arm = PlanarArm(config)
    for _ in range(n):
        decision = learner.choose()
        learner.absorb(decision, {"hand": arm.execute(decision.theta)})
    return learner, arm


def learner_cost() -> None:
    print("1. learner cost per iteration (choose + absorb), ms")
    print(f"{'stored':>8s} {'saggriac':>10s} {'random-goal':>12s} {'numpy NN query':>15s}")
    rng = np.random.default_rng(1)
    cache = {}
    for n in (1_000, 5_000, 50_000):
        row = []
        for algorithm in ("saggriac", "random-goal"):
            if (algorithm, n) not in cache:
                cache[algorithm, n] = filled(algorithm, n)
            learner, arm = cache[algorithm, n]
            outcomes = [arm.execute(rng.uniform(-MAX_ANGLE, MAX_ANGLE, 3)) for _ in range(300)]
            start = time.perf_counter()
            for outcome in outcomes:
                learner.absorb(learner.choose(), {"hand": outcome})
            row.append(1000 * (time.perf_counter() - start) / len(outcomes))
        points, query = rng.uniform(size=(n, 2)), rng.uniform(size=2)
        start = time.perf_counter()
        for _ in range(300):
            int(np.argmin(((points - query) ** 2).sum(axis=1)))
        numpy_ms = 1000 * (time.perf_counter() - start) / 300
        print(f"{n:8d} {row[0]:10.3f} {row[1]:12.3f} {numpy_ms:15.3f}")


def dynamic_against_closed_form() -> None:
    print("2. dynamic mode (MultibodyPlant, PD, 1 ms, 1.5 s per execution) against the closed form, no noise")
    angles = np.random.default_rng(2).uniform(-MAX_ANGLE, MAX_ANGLE, size=(50, 3))
    dynamic, closed = PlanarArm(PlanarArmConfig(mode="dynamic", noise=0.0)), PlanarArm(PlanarArmConfig(noise=0.0))
    start = time.perf_counter()
    reached = np.array([dynamic.execute(a) for a in angles])
    dynamic_rate = len(angles) / (time.perf_counter() - start)
    start = time.perf_counter()
    for _ in range(20):
        for a in angles:
            closed.execute(a)
    closed_rate = 20 * len(angles) / (time.perf_counter() - start)
    distance = np.linalg.norm(reached - hand_position(angles), axis=1)
    print(f"   hand distance (m): median {np.median(distance):.2e}, max {distance.max():.2e} "
          f"(observation noise 2e-02)")
    print(f"   executions/s: dynamic {dynamic_rate:.1f}, kinematic {closed_rate:.0f}")


def nelder_mead_against_scipy() -> None:
    from scipy.optimize import minimize

    from drake_curio.learning import models

    learner, _ = filled("saggriac", 2000)
    rng = np.random.default_rng(3)
    problems = []
    for _ in range(200):
        goal = learner.task_spaces["hand"].to_unit(rng.uniform((0.2, -0.8), (1.0, 0.8)))
        guess = models.inverse_nearest(learner.memory, "hand", goal)[0]
        problems.append((models.LocalLinearModel(learner.memory, "hand", guess), goal))
    captured = {}

    def scipy_nelder_mead(objective, simplex, maxfev, xatol, fatol):
        captured["objective"] = objective
        return minimize(objective, simplex[0], method="Nelder-Mead", options={
            "maxfev": maxfev, "initial_simplex": simplex, "xatol": xatol, "fatol": fatol}).x

    ours = theirs = 0.0
    same = 0
    for model, goal in problems:
        start = time.perf_counter()
        a = models.optimise_towards(model, goal)
        ours += time.perf_counter() - start
        real, models.nelder_mead = models.nelder_mead, scipy_nelder_mead
        try:
            start = time.perf_counter()
            b = models.optimise_towards(model, goal)
            theirs += time.perf_counter() - start
        finally:
            models.nelder_mead = real
        same += bool(np.array_equal(a, b))
    print(f"3. Nelder-Mead per call: ours {1000 * ours / len(problems):.3f} ms, scipy {1000 * theirs / len(problems):.3f} ms "
          f"(ratio {theirs / ours:.2f}); identical results on {same} of {len(problems)} problems")


if __name__ == "__main__":
    learner_cost()
    dynamic_against_closed_form()
    nelder_mead_against_scipy()
