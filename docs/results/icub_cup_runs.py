"""The CCSA runs on the iCub cup, one row per run, printed as a Markdown
table: the learner's readings (delta, tau, MCA rate), the world's events
(falls, topples, grasp attempts at the cup's node and how many grasped,
all grasps, drops, placements, the step of the first external reward;
drake_curio.experiments.icub_cup.analysis), Curious Dr. MISFA's
iterations and gated ones, the adaptive module's error per node over its
last iteration, the options at the end, and each frozen abstraction: the
step it was frozen at and |r| of its slow feature with cup down within
the hand's nodes, and with the hand's column; each target option: the
step it was made at and the cup's falls between its abstraction's freeze
and then.  With ``--options``, a second table: the falls per 1000 steps
that began with the cup standing, before the first freeze and, after it,
per option (0 the first exploratory option, then each target option's
policy-chunk and biased-initialisation options).

    python docs/results/icub_cup_runs.py RUN_DIR [RUN_DIR ...] [--options]
"""

import argparse
from pathlib import Path

import numpy as np

from drake_curio.experiments.icub_cup.analysis import frozen_encodings, option_events, targets_made, world_events
from drake_curio.runner.runs import load_run


def summary(directory: Path, run: dict) -> dict:
    """The first table's row of the run in ``directory`` (``run``: it loaded)."""
    config, records = run["config"], run["episodes"]
    learner = config["learner"]
    counts = world_events(records)
    iterations = [r["misfa"] for r in records if r.get("misfa")]
    trained = [m for m in iterations if m["xi"]]
    frozen = frozen_encodings(records)
    return {
        "run": directory.name, "algorithm": learner["algorithm"], "delta": learner.get("delta"),
        "tau": learner.get("tau"), "mca_rate": learner.get("mca_rate"), "seed": config["world"]["seed"],
        "steps": counts["steps"], "falls": counts["falls"], "topples": counts["topples"],
        "grasped / attempts at the cup": f"{counts['grasped at the cup']} / {counts['attempts at the cup']}",
        "grasps": counts["grasps"], "drops": counts["drops"], "placed": counts["placed"],
        "first external reward (step)": counts["first external reward"] or "none",
        "MISFA iterations": len(iterations), "gated": sum(m["gated"] is not None for m in iterations),
        "xi per node, last iteration": round(float(np.mean(trained[-1]["xi"])), 3) if trained else "-",
        "options at the end": 1 + max((r["option"] for r in records), default=0),
        "frozen at step (r cup down within nodes; r hand column)":
            "; ".join(f"{e['step']} ({e['r down within nodes']:.2f}; {e['r column']:.2f})" for e in frozen) or "none",
        "target option made at step (falls since the freeze)":
            "; ".join(f"{m['step']} ({m['falls since the freeze']})" for m in targets_made(records)) or "none",
    }


def option_rates(directory: Path, run: dict) -> dict:
    """Falls per 1000 standing steps before the first freeze, and after it per option."""
    records = run["episodes"]
    frozen = [k + 1 for k, r in enumerate(records) if r.get("misfa") and r["misfa"]["frozen"]]
    first = frozen[0] if frozen else len(records)
    row = {"run": directory.name, "before the freeze": option_events(records, stop=first)[0]}
    for o in option_events(records, start=first) if frozen else []:
        row[f"after: option {o['option']}"] = o
    return {k: v if isinstance(v, str) else f"{v['falls per 1000 standing steps']:.1f} ({v['steps']} steps)"
            for k, v in row.items()}


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("runs", nargs="+", type=Path)
    parser.add_argument("--options", action="store_true")
    args = parser.parse_args()
    runs = {d: load_run(d) for d in args.runs}
    table([summary(d, run) for d, run in runs.items()])
    if args.options:
        print()
        table([option_rates(d, run) for d, run in runs.items()])


def table(rows: list[dict]) -> None:
    keys = list(dict.fromkeys(k for row in rows for k in row))
    print("| " + " | ".join(keys) + " |")
    print("|" + "---|" * len(keys))
    for row in rows:
        print("| " + " | ".join(str(row.get(k, "-")) for k in keys) + " |")


if __name__ == "__main__":
    main()
