"""Learner overhead per execution (choose + absorb, no environment) against
the size of the episodic memory, and the cost of copying the learner that
the CuriosityController's abstract state implies.

    python benchmarks/learner.py
"""

import copy
import time

import numpy as np

from drake_curio.learning.sgim import Learner, LearnerConfig
from drake_curio.learning.tablet import TASK_SPACES
from drake_curio.runner.learning_run import load_teacher


def filled(algorithm: str, n: int, rng) -> Learner:
    """A learner whose memory holds n executions (a third touching), its
    region trees fed as a run would."""
    learner = Learner(LearnerConfig(algorithm=algorithm), 37, TASK_SPACES, load_teacher(), seed=0)
    for _ in range(n):
        decision = learner.choose() if learner.config.algorithm == "random" else None
        theta = rng.uniform(size=37)
        point = rng.uniform(size=5) if rng.random() < 0.33 else None
        vectors = {s: None if point is None else point[:d] for s, d in TASK_SPACES.items()}
        if decision is None:
            learner.memory.add(theta, vectors)
        else:
            learner.absorb(decision, vectors)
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
