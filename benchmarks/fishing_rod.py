"""fishing-rod figures, printed (this machine):

1. one cast's real-time factor at the scene's 1 ms step (simulated seconds
   per wall-clock second over random casts, a cast ending when the hook
   reaches the water);
2. the plant's step: the same 60 random actions (no noise) at 0.5, 1, 2 and
   5 ms, each outcome's distance in Y to the 0.5 ms one's, the casts whose
   success differs, and the casts that diverged; and, for scale, the world's
   noise (0.02 rad on the line's initial angles) at 1 ms against no noise;
3. the learner's overhead per action (choose + absorb, no simulation) of
   SAGG-RIAC and SGIM-D with Nelder-Mead at 5000 stored exemplars (a smooth
   stand-in world: the outcome a fixed nonlinear map of the action).

    python benchmarks/fishing_rod.py [--casts N]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from drake_curio.experiments.fishing_rod.world import HOOK, POLICY, FishingRodConfig, FishingRodWorld


def real_time_factor(casts: int) -> None:
    world = FishingRodWorld(FishingRodConfig())
    thetas = np.random.default_rng(0).uniform(size=(casts, POLICY.dim))
    simulated, began = 0.0, time.perf_counter()
    outcomes = []
    for theta in thetas:
        outcomes.append(world.execute(theta))
        simulated += world.simulator.get_context().get_time()  # where the cast stopped
    wall = time.perf_counter() - began
    landed = sum(o.hook is not None for o in outcomes)
    print(f"1. {casts} random casts at 1 ms: real-time factor {simulated / wall:.2f} "
          f"({wall / casts * 1000:.1f} ms per cast, {simulated / casts:.2f} s simulated); "
          f"{landed} landed in Y, {sum(o.diverged for o in outcomes)} diverged")


def time_steps(casts: int = 60) -> None:
    thetas = np.random.default_rng(1).uniform(size=(casts, POLICY.dim))
    results = {}
    for step in (0.0005, 0.001, 0.002, 0.005):
        world = FishingRodWorld(FishingRodConfig(noise=0.0, time_step=step))
        began = time.perf_counter()
        results[step] = ([world.execute(theta) for theta in thetas], time.perf_counter() - began)
    noisy = FishingRodWorld(FishingRodConfig(seed=5))  # the learning runs' world: 1 ms, noise 0.02 rad
    began = time.perf_counter()
    results["noise"] = ([noisy.execute(theta) for theta in thetas], time.perf_counter() - began)
    reference = results[0.0005][0]
    print(f"2. the plant's step, {casts} random actions without noise, against 0.5 ms")
    print(f"{'step':>8s} {'median |dy|':>12s} {'90th pct':>10s} {'max':>8s} {'success differs':>16s} "
          f"{'diverged':>9s} {'ms/cast':>8s}")
    for step, (outcomes, wall) in results.items():
        if step == "noise":
            reference = results[0.001][0]  # the noise's own spread, for scale: 1 ms with noise against 1 ms without
        both = [(a.hook, b.hook) for a, b in zip(outcomes, reference) if a.hook is not None and b.hook is not None]
        d = np.array([np.linalg.norm(a - b) for a, b in both]) if both else np.array([np.nan])
        differs = sum((a.hook is None) != (b.hook is None) for a, b in zip(outcomes, reference))
        name = "1 ms + noise vs 1 ms" if step == "noise" else f"{step * 1000:>6.1f}ms"
        print(f"{name:>8s} {np.median(d):>12.4f} {np.percentile(d, 90):>10.4f} {d.max():>8.4f} "
              f"{differs:>16d} {sum(o.diverged for o in outcomes):>9d} {wall / casts * 1000:>8.1f}")


def learner_overhead(stored: int = 5000, timed: int = 300) -> None:
    from drake_curio.experiments.fishing_rod.experiment import load_teacher
    from drake_curio.experiments.fishing_rod.learner import FishingLearnerConfig
    from drake_curio.learning.sgim import Learner

    mixing = np.random.default_rng(2).normal(size=(POLICY.dim, 2)) / np.sqrt(POLICY.dim)

    def world(theta):
        return np.tanh(2.0 * (theta - 0.5) @ mixing)

    print(f"3. learner overhead per action at {stored} stored exemplars (choose + absorb), ms")
    for algorithm in ("saggriac", "sgim-d"):
        teacher = load_teacher(3) if algorithm == "sgim-d" else None
        learner = Learner(FishingLearnerConfig(algorithm=algorithm), POLICY, {"hook": HOOK}, teacher, seed=0)
        for _ in range(stored):
            decision = learner.choose()
            learner.absorb(decision, {"hook": world(decision.theta)})
        began = time.perf_counter()
        for _ in range(timed):
            decision = learner.choose()
            learner.absorb(decision, {"hook": world(decision.theta)})
        print(f"   {algorithm:>9s}: {(time.perf_counter() - began) / timed * 1000:.2f} ms")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--casts", type=int, default=100)
    args = parser.parse_args()
    real_time_factor(args.casts)
    time_steps()
    learner_overhead()


if __name__ == "__main__":
    main()
