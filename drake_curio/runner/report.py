"""``drake-curio report DIR [DIR ...]``: figures and one self-contained HTML
page over run directories of ``drake-curio run --algorithm`` (seed 001
Figs. 5, 7 and 8; runs of one algorithm with different seeds are pooled)."""

from __future__ import annotations

import base64
import csv
import html
import json
from collections import defaultdict
from pathlib import Path

import numpy as np

from drake_curio.runner.figures import plt, save
from drake_curio.runner.files import read_episodes, write_atomic
from drake_curio.runner.learning_run import EVALUATION_FILE
from drake_curio.runner.random_run import EPISODES_FILE


def load_run(directory: Path) -> dict:
    directory = Path(directory)
    config_path = directory / "config.json"
    if not config_path.exists():
        raise FileNotFoundError(f"{directory} is not a run directory (no config.json)")
    config = json.loads(config_path.read_text())
    with open(directory / EVALUATION_FILE) as file:
        rows = list(csv.DictReader(file))
    evaluation = {key: np.array([float(row[key]) for row in rows]) for key in rows[0]}
    return {"dir": directory, "config": config, "evaluation": evaluation,
            "episodes": read_episodes(directory / EPISODES_FILE)}


def _by_algorithm(runs):
    groups = defaultdict(list)
    for run in runs:
        groups[run["config"]["learner"]["algorithm"]].append(run)
    return dict(sorted(groups.items()))


def error_figure(runs, column="overall"):
    figure, axes = plt.subplots(figsize=(6.4, 4))
    for algorithm, group in _by_algorithm(runs).items():
        x = group[0]["evaluation"]["episode"]
        ys = np.array([run["evaluation"][column] for run in group if len(run["evaluation"][column]) == len(x)])
        mean, std = ys.mean(axis=0), ys.std(axis=0)
        axes.plot(x, mean, label=f"{algorithm} (n={len(ys)})")
        axes.fill_between(x, mean - std, mean + std, alpha=0.2)
    axes.set_yscale("log")
    axes.set_xlabel("executions")
    axes.set_ylabel(f"mean distance to the evaluation set ({column})")
    axes.legend(fontsize=8)
    return figure


def share_figure(runs, field, algorithm="sgim-actscl", bins=10):
    """Share of executions per value of ``field`` (strategy or task_space) over time."""
    group = _by_algorithm(runs).get(algorithm, [])
    figure, axes = plt.subplots(figsize=(6.4, 3.5))
    if not group:
        return figure
    episodes = len(group[0]["episodes"])
    edges = np.linspace(0, episodes, bins + 1).astype(int)
    values = sorted({str(e[field]) for run in group for e in run["episodes"]})
    for value in values:
        shares = []
        for a, b in zip(edges[:-1], edges[1:]):
            window = [e for run in group for e in run["episodes"][a:b]]
            shares.append(np.mean([str(e[field]) == value for e in window]))
        axes.plot((edges[:-1] + edges[1:]) / 2, shares, marker="o", label=value)
    axes.set_xlabel("executions")
    axes.set_ylabel(f"share of {field}")
    axes.set_ylim(0, 1)
    axes.legend(fontsize=8)
    axes.set_title(f"{algorithm}: {field} over time ({len(group)} runs)")
    return figure


def summary_table(runs) -> list[dict]:
    rows = []
    for algorithm, group in _by_algorithm(runs).items():
        final = {k: np.array([run["evaluation"][k][-1] for run in group]) for k in ("omega1", "omega2", "omega3", "overall")}
        touched = np.array([np.mean([e["outcome"]["touched"] for e in run["episodes"]]) for run in group])
        rows.append({"algorithm": algorithm, "runs": len(group),
                     **{k: f"{v.mean():.4f} ± {v.std():.4f}" for k, v in final.items()},
                     "touched": f"{100 * touched.mean():.1f} % ± {100 * touched.std():.1f}"})
    return rows


def write_report(directories, out: Path) -> Path:
    runs = [load_run(d) for d in directories]
    out = Path(out)
    figures = {
        "error_overall.png": error_figure(runs, "overall"),
        "error_omega1.png": error_figure(runs, "omega1"),
        "error_omega3.png": error_figure(runs, "omega3"),
        "strategy_over_time.png": share_figure(runs, "strategy"),
        "task_space_over_time.png": share_figure(runs, "task_space"),
    }
    paths = [save(figure, out / name) for name, figure in figures.items()]
    table = summary_table(runs)
    head = "".join(f"<th>{html.escape(k)}</th>" for k in table[0])
    body = "".join("<tr>" + "".join(f"<td>{html.escape(str(v))}</td>" for v in row.values()) + "</tr>" for row in table)
    images = "".join(
        f'<h2>{html.escape(p.stem)}</h2><img src="data:image/png;base64,{base64.b64encode(p.read_bytes()).decode()}">'
        for p in paths
    )
    page = (f"<!doctype html><meta charset='utf-8'><title>drake-curio report</title>"
            f"<h1>poppy-tablet: {len(runs)} runs</h1><table border=1><tr>{head}</tr>{body}</table>{images}")
    write_atomic(out / "report.html", page)
    return out / "report.html"
