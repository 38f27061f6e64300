"""Learner overhead per execution (choose + absorb, no environment) against
the size of the episodic memory, and the cost of copying the learner that
the CuriosityController's abstract state implies (Drake copies it twice per
event; memory rows and region goals are shared between copies, so a copy
costs O(regions), not O(executions)).

    python benchmarks/learner.py
"""

import copy
import time

import numpy as np

from drake_curio.learning.sgim import Learner, LearnerConfig
from drake_curio.experiments.poppy_tablet.tablet import TASK_SPACES
from drake_curio.experiments.poppy_tablet.experiment import load_teacher


def filled(algorithm: str, n: int, rng) -> Learner:
    """A learner whose memory holds n executions (a third touching) and whose
    region trees hold one goal per goal episode (n / executions_per_goal),
    as after a run of n executions."""
    learner = Learner(LearnerConfig(algorithm=algorithm), 37, TASK_SPACES, load_teacher(), seed=0)
    spaces, strategies = list(TASK_SPACES), learner.config.strategies
    per_goal = learner.config.executions_per_goal
    for i in range(n):
        point = rng.uniform(size=5) if rng.random() < 0.33 else None
        learner.memory.add(rng.uniform(size=37), {s: None if point is None else point[:d] for s, d in TASK_SPACES.items()})
        if i % per_goal == per_goal - 1:
            space = spaces[rng.integers(len(spaces))]
            strategy = strategies[rng.integers(len(strategies))]
            learner.trees[space].add(rng.uniform(size=TASK_SPACES[space]), strategy, -rng.uniform())
    return learner


def main() -> None:
    rng = np.random.default_rng(0)
    print(f"{'algorithm':12s} {'memory':>8s} {'ms per execution':>17s} {'copy ms (x2 per controller event)':>34s}")
    for algorithm in ("sgim-actscl", "saggriac"):
        for n in (1_000, 10_000, 100_000):
            learner = filled(algorithm, n, rng)
            start = time.perf_counter()
            count = 200
            for _ in range(count):
                decision = learner.choose()
                point = rng.uniform(size=5) if rng.random() < 0.33 else None
                learner.absorb(decision, {s: None if point is None else point[:d] for s, d in TASK_SPACES.items()})
            per = 1000 * (time.perf_counter() - start) / count
            start = time.perf_counter()
            copy.deepcopy(learner)
            copied = 1000 * (time.perf_counter() - start)
            print(f"{algorithm:12s} {n:8d} {per:17.2f} {copied:34.1f}")


if __name__ == "__main__":
    main()
