"""Learning curves of the planar-arm learners, printed (this machine): the
reference library's protocol on its own arm, so that the table stands beside
its numbers (benchmarks/peers/explauto_arm.py prints the peer's on the same
goals).

For each chain length (3 and 7 joints of segment ratio 3 and 1.5: the
reference library's low- and mid-dimensional arms; 15 joints of ratio 1.5;
the library's high-dimensional arm has 50 joints of +-15 deg, outside this
experiment's task-space box),
observation noise (0 and 0.02) and learner,
``--seeds`` runs of ``--iterations`` executions on the closed-form arm; after
1000 and after the last execution, each of two goal sets is evaluated in
exploit mode: the learner's best policy for the goal (the nearest-neighbour
inverse model) executed without noise, mean distance from the hand to the
goal.

``peer goals``       1000 hand positions of joint angles drawn uniformly
                     (default_rng(12345)), as the peer script draws them;
``reachable goals``  the experiment's 200 goals spread evenly over the
                     reachable area (drake_curio.experiments.planar_arm).

Learners: ``random`` (motor babbling), ``random-goal`` (random goal
babbling), ``saggriac`` with the Nelder-Mead optimiser (seed 003 Sec.
III-B.2) and with the closed-form trust-region step, each with one and with
five executions per goal.  Also printed: the learner's cost per iteration
(choose + absorb, the arm excluded), mean over the run.

    python benchmarks/planar_arm_learners.py [--joints 3 7] [--seeds 3] [--iterations 5000] [--processes 2]
"""

from __future__ import annotations

import argparse
import itertools
import multiprocessing
import time

import numpy as np

from drake_curio.experiments.planar_arm.arm import MAX_ANGLE, PlanarArm, PlanarArmConfig, hand_position, segment_lengths
from drake_curio.experiments.planar_arm.experiment import EXPERIMENT, test_goals
from drake_curio.learning.sgim import Learner, LearnerConfig

LEARNERS = {
    "random": {"algorithm": "random"},
    "random-goal": {"algorithm": "random-goal", "optimiser": "nelder-mead", "executions_per_goal": 5},
    "saggriac NM x5": {"algorithm": "saggriac", "optimiser": "nelder-mead", "executions_per_goal": 5},
    "saggriac NM x1": {"algorithm": "saggriac", "optimiser": "nelder-mead", "executions_per_goal": 1},
    "saggriac TR x5": {"algorithm": "saggriac", "optimiser": "trust-region", "executions_per_goal": 5},
    "saggriac TR x1": {"algorithm": "saggriac", "optimiser": "trust-region", "executions_per_goal": 1},
}
"""Each learner's parameters written out (``random-goal``: Nelder-Mead, five
executions per goal), so the table does not move with the defaults."""
CHECKPOINTS = (1000,)


ARMS = {3: 3.0, 7: 1.5, 15: 1.5}
"""Chain length -> segment ratio: the reference library's low- and
mid-dimensional arms, and a 15-joint arm of the mid-dimensional arm's ratio
(benchmarks/peers/explauto_arm.py adds it to the peer as ``fifteen_joints``);
other lengths use ratio 3."""


def peer_goals(joints: int, n: int = 1000) -> np.ndarray:
    angles = np.random.default_rng(12345).uniform(-MAX_ANGLE, MAX_ANGLE, size=(n, joints))
    return hand_position(angles, segment_lengths(joints, ARMS.get(joints, 3.0)))


def exploit_error(learner: Learner, goals: np.ndarray, joints: int) -> float:
    lengths, errors = segment_lengths(joints, ARMS.get(joints, 3.0)), []
    for goal in goals:
        theta = learner.best_policy("hand", goal)
        theta = np.zeros(joints) if theta is None else np.clip(theta, -MAX_ANGLE, MAX_ANGLE)
        errors.append(np.linalg.norm(hand_position(theta, lengths) - goal))
    return float(np.mean(errors))


def one_run(job) -> dict:
    joints, noise, name, seed, iterations = job
    config = PlanarArmConfig(noise=noise, joints=joints, length_ratio=ARMS.get(joints, 3.0), seed=seed)
    policy_space, task_spaces = EXPERIMENT.spaces(config)
    learner = Learner(LearnerConfig(**LEARNERS[name]), policy_space, task_spaces, seed=(seed, 1))
    arm = PlanarArm(config)
    goal_sets = {"peer": peer_goals(joints), "reachable": test_goals(joints, config.length_ratio)}
    result, spent = {}, 0.0
    for n in range(1, iterations + 1):
        began = time.perf_counter()
        decision = learner.choose()
        spent += time.perf_counter() - began
        hand = arm.execute(decision.theta)
        began = time.perf_counter()
        learner.absorb(decision, {"hand": hand})
        spent += time.perf_counter() - began
        if n in CHECKPOINTS or n == iterations:
            for goals_name, goals in goal_sets.items():
                result[goals_name, n] = exploit_error(learner, goals, joints)
    result["ms"] = 1000 * spent / iterations
    return {"job": job, **{f"{k[0]}@{k[1]}" if isinstance(k, tuple) else k: v for k, v in result.items()}}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--joints", type=int, nargs="+", default=[3, 7, 15])
    parser.add_argument("--noise", type=float, nargs="+", default=[0.0, 0.02])
    parser.add_argument("--learners", nargs="+", default=list(LEARNERS), choices=list(LEARNERS))
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--iterations", type=int, default=5000)
    parser.add_argument("--processes", type=int, default=2)
    args = parser.parse_args()
    jobs = list(itertools.product(args.joints, args.noise, args.learners, range(args.seeds), [args.iterations]))
    with multiprocessing.get_context("spawn").Pool(args.processes) as pool:
        results = pool.map(one_run, jobs, chunksize=1)
    keys = [f"{goals}@{n}" for goals in ("peer", "reachable") for n in (*CHECKPOINTS, args.iterations)]
    print(f"exploit-mode error (world units), mean ± std over {args.seeds} seeds; per seed in brackets; "
          f"learner ms per iteration")
    print(f"{'joints':>6s} {'noise':>5s} {'learner':16s} " + " ".join(f"{k:>24s}" for k in keys) + f" {'ms/it':>6s}")
    for joints, noise, name in itertools.product(args.joints, args.noise, args.learners):
        rows = [r for r in results if r["job"][:3] == (joints, noise, name)]
        cells = []
        for key in keys:
            values = np.array([r[key] for r in rows])
            cells.append(f"{values.mean():.4f} ± {values.std(ddof=1) if len(values) > 1 else 0:.4f}")
        ms = np.mean([r["ms"] for r in rows])
        print(f"{joints:6d} {noise:5.2f} {name:16s} " + " ".join(f"{c:>24s}" for c in cells) + f" {ms:6.2f}")
        print(f"{'':30s}" + " ".join(f"{'[' + ' '.join(f'{r[k]:.3f}' for r in rows) + ']':>24s}" for k in keys[-1:]))


if __name__ == "__main__":
    main()
