"""The playroom runs (seed 004), printed as Markdown tables: one row per run,
then one per algorithm (mean and range over its runs, and how many runs
behave each way).

Living toy (run directories of playroom-toy):

* before the first split: the share of steps whistling in each band;
* after it: the share of each band over the rest of the run, and of the
  random band over the 500 steps right after the split;
* windows of 100 steps after the first split: the band that answered more
  than half of a window's whistles ("dominant"), the share of windows each
  band dominates, and the number of switches between the two learnable
  bands (still <-> jump) in the sequence of dominated windows;
* excursions: after the first split, the times the share of a band over
  the last 100 steps (Fig. 4.3's curve) rises through 0.3;
* a run "sticks" when one band dominates at least 90 % of the windows, and
  "alternates" when the learnable bands take turns at least twice.

Static room (playroom-static): the regions at the end, the mean error e of
the first and the last 500 steps, and the share of a 10 x 10 grid of the
room the robot's SM(t) visited over the run, the share of steps ending
at a wall, and the shares of the splits cutting d (the concentric regions
of the source's Fig. 4.1) and cutting the motor part M.

    python docs/results/playroom_runs.py RUN_DIR [RUN_DIR ...]
"""

import argparse
import json
from pathlib import Path

import numpy as np

from drake_curio.experiments.playroom import toy
from drake_curio.experiments.playroom.figures import band_shares, first_split

WINDOW = 100
LEARNABLE = ("still", "jump")


def _records(directory: Path):
    config = json.loads((directory / "config.json").read_text())
    return config, [json.loads(line) for line in (directory / "episodes.jsonl").open()]


def dominant(answers: np.ndarray) -> list[str | None]:
    """Per window of WINDOW steps, the behaviour answering more than half, else None."""
    out = []
    for start in range(0, len(answers) - WINDOW + 1, WINDOW):
        window = answers[start:start + WINDOW]
        shares = {b: np.mean(window == b) for b in toy.BEHAVIOURS}
        best = max(shares, key=shares.get)
        out.append(best if shares[best] > 0.5 else None)
    return out


def _cut(records, names) -> str:
    """The first split's cut, as 'coordinate = value'."""
    split = next((r["split"] for r in records if r["split"] is not None), None)
    return "none" if split is None else f"{names[split[0]]} = {split[1]:.2f}"


def toy_summary(directory: Path) -> dict:
    config, records = _records(directory)
    answers = np.array([r["behaviour"] for r in records])
    split = first_split(records) or len(records)
    before, after = answers[:split], answers[split:]
    windows = dominant(after)
    held = [w for w in windows if w is not None]
    learnable = [w for w in held if w in LEARNABLE]
    switches = sum(a != b for a, b in zip(learnable, learnable[1:]))
    shares = {b: float(np.mean([w == b for w in windows])) if windows else 0.0 for b in toy.BEHAVIOURS}
    top = max(shares, key=shares.get)
    kind = f"sticks ({top})" if shares[top] >= 0.9 else "alternates" if switches >= 2 else "mixed"
    curves = band_shares(records)
    excursions = {b: int(np.sum((curves[b][split:][1:] > 0.3) & (curves[b][split:][:-1] <= 0.3)))
                  for b in toy.BEHAVIOURS}
    return {
        "run": directory.name, "algorithm": config["learner"]["algorithm"], "mode": config["world"]["mode"],
        "seed": config["world"]["seed"], "steps": len(records), "first split": split,
        "first cut": _cut(records, ("d", "dx", "dy", "f")),
        **{f"before: {b}": float(np.mean(before == b)) for b in toy.BEHAVIOURS},
        "random, 500 after": float(np.mean(after[:500] == "random")) if len(after) else float("nan"),
        **{f"after: {b}": float(np.mean(after == b)) if len(after) else float("nan") for b in toy.BEHAVIOURS},
        **{f"windows: {b}": shares[b] for b in toy.BEHAVIOURS},
        **{f"excursions: {b}": excursions[b] for b in toy.BEHAVIOURS},
        "still<->jump switches": switches, "regions": records[-1]["regions"], **_final_evaluation(directory),
        "kind": kind,
    }


def static_summary(directory: Path) -> dict:
    config, records = _records(directory)
    errors = np.array([r["error"] for r in records])
    cells = {tuple(np.minimum((np.array(r["s"][:2]) / toy.ROOM * 10).astype(int), 9)) for r in records}
    robot = np.array([r["robot"] for r in records])
    at_wall = np.any(np.isclose(robot, toy.LOW, atol=1e-3) | np.isclose(robot, toy.HIGH, atol=1e-3), axis=1)
    axes = [r["split"][0] for r in records if r["split"] is not None]  # SM = (x, y, d, dx, dy)
    return {"run": directory.name, "algorithm": config["learner"]["algorithm"], "mode": config["world"]["mode"],
            "seed": config["world"]["seed"], "steps": len(records), "first split": first_split(records),
            "first cut": _cut(records, ("x", "y", "d", "dx", "dy")), "regions": records[-1]["regions"],
            "error, first 500": float(errors[:500].mean()), "error, last 500": float(errors[-500:].mean()),
            **_final_evaluation(directory), "room visited": len(cells) / 100, "at a wall": float(at_wall.mean()),
            "cuts on d": float(np.mean([axis == 2 for axis in axes])) if axes else 0.0,
            "cuts on M": float(np.mean([axis >= 3 for axis in axes])) if axes else 0.0}


def _final_evaluation(directory: Path) -> dict:
    """The test errors of the run's last evaluation."""
    lines = (directory / "evaluation.csv").read_text().split()
    last = dict(zip(lines[0].split(","), lines[-1].split(",")))
    return {key: float(value) for key, value in sorted(last.items()) if key.startswith("test_error")}


def _cell(value) -> str:
    if isinstance(value, float):
        return f"{value:.3g}" if abs(value) >= 1 or value == 0 else f"{value:.2f}" if value >= 0.01 else f"{value:.1e}"
    return str(value)


def table(rows: list[dict]) -> str:
    keys = list(rows[0])
    lines = ["| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
    lines += ["| " + " | ".join(_cell(row[k]) for k in keys) + " |" for row in rows]
    return "\n".join(lines)


def by_algorithm(rows: list[dict]) -> list[dict]:
    out = []
    for algorithm in dict.fromkeys(r["algorithm"] for r in rows):
        mine = [r for r in rows if r["algorithm"] == algorithm]
        row = {"algorithm": algorithm, "runs": len(mine)}
        for key, value in mine[0].items():
            if key in ("run", "algorithm", "seed", "steps", "mode", "kind") or not isinstance(value, (int, float)):
                continue
            values = np.array([r[key] for r in mine if r[key] is not None], dtype=float)
            row[key] = f"{_cell(float(values.mean()))} ({_cell(float(values.min()))}-{_cell(float(values.max()))})"
        for key in ("first cut", "kind"):
            if key in mine[0]:
                found = [r[key].split(" = ")[0] for r in mine]
                row[f"{key}s"] = ", ".join(f"{value} {found.count(value)}" for value in sorted(set(found)))
        out.append(row)
    return out


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("runs", nargs="+", type=Path)
    args = parser.parse_args()
    directories = sorted(args.runs)
    living = [d for d in directories if json.loads((d / "config.json").read_text())["experiment"] == "playroom-toy"]
    static = [d for d in directories if d not in living]
    for summarise, group in ((toy_summary, living), (static_summary, static)):
        if group:
            rows = [summarise(d) for d in group]
            print(table(rows) + "\n")
            print(table(by_algorithm(rows)) + "\n")


if __name__ == "__main__":
    main()
