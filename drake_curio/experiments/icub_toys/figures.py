"""Seed 000's figures, from a run's log and evaluation:

* Fig. 6, the number of the database's 320 views recognised over time, per
  algorithm and teacher (mean, spread and each run);
* Fig. 7, the f-measure of each toy over time, with the toy manipulated at
  each trial below (its marker the strategy);
* the share of trials per toy and per strategy, per algorithm and teacher
  (Sec. VI: SGIM-ACTS "spent 54% and 51% of its time learning about cubes").
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from drake_curio.experiments.base import ReportFigure
from drake_curio.experiments.icub_toys.learner import STRATEGIES
from drake_curio.experiments.icub_toys.views import TOYS
from drake_curio.figures import plt, save

MARKERS = {"push": ">", "take-lift-drop": "^", "ask": "o"}


def read_evaluation(path: Path) -> dict[str, np.ndarray]:
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    return {key: np.array([float(row[key]) for row in rows]) for key in rows[0]} if rows else {}


def condition(run: dict) -> str:
    """'algorithm, teacher' of a loaded run."""
    return f"{run['algorithm']}, {run['config']['world'].get('teacher', 'unbiased')} teacher"


def f_measure_figure(records: list[dict], evaluation: dict[str, np.ndarray], title: str):
    """Fig. 7 of one run."""
    figure, (top, bottom) = plt.subplots(2, 1, figsize=(7.5, 5.2), sharex=True,
                                         gridspec_kw={"height_ratios": [3, 1.3]})
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, toy in enumerate(TOYS):
        top.plot(evaluation["episode"], evaluation[f"f_{toy}"], color=colours[k], label=toy)
    top.set_ylabel("f-measure on the database")
    top.set_ylim(0, 1)
    top.legend(fontsize=8, ncol=5, loc="center right")
    top.set_title(title, fontsize=10)
    for strategy in STRATEGIES:
        trials = [(i + 1, TOYS.index(r["outcome"]["toy"])) for i, r in enumerate(records) if r["strategy"] == strategy]
        if trials:
            x, y = np.array(trials).T
            bottom.scatter(x, y, s=9, marker=MARKERS[strategy], c=[colours[j] for j in y], label=strategy)
    bottom.set_yticks(range(len(TOYS)), TOYS, fontsize=7)
    bottom.set_xlabel("trials")
    bottom.legend(fontsize=7, ncol=3, loc="upper right", bbox_to_anchor=(1.0, 1.45))
    return figure


def run_figures(records: list[dict], out: Path, label: str) -> list[Path]:
    path = Path(out) / "evaluation.csv"
    if not records or not path.exists():
        return []
    return [save(f_measure_figure(records, read_evaluation(path), f"{label}: f-measure per toy (Fig. 7)"),
                 Path(out) / "f_measure.png")]


def recognised_figure(runs: list[dict]):
    """Fig. 6: ``correct`` over time per condition."""
    figure, axes = plt.subplots(figsize=(6.8, 4.2))
    by_condition: dict[str, list[dict]] = {}
    for run in runs:
        by_condition.setdefault(condition(run), []).append(run)
    for k, (name, group) in enumerate(sorted(by_condition.items())):
        colour = plt.rcParams["axes.prop_cycle"].by_key()["color"][k]
        x = group[0]["evaluation"]["episode"]
        ys = np.array([run["evaluation"]["correct"] for run in group])
        for y in ys:
            axes.plot(x, y, color=colour, lw=0.5, alpha=0.35)
        axes.plot(x, ys.mean(axis=0), color=colour, lw=2, label=f"{name} (n={len(ys)})")
    axes.set_xlabel("trials")
    axes.set_ylabel(f"database views recognised (of {5 * 64})")
    axes.legend(fontsize=8)
    axes.set_title("Views recognised over time (Fig. 6): mean, thin lines the runs", fontsize=10)
    return figure


def shares(run: dict) -> tuple[dict[str, float], dict[str, float]]:
    """A run's share of trials per toy and per strategy."""
    toys = [r["outcome"]["toy"] for r in run["episodes"]]
    strategies = [r["strategy"] for r in run["episodes"]]
    return ({toy: toys.count(toy) / len(toys) for toy in TOYS},
            {strategy: strategies.count(strategy) / len(strategies) for strategy in STRATEGIES})


def share_figure(runs: list[dict]):
    """Share of trials per toy and per strategy, each run a dot, the bar the mean."""
    names = sorted({condition(run) for run in runs})
    figure, axes = plt.subplots(1, 2, figsize=(11, 3.8), gridspec_kw={"width_ratios": [5, 3]})
    width = 0.8 / len(names)
    for side, (labels, pick) in enumerate(((TOYS, 0), (STRATEGIES, 1))):
        ax = axes[side]
        for k, name in enumerate(names):
            values = np.array([[shares(run)[pick][label] for label in labels] for run in runs if condition(run) == name])
            x = np.arange(len(labels)) + (k - (len(names) - 1) / 2) * width
            ax.bar(x, 100 * values.mean(axis=0), width, label=name, alpha=0.7)
            for row in values:
                ax.plot(x, 100 * row, ".", color="k", ms=3)
        ax.set_xticks(np.arange(len(labels)), labels)
        ax.set_ylabel("% of trials")
    axes[0].legend(fontsize=7)
    figure.suptitle("Trials per toy and per strategy (bars: mean; dots: runs)", fontsize=10)
    return figure


def report_figures(groups: dict[str, list[dict]]):
    runs = [run for group in groups.values() for run in group]
    out = [ReportFigure("recognised_over_time", "Views recognised over time",
                        "Views of the evaluation database recognised correctly after each evaluation: the mean "
                        "per algorithm and teacher, thin lines each run.", recognised_figure(runs),
                        source="seed 000 Fig. 6"),
           ReportFigure("shares", "Trials per toy and per strategy",
                        "The share of trials given to each toy and to each strategy (push, take-lift-drop, ask): "
                        "bars the mean over runs, dots each run.", share_figure(runs))]
    firsts = {}
    for run in runs:
        firsts.setdefault(condition(run), run)
    for name, run in sorted(firsts.items()):
        stem = "f_measure_" + name.replace(", ", "_").replace(" teacher", "")
        out.append(ReportFigure(stem, f"f-measure per toy, {name}",
                                f"One run ({run['dir'].name}): each toy's f-measure on the evaluation database over "
                                f"trials; below, the toy manipulated at each trial.",
                                f_measure_figure(run["episodes"], run["evaluation"], f"{run['dir'].name}: {name}"),
                                source="seed 000 Fig. 7"))
    return out
