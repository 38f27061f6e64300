"""Model-based LSPI at the sizes CCSA's options reach on the iCub cup
(50 abstracted states x 2^d discretised feature states, d = 0 .. 3; 6
actions), printed: the tabular evaluation over states (``lspi_model``'s
default) against LSTD-Q with explicit tabular features over (state,
action) pairs, on the same estimated models (tests/learning/test_lspi.py's
``random_model``: counts on a fifth of the pairs, the rest untried and
tied).  Per size: solves per second of each, their ratio, the share of
states where the two policies agree, the share where they differ by a
tie (|Q| equal within 1e-9), and the largest difference in Q.

    python benchmarks/lspi.py [--repeat 3]
"""

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "learning"))
from test_lspi import random_model  # noqa: E402

from drake_curio.learning.lspi import lspi_model, tabular  # noqa: E402

ACTIONS = 6
GAMMA = 0.95


def rate(solve, repeat: int) -> tuple[float, tuple]:
    began = time.perf_counter()
    for _ in range(repeat):
        out = solve()
    return repeat / (time.perf_counter() - began), out


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    print("| states | tabular solves/s | LSTD-Q solves/s | ratio | iterations (tabular, LSTD-Q) | policies agree"
          " | differ by a tie | max abs dQ |")
    print("|---|---|---|---|---|---|---|---|")
    for S in (50, 100, 200, 400):
        P, R = random_model(S, ACTIONS, S, tried=0.2)
        fast_rate, (fast, Q_fast, fast_iterations) = rate(lambda: lspi_model(P, R, GAMMA), args.repeat)
        repeat = args.repeat if S <= 200 else 1
        slow_rate, (slow, Q_slow, slow_iterations) = rate(lambda: lspi_model(P, R, GAMMA, phi=tabular(S, ACTIONS)),
                                                           repeat)
        rows = np.arange(S)
        differ = fast != slow
        tie = differ & np.isclose(Q_fast[rows, fast], Q_fast[rows, slow], rtol=0, atol=1e-9)
        print(f"| {S} | {fast_rate:.1f} | {slow_rate:.2f} | {fast_rate / slow_rate:.0f} | {fast_iterations}, "
              f"{slow_iterations} | {1 - differ.mean():.3f} | {tie.mean():.3f} | {np.abs(Q_fast - Q_slow).max():.1e} |")


if __name__ == "__main__":
    main()
