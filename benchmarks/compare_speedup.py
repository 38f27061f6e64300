"""``drake-curio compare --jobs 2`` against ``--jobs 1`` on a planar-arm grid,
printed: the wall-clock speed-up of the local executor on this machine.

The grid is 4 jobs (random-goal and saggriac, seeds 0 and 1) of
``--episodes`` executions each, kinematic mode; each of ``--repeats`` rounds
runs ``--jobs 1`` and ``--jobs 2`` one after the other (in alternating
order), each into a new directory.  The ceiling is set by what the jobs
share: process start-up and the two cores' memory bandwidth.

    python benchmarks/compare_speedup.py [--episodes 3000] [--repeats 3]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def grid(jobs: int, episodes: int, out: Path) -> float:
    began = time.perf_counter()
    subprocess.run([sys.executable, "-m", "drake_curio.cli", "compare", "planar-arm", "--algorithms",
                    "random-goal,saggriac", "--seeds", "2", "--episodes", str(episodes), "--eval-every",
                    str(episodes), "--jobs", str(jobs), "--out", str(out)], check=True, capture_output=True)
    return time.perf_counter() - began


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--episodes", type=int, default=3000)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    ratios, seconds = [], {1: [], 2: []}
    with tempfile.TemporaryDirectory() as scratch:
        for k in range(args.repeats):
            order = (1, 2) if k % 2 == 0 else (2, 1)
            took = {jobs: grid(jobs, args.episodes, Path(scratch) / f"r{k}-j{jobs}") for jobs in order}
            for jobs in (1, 2):
                seconds[jobs].append(took[jobs])
            ratios.append(took[1] / took[2])
            print(f"round {k}: --jobs 1 {took[1]:.1f} s, --jobs 2 {took[2]:.1f} s, speed-up {ratios[-1]:.2f}", flush=True)
    print(f"speed-up of --jobs 2 over --jobs 1: median {statistics.median(ratios):.2f} "
          f"(rounds {', '.join(f'{r:.2f}' for r in ratios)}); "
          f"median seconds {statistics.median(seconds[1]):.1f} and {statistics.median(seconds[2]):.1f}")


if __name__ == "__main__":
    main()
