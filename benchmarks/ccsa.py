"""The CCSA agent's cost per action step (act + observe, Curious Dr.
MISFA's iteration and the LSPI solves amortised), printed, on the grid
world of tests/learning/test_ccsa.py with observations of the iCub's size
(2 x 75 x 100 values): before and after its first abstraction is frozen,
at the step counts reached.  Target: under 5 ms at 10 000 steps.

    python benchmarks/ccsa.py [--steps 10000]
"""

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "learning"))
from test_options import MOVES, SIZE, CupGrid  # noqa: E402

from drake_curio.learning.abstraction import AbstractionModule  # noqa: E402
from drake_curio.learning.ccsa import CcsaAgent, CcsaConfig  # noqa: E402
from drake_curio.learning.roc import RocEstimator  # noqa: E402
from drake_curio.learning.sfa import IncSFA  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--steps", type=int, default=10_000)
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    A, B = rng.uniform(size=15_000), rng.uniform(size=15_000)
    world = CupGrid(0)
    agent = CcsaAgent(SIZE * SIZE, len(MOVES), lambda: AbstractionModule(
        IncSFA(whitening_components=20, dtype="float32", random_state=0), RocEstimator(SIZE * SIZE, 1)), CcsaConfig())
    noise = 0.01 * rng.normal(size=(64, 15_000))
    x = (B if world.toppled else A) + noise[0]
    spent, marks = 0.0, {}
    for k in range(1, args.steps + 1):
        s = world.node
        began = time.perf_counter()
        a = agent.act(s, x)
        spent += time.perf_counter() - began
        world.act(a)
        x_next = (B if world.toppled else A) + noise[k % 64]
        began = time.perf_counter()
        agent.observe(s, x, a, world.node, x_next)
        spent += time.perf_counter() - began
        x = x_next
        if k in (1000, 2000, 5000, 10_000):
            marks[k] = (1000 * spent / k, len(agent.misfa.frozen), len(agent.options))
    print("ms per action step (mean up to the step), frozen modules, options")
    for k, (ms, frozen, options) in marks.items():
        print(f"  {k:6d} steps: {ms:6.2f} ms   {frozen} frozen   {options} options")


if __name__ == "__main__":
    main()
