"""The CCSA runs on the iCub cup, one row per run, printed as a Markdown
table: topples, grasp attempts (Hand-close of an open, empty hand at the
cup's node, (7, 3)) and how many grasped, all grasps (a cup put down
elsewhere can be grasped there again), drops and external rewards, the step of the first
external reward, Curious Dr. MISFA's iterations, gated ones, freezes (at
which step), the adaptive module's error per node over its last iteration,
and the share of the option executions that were the first option.

    python docs/results/icub_cup_runs.py RUN_DIR [RUN_DIR ...]
"""

import argparse
import json
from pathlib import Path

import numpy as np

from drake_curio.experiments.icub_cup.figures import events, first_reward
from drake_curio.experiments.icub_cup.systems import TOPPLED

CUP_NODE = [7, 3]


def summary(directory: Path) -> dict:
    config = json.loads((directory / "config.json").read_text())
    records = [json.loads(line) for line in (directory / "episodes.jsonl").open()]
    happened = events(records)
    grasped = np.array([r["grasped"] for r in records], dtype=bool)
    before = np.r_[False, grasped[:-1]]
    open_before, hand_open = [], True  # the hand starts open
    for r in records:
        open_before.append(hand_open)
        if r["action"] in ("Hand-close", "Hand-open"):
            hand_open = r["action"] == "Hand-open"
    attempts = [k for k, r in enumerate(records)
                if r["action"] == "Hand-close" and r["node"] == CUP_NODE and open_before[k] and not before[k]]
    curious = config["learner"]["algorithm"] == "ccsa"
    iterations = [(k, r["misfa"]) for k, r in enumerate(records) if r["misfa"] and curious]
    trained = [m for _, m in iterations if m["xi"]]
    return {
        "run": directory.name,
        "algorithm": config["learner"]["algorithm"],
        "mca_rate": config["learner"].get("mca_rate", 0.1),
        "seed": config["world"]["seed"],
        "steps": len(records),
        "topples": int(happened["topples"].sum()),
        "grasps / attempts at the cup": f"{sum(grasped[k] for k in attempts)} / {len(attempts)}",
        "grasps": int(happened["grasps"].sum()),
        "drops": int(happened["drops"].sum()),
        "external rewards": int(happened["external rewards"].sum()),
        "first external reward (step)": first_reward(records) or "none",
        "MISFA iterations": len(iterations),
        "gated": sum(m["gated"] is not None for _, m in iterations),
        "frozen at step": ", ".join(str(k + 1) for k, m in iterations if m["frozen"]) or "none",
        "xi per node, last iteration": round(float(np.mean(trained[-1]["xi"])), 3) if trained else "-",
        "options at the end": 1 + max((r["option"] for r in records), default=0),
        "frozen modules follow": follows(records),
    }


def follows(records) -> str:
    """For each frozen module, the correlation of its slow feature y over its
    last 500 training samples with the cup being down (tilt over 45
    degrees) and with the hand's column and row (the learner sees neither:
    the plant's state, from the log).  y of a sample is that of the
    observation after the step whose record carries it."""
    out, ys, rows = [], [], []
    for k, r in enumerate(records):
        m = r["misfa"]
        if not m or not m["y"]:
            continue
        n = len(m["y"])
        if m["module_samples"] == n:
            ys, rows = [], []
        ys.extend(m["y"])
        rows.extend(records[k - n + 1: k + 1])
        if m["frozen"]:
            y = np.array(ys[-500:])
            down = np.array([q["tilt"] > TOPPLED for q in rows[-500:]], dtype=float)
            column = np.array([q["node"][0] for q in rows[-500:]], dtype=float)
            row = np.array([q["node"][1] for q in rows[-500:]], dtype=float)

            def r_(a, b):
                return f"{np.corrcoef(a, b)[0, 1]:+.2f}" if a.std() > 0 and b.std() > 0 else "n/a"

            out.append(f"cup down {r_(y, down)}, column {r_(y, column)}, row {r_(y, row)}")
    return "; ".join(out) or "-"


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("runs", nargs="+", type=Path)
    args = parser.parse_args()
    rows = [summary(d) for d in args.runs]
    keys = list(rows[0])
    print("| " + " | ".join(keys) + " |")
    print("|" + "---|" * len(keys))
    for row in rows:
        print("| " + " | ".join(str(row[k]) for k in keys) + " |")


if __name__ == "__main__":
    main()
