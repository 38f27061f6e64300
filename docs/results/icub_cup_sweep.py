"""The sweep of seed 002's garbled parameters that change what the CCSA
agent does (docs/results/icub-cup.md, "The source's numbers"): the
freeze and gate threshold delta in {0.2, 0.3, 0.02, 0.03}, the option
duration and error window tau in {20, 30} (one value for both roles) and
IncSFA's MCA rate in {0.1, 0.01} (``--deltas``, ``--taus``,
``--mca-rates`` choose among them), at most ``--components`` whitened
components (the source's "about 10"); one CCSA run of ``--steps`` in the fast
mode per reading, at a seed not used for the reported runs (default 10),
then per run the world's events and each frozen abstraction's encoding
(:mod:`drake_curio.experiments.icub_cup.analysis`), printed.  Runs that
exist under ``--out`` are read, not run again.

    python docs/results/icub_cup_sweep.py [--steps 5000] [--seed 10] [--jobs 2] [--out runs/icub-cup-sweep]
        [--components 10] [--deltas 0.2,0.3,0.02,0.03] [--taus 20,30] [--mca-rates 0.1,0.01]
"""

import argparse
import itertools
import json
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from drake_curio.experiments.icub_cup.analysis import frozen_encodings, world_events
from drake_curio.runner.runs import load_run

DELTAS = (0.2, 0.3, 0.02, 0.03)
TAUS = (20, 30)
MCA_RATES = (0.1, 0.01)


def run(out: Path, steps: int, seed: int, components: int, delta: float, tau: int, mca: float) -> Path:
    directory = out / f"K{components}-delta{delta:g}-tau{tau}-mca{mca:g}"
    if not (directory / "checkpoint.npz").exists():
        directory.parent.mkdir(parents=True, exist_ok=True)
        config = directory.parent / f"{directory.name}.json"
        config.write_text(json.dumps({"learner": {"delta": delta, "tau": tau, "window": tau, "mca_rate": mca,
                                                  "whitening_components": components}}))
        subprocess.run([sys.executable, "-m", "drake_curio.cli", "run", "icub-cup", "--algorithm", "ccsa", "--mode",
                        "fast", "--steps", str(steps), "--seed", str(seed), "--config", str(config),
                        "--out", str(directory)], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return directory


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--steps", type=int, default=5000)
    parser.add_argument("--seed", type=int, default=10)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--out", type=Path, default=Path("runs/icub-cup-sweep"))
    parser.add_argument("--components", type=int, default=10)
    parser.add_argument("--deltas", default=",".join(map(str, DELTAS)))
    parser.add_argument("--taus", default=",".join(map(str, TAUS)))
    parser.add_argument("--mca-rates", default=",".join(map(str, MCA_RATES)))
    args = parser.parse_args()
    grid = list(itertools.product(*(tuple(kind(v) for v in values.split(","))
                                    for kind, values in ((float, args.deltas), (int, args.taus), (float, args.mca_rates)))))
    with ThreadPoolExecutor(args.jobs) as pool:
        directories = list(pool.map(lambda p: run(args.out, args.steps, args.seed, args.components, *p), grid))
    print(f"CCSA, fast mode, {args.steps} steps, seed {args.seed}, at most {args.components} whitened components")
    print(f"{'delta':>6s} {'tau':>4s} {'mca':>5s} | {'falls':>5s} {'grasps':>6s} {'placed':>6s} | frozen abstractions: "
          f"step (|r| cup down within nodes; hand column)")
    for (delta, tau, mca), directory in zip(grid, directories):
        records = load_run(directory)["episodes"]
        counts, frozen = world_events(records), frozen_encodings(records)
        modules = "; ".join(f"{e['step']} ({e['r down within nodes']:.2f}; {e['r column']:.2f})" for e in frozen)
        print(f"{delta:6g} {tau:4d} {mca:5g} | {counts['falls']:5d} {counts['grasps']:6d} {counts['placed']:6d} | "
              f"{modules or 'none'}")


if __name__ == "__main__":
    main()
