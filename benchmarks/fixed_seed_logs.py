"""Fixed-seed digests of every experiment's run files, printed and written:
the check that a refactoring of the learner or the runner changes no
behaviour (the same decisions, outcomes and evaluations, byte for byte).

For each experiment and each of its algorithms (``--all``; otherwise each
experiment's first and its goal-babbling ones), one short run at seed 0 in
its first mode; the digest is SHA-256 over ``episodes.jsonl`` with the
wall-clock fields dropped and ``evaluation.csv`` (the behaviour), then over
``config.json`` (the parameters).

    python benchmarks/fixed_seed_logs.py --out digests.json              # before the change
    python benchmarks/fixed_seed_logs.py --compare digests.json          # after: every digest the same?
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import tempfile
import time
from pathlib import Path

from drake_curio import experiments
from drake_curio.cli import main as cli

LENGTHS = {"planar-arm": 60, "poppy-tablet": 20, "fishing-rod": 12, "icub-toys": 3, "icub-cup": 30,
           "playroom-static": 150, "playroom-toy": 150}
"""Executions (or steps) per run: enough for every strategy of a preset to act."""
CLOCK_FIELDS = ("wall_seconds",)
"""Log fields that measure time, not behaviour."""
CODE_FIELDS = ("version", "commit")
"""config.json fields that name the code, not the parameters."""


def digest(run: Path) -> str:
    """The behaviour's digest (the log without its clock fields, and the
    evaluations) and, after a space, the configuration's: a refactoring that
    adds a parameter changes the second only."""
    sha = hashlib.sha256()
    for line in (run / "episodes.jsonl").read_text().splitlines():
        record = {key: value for key, value in json.loads(line).items() if key not in CLOCK_FIELDS}
        sha.update(json.dumps(record, sort_keys=True).encode())
    sha.update((run / "evaluation.csv").read_bytes())
    config = {key: value for key, value in json.loads((run / "config.json").read_text()).items() if key not in CODE_FIELDS}
    return f"{sha.hexdigest()} {hashlib.sha256(json.dumps(config, sort_keys=True).encode()).hexdigest()}"


def runs(every_algorithm: bool, only=None) -> list[tuple[str, str]]:
    chosen = []
    for name in only or experiments.names():
        presets = list(experiments.get(name).presets)
        picked = presets if every_algorithm else sorted({presets[0], *[p for p in presets if p in ("saggriac", "sgim-d")]})
        chosen += [(name, algorithm) for algorithm in picked]
    return chosen


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--all", action="store_true", help="every algorithm of every experiment")
    parser.add_argument("--only", nargs="+", choices=experiments.names(), help="these experiments only")
    parser.add_argument("--out", type=Path, help="write the digests here (not overwritten)")
    parser.add_argument("--compare", type=Path, help="digests written before: report every one that differs")
    args = parser.parse_args()
    if args.out is not None and args.out.exists():
        parser.error(f"{args.out} exists; not overwritten")
    found = {}
    with tempfile.TemporaryDirectory() as scratch:
        for name, algorithm in runs(args.all, args.only):
            out = Path(scratch) / f"{name}-{algorithm}"
            began = time.perf_counter()
            code = cli(["run", name, "--algorithm", algorithm, "--episodes", str(LENGTHS.get(name, 20)),
                        "--eval-every", str(LENGTHS.get(name, 20)), "--seed", "0", "--out", str(out)])
            if code != 0:
                print(f"{name} {algorithm}: the run failed (exit {code})")
                return 1
            found[f"{name} {algorithm}"] = digest(out)
            print(f"{name:16s} {algorithm:14s} {found[f'{name} {algorithm}'][:16]} ({time.perf_counter() - began:.0f} s)",
                  flush=True)
    if args.out is not None:
        args.out.write_text(json.dumps(found, indent=1, sort_keys=True) + "\n")
    if args.compare is not None:
        before = json.loads(args.compare.read_text())
        common = sorted(before.keys() & found.keys())
        changed = [key for key in common if before[key].split()[0] != found[key].split()[0]]
        configured = [key for key in common if before[key].split()[-1] != found[key].split()[-1]]
        print(f"behaviour: {len(common) - len(changed)} of {len(common)} the same"
              + (f"; changed: {', '.join(changed)}" if changed else "")
              + (f" (configuration changed: {', '.join(configured)})" if configured else ""))
        return 1 if changed else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
