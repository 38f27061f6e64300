"""drake_curio's planar-arm learners and the field's reference library
(explauto) side by side on explauto's own arm, in one process, interleaved
step by step, printed: the tables of docs/results/planar-arm-peers.md.

explauto no longer installs or imports on Python 3.11 with NumPy 2; this
script neither fetches nor patches it.  Give the path of a checkout made to
import (docs/results/planar-arm-peers.md lists the changes it needs) with
``--explauto PATH`` or EXPLAUTO_PATH; without one only drake_curio's
learners run.

Arms: explauto's ``low_dimensional`` (3 joints, segment ratio 3) and
``mid_dimensional`` (7 joints, ratio 1.5) simple arms, and ``fifteen_joints``
(15 joints of the mid-dimensional arm's ratio, range and box, added to the
library's table of configurations at run time); joints within +-60 deg; the
hand observed with Gaussian noise of ``--noise`` (0, and the library's 0.02).

Learners (``LEARNERS``): motor babbling, random goal babbling and SAGG-RIAC
of each library -- explauto's own agent loop (produce / perceive) with its
default nearest-neighbour sensorimotor model (the nearest stored command
plus Gaussian noise of 0.1 x the motor range, clipped) and its "random" or
"tree" (SAGG-RIAC) interest model; drake_curio's Learner with each of the
autonomous strategy's optimisers (``gaussian`` with the experiment's
parameters and with explauto's 0.1, ``trust-region``, ``nelder-mead``), one
execution per goal.  Every learner of a (arm, noise,
seed) job makes one execution in turn, so a load on the machine falls on
all alike; the learner's CPU time (time.process_time, choose + absorb or
produce + perceive, the arm excluded) is summed per learner.  explauto's
global random state is kept per learner, so each runs as it would alone.

Evaluation, after 250, 500 and every 1000 executions, in exploit mode: for each goal the
learner's inverse model (the stored policy whose outcome is nearest the
goal), clipped to the joint limits and executed without noise; the mean
distance from the hand to the goal.  Two goal sets:

``motor``  1000 hand positions of joint angles drawn uniformly
           (default_rng(12345)): motor babbling's own distribution;
``area``   200 goals spread evenly over the reachable area: the planar-arm
           experiment's test goals (drake_curio.experiments.planar_arm),
           which a goal-babbling learner exists for.

``--held-out`` runs seeds 100, 101, ... against another draw of the area
goals (default_rng(100 + k) for seed 100 + k, the reachable set from other
joint angles): the runs the defaults were chosen on, kept apart from the
reported seeds 0 .. K-1 and goals.

    python benchmarks/peers/explauto_arm.py --explauto PATH [--seeds 5] [--iterations 5000] [--json F] [--figure F]
"""

from __future__ import annotations

import argparse
import copy
import itertools
import json
import os
import random
import sys
import time
from pathlib import Path

import numpy as np

from drake_curio.experiments.planar_arm.arm import (
    MAX_ANGLE, PlanarArm, PlanarArmConfig, hand_position, segment_lengths,
)
from drake_curio.experiments.planar_arm.experiment import EXPERIMENT, test_goals
from drake_curio.learning.sgim import Learner, LearnerConfig

ARMS = {3: ("low_dimensional", 3.0), 7: ("mid_dimensional", 1.5), 15: ("fifteen_joints", 1.5)}
"""Joints -> explauto's configuration and the segment ratio."""
OURS = {
    "motor babbling": {"algorithm": "random"},
    "random goal": {"algorithm": "random-goal", "optimiser": "gaussian", "exploration_std": 0.15},
    "SAGG-RIAC gaussian": {"algorithm": "saggriac", "optimiser": "gaussian", "exploration_std": 0.15, "p_random": 0.2},
    "SAGG-RIAC gaussian 0.1": {"algorithm": "saggriac", "optimiser": "gaussian", "exploration_std": 0.1, "p_random": 0.1},
    "SAGG-RIAC trust-region": {"algorithm": "saggriac", "optimiser": "trust-region", "p_random": 0.1},
    "SAGG-RIAC nelder-mead": {"algorithm": "saggriac", "optimiser": "nelder-mead", "p_random": 0.1},
}
"""drake_curio's learners, their parameters written out (one execution per
goal, as explauto's agent), so the tables do not move with the defaults:
``SAGG-RIAC gaussian`` is the planar-arm experiment's (ArmLearnerConfig),
``SAGG-RIAC gaussian 0.1`` explores with explauto's amplitude and the shared
learner's goal choice, the other two are the former optimisers."""
THEIRS = {"motor babbling": ("motor", "random"), "random goal": ("goal", "random"), "SAGG-RIAC": ("goal", "tree")}
"""explauto's learners: babbling mode and interest model."""
EVERY = 1000
EARLY = (250, 500)
"""Evaluated after these executions and every EVERY."""


def motor_goals(joints: int, n: int = 1000) -> np.ndarray:
    angles = np.random.default_rng(12345).uniform(-MAX_ANGLE, MAX_ANGLE, size=(n, joints))
    return hand_position(angles, segment_lengths(joints, ARMS[joints][1]))


class Ours:
    def __init__(self, parameters: dict, joints: int, noise: float, seed: int):
        config = PlanarArmConfig(noise=noise, joints=joints, length_ratio=ARMS[joints][1], seed=seed)
        policy_space, task_spaces = EXPERIMENT.spaces(config)
        self.learner = Learner(LearnerConfig(**{"executions_per_goal": 1, **parameters}), policy_space, task_spaces,
                               seed=(seed, 1))
        self.arm, self.cpu = PlanarArm(config), 0.0

    def step(self) -> None:
        began = time.process_time()
        decision = self.learner.choose()
        self.cpu += time.process_time() - began
        hand = self.arm.execute(decision.theta)
        began = time.process_time()
        self.learner.absorb(decision, {"hand": hand})
        self.cpu += time.process_time() - began

    def policy(self, goal) -> np.ndarray:
        theta = self.learner.best_policy("hand", goal)
        return np.zeros(self.arm.config.joints) if theta is None else theta


class Theirs:
    def __init__(self, modes: tuple[str, str], joints: int, noise: float, seed: int):
        from explauto.experiment import Experiment, make_settings

        np.random.seed(seed)
        random.seed(seed)
        babbling, interest = modes
        experiment = Experiment.from_settings(make_settings(
            environment="simple_arm", environment_config=ARMS[joints][0], babbling_mode=babbling,
            interest_model=interest, sensorimotor_model="nearest_neighbor"))
        self.env, self.agent = experiment.env, experiment.ag
        self.env.noise = noise
        self.lower, self.upper = np.asarray(self.env.conf.m_mins), np.asarray(self.env.conf.m_maxs)
        self.cpu = 0.0
        self._state = (np.random.get_state(), random.getstate())

    def step(self) -> None:
        np.random.set_state(self._state[0])
        random.setstate(self._state[1])
        began = time.process_time()
        command = self.agent.produce()
        self.cpu += time.process_time() - began
        observed = self.env.update(command)
        began = time.process_time()
        self.agent.perceive(observed)
        self.cpu += time.process_time() - began
        self._state = (np.random.get_state(), random.getstate())

    def policy(self, goal) -> np.ndarray:
        model = self.agent.sensorimotor_model
        mode, model.mode = model.mode, "exploit"
        theta = np.ravel(model.inverse_prediction(goal))
        model.mode = mode
        return theta


def exploit_error(learner, goals: np.ndarray, joints: int) -> float:
    lengths = segment_lengths(joints, ARMS[joints][1])
    policies = np.array([np.clip(learner.policy(goal), -MAX_ANGLE, MAX_ANGLE) for goal in goals])
    return float(np.mean(np.linalg.norm(hand_position(policies, lengths) - goals, axis=1)))


def one_job(joints: int, noise: float, seed: int, iterations: int, held_out: bool, with_theirs: bool,
            ours: dict[str, dict]) -> list[dict]:
    """Every learner on one (arm, noise, seed), interleaved step by step."""
    goal_sets = {"motor": motor_goals(joints), "area": test_goals(joints, ARMS[joints][1], seed if held_out else None)}
    learners = {("drake_curio", name): Ours(parameters, joints, noise, seed) for name, parameters in ours.items()}
    if with_theirs:
        sampling = _tree_sampling()
        pristine = copy.deepcopy(sampling)
        learners.update({("explauto", name): Theirs(modes, joints, noise, seed) for name, modes in THEIRS.items()})
    curves = {key: {goals: [] for goals in goal_sets} for key in learners}
    for n in range(1, iterations + 1):
        for learner in learners.values():
            learner.step()
        if n % EVERY == 0 or n == iterations or n in EARLY:
            for key, learner in learners.items():
                for goals_name, goals in goal_sets.items():
                    curves[key][goals_name].append(exploit_error(learner, goals, joints))
    if with_theirs:
        sampling.clear()  # explauto changes its default tree configuration in place on one path
        sampling.update(pristine)
    return [{"library": library, "learner": name, "joints": joints, "noise": noise, "seed": seed,
             "ms": 1000 * learners[library, name].cpu / iterations, "at": checkpoints(iterations), **curves[library, name]}
            for library, name in learners]


def checkpoints(iterations: int) -> list[int]:
    """The executions after which a job evaluates."""
    return [n for n in range(1, iterations + 1) if n % EVERY == 0 or n == iterations or n in EARLY]


def _tree_sampling() -> dict:
    from explauto.interest_model import interest_models

    return interest_models["tree"][1]["default"]["sampling_mode"]


def add_fifteen_joints() -> None:
    """The 15-joint arm in the library's own configuration table: the
    mid-dimensional arm's joint range, box, ratio and noise, 15 joints."""
    from explauto.environment import simple_arm

    mid = simple_arm.configurations["mid_dimensional"]
    simple_arm.configurations["fifteen_joints"] = simple_arm.make_arm_config(
        15, float(mid["m_maxs"][0]), mid["s_mins"], mid["s_maxs"], mid["length_ratio"], mid["noise"])


def spread(values) -> str:
    values = np.asarray(values)
    return f"{values.mean():.4f} ± {values.std(ddof=1) if len(values) > 1 else 0.0:.4f}"


def runs_of(rows: list[dict], library: str, name: str, joints: int, noise: float) -> list[dict]:
    """The runs of one learner on one arm and noise, by seed."""
    return sorted((r for r in rows if (r["library"], r["learner"], r["joints"], r["noise"]) == (library, name, joints, noise)),
                  key=lambda r: r["seed"])


COMPARED = (("explauto", "SAGG-RIAC"), ("drake_curio", "motor babbling"), ("explauto", "motor babbling"),
            ("drake_curio", "SAGG-RIAC trust-region"))
"""What drake_curio's SAGG-RIAC is paired with, seed by seed."""


def print_tables(rows: list[dict], iterations: int) -> None:
    keys = sorted({(r["library"], r["learner"]) for r in rows}, key=lambda k: (k[0] != "drake_curio", k[1]))
    cases = sorted({(r["joints"], r["noise"]) for r in rows})
    for goals_name in ("area", "motor"):
        print(f"\nexploit-mode error at {iterations} executions on the {goals_name} goals (world units), "
              f"mean ± std over seeds [per seed]; learner CPU ms per execution")
        for (joints, noise), (library, name) in itertools.product(cases, keys):
            mine = runs_of(rows, library, name, joints, noise)
            if mine:
                final = [r[goals_name][-1] for r in mine]
                print(f"{joints:3d} {noise:5.2f} {library:11s} {name:24s} {spread(final):>16s} "
                      f"[{' '.join(f'{v:.4f}' for v in final)}] {np.mean([r['ms'] for r in mine]):6.3f} ms")
    print("\npaired per seed, area goals: drake_curio's SAGG-RIAC gaussian against each, the seeds it is below")
    for joints, noise in cases:
        ours = {r["seed"]: r["area"][-1] for r in runs_of(rows, "drake_curio", "SAGG-RIAC gaussian", joints, noise)}
        for library, name in COMPARED:
            other = {r["seed"]: r["area"][-1] for r in runs_of(rows, library, name, joints, noise)}
            seeds = sorted(set(ours) & set(other))
            if seeds:
                below = sum(ours[s] < other[s] for s in seeds)
                ratio = np.mean([ours[s] / other[s] for s in seeds])
                print(f"{joints:3d} {noise:5.2f} vs {library} {name:24s} below on {below} of {len(seeds)} seeds, "
                      f"mean ratio {ratio:.3f}")


STYLES = {("drake_curio", "SAGG-RIAC gaussian"): ("C0", "-"), ("drake_curio", "SAGG-RIAC gaussian 0.1"): ("C9", "-"),
          ("drake_curio", "SAGG-RIAC trust-region"): ("C1", "-"), ("drake_curio", "SAGG-RIAC nelder-mead"): ("C4", "-"),
          ("drake_curio", "motor babbling"): ("C2", "-"), ("drake_curio", "random goal"): ("C5", "-"),
          ("explauto", "SAGG-RIAC"): ("C3", "--"), ("explauto", "motor babbling"): ("C2", "--"),
          ("explauto", "random goal"): ("C5", "--")}


def figure(rows: list[dict], path: Path) -> None:
    """Learning curves on the area goals: one panel per arm and noise, each
    learner's mean thick and its single runs faint."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cases = sorted({(r["joints"], r["noise"]) for r in rows})
    noises = sorted({n for _, n in cases})
    arms = sorted({j for j, _ in cases})
    fig, axes = plt.subplots(len(noises), len(arms), figsize=(4.2 * len(arms), 3.4 * len(noises)), squeeze=False)
    for (joints, noise) in cases:
        ax = axes[noises.index(noise)][arms.index(joints)]
        for (library, name), (colour, line) in STYLES.items():
            mine = runs_of(rows, library, name, joints, noise)
            if not mine:
                continue
            curves = np.array([r["area"] for r in mine])
            x = mine[0]["at"]
            for curve in curves:
                ax.plot(x, curve, color=colour, linestyle=line, alpha=0.2, linewidth=0.8)
            ax.plot(x, curves.mean(axis=0), color=colour, linestyle=line, linewidth=2, label=f"{library} {name}")
        ax.set_yscale("log")
        ax.set_title(f"{joints} joints, noise {noise:g}")
        ax.set_xlabel("executions")
        ax.set_ylabel("error on the area goals")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--explauto", default=os.environ.get("EXPLAUTO_PATH"), help="a checkout that imports")
    parser.add_argument("--joints", type=int, nargs="+", default=list(ARMS), choices=list(ARMS))
    parser.add_argument("--noise", type=float, nargs="+", default=[0.0, 0.02])
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--iterations", type=int, default=5000)
    parser.add_argument("--held-out", action="store_true", help="seeds 100.. on a held-out draw of the area goals")
    parser.add_argument("--learner", action="append", default=[], metavar="NAME=JSON",
                        help='another drake_curio learner, e.g. x5=\'{"algorithm": "saggriac", "executions_per_goal": 5}\'')
    parser.add_argument("--only", nargs="+", help="run only these of drake_curio's learners, and not explauto's")
    parser.add_argument("--json", type=Path, help="also write every run's curves here (not overwritten)")
    parser.add_argument("--figure", type=Path, help="also draw the area goals' learning curves here")
    args = parser.parse_args()
    for path in (args.json, args.figure):
        if path is not None and path.exists():
            parser.error(f"{path} exists; not overwritten")
    ours = dict(OURS)
    for spec in args.learner:
        name, _, parameters = spec.partition("=")
        try:
            ours[name] = dict(json.loads(parameters))
            LearnerConfig(**ours[name])
        except (ValueError, TypeError) as error:
            parser.error(f"--learner {spec!r}: {error}")
    if args.only:
        if unknown := sorted(set(args.only) - set(ours)):
            parser.error(f"--only names unknown learners {unknown}; known: {', '.join(ours)}")
        ours = {name: ours[name] for name in args.only}
    with_theirs = not args.only
    if args.explauto and with_theirs:
        sys.path.insert(0, args.explauto)
    try:
        if with_theirs:
            import explauto  # noqa: F401

            add_fifteen_joints()
    except Exception as error:  # absent, or a checkout that does not import here
        with_theirs = False
        print(f"explauto is not importable here ({type(error).__name__}: {error}); drake_curio's learners only. "
              f"Give a checkout that imports with --explauto PATH (docs/results/planar-arm-peers.md).")
    first = 100 if args.held_out else 0
    rows = []
    for joints, noise, seed in itertools.product(args.joints, args.noise, range(first, first + args.seeds)):
        began = time.perf_counter()
        rows += one_job(joints, noise, seed, args.iterations, args.held_out, with_theirs, ours)
        print(f"# {joints} joints, noise {noise:g}, seed {seed}: {time.perf_counter() - began:.0f} s", flush=True)
    print_tables(rows, args.iterations)
    if args.json:
        args.json.write_text(json.dumps({"held_out": args.held_out, "iterations": args.iterations, "rows": rows}))
    if args.figure:
        figure(rows, args.figure)
    return 0


if __name__ == "__main__":
    sys.exit(main())
