"""``drake-curio report DIR [DIR ...]``: figures and one self-contained HTML
page over run directories of ``drake-curio run EXPERIMENT --algorithm`` of
one experiment (runs of one algorithm with different seeds are pooled).

For every experiment: the evaluation errors over time (seed 001 Fig. 5),
the choice of strategy and task space over time and their pairing (Figs. 7-9)
for the learner that chooses among the most strategies, its final interest
map over a 2-D task space, and the summary table; then the experiment's own
figures (:meth:`~drake_curio.experiments.base.Experiment.report_figures`)."""

from __future__ import annotations

import base64
import html
from collections import defaultdict
from pathlib import Path

import numpy as np

from drake_curio.figures import plt, save
from drake_curio.learning.interest import RegionTree
from drake_curio.learning.strategies import PRESETS
from drake_curio.runner.files import RunFileError, write_atomic
from drake_curio.runner.learning_run import read_finished_run


def load_run(directory: Path) -> dict:
    """A finished run directory of ``drake-curio run --algorithm``, each of its
    files checked against its final checkpoint
    (:func:`~drake_curio.runner.learning_run.read_finished_run`); a
    RunFileError (one line) for anything else."""
    run = read_finished_run(directory)
    try:
        learner = run.config["learner"]
        window, costs = int(learner.get("window", 0)), dict(map(tuple, learner.get("costs", ())))
        trees = run.meta["learner"].get("trees", {})
        algorithm = learner["algorithm"]
        label = _experiment(run.config["experiment"]).run_label(run.config)
    except (KeyError, TypeError, ValueError, AttributeError) as error:
        raise RunFileError(f"{directory} is not a readable run directory ({type(error).__name__}: {error})") from None
    return {"dir": Path(directory), "config": run.config, "evaluation": run.evaluation, "episodes": run.records,
            "experiment": run.config["experiment"], "algorithm": algorithm, "label": label, "trees": trees,
            "window": window, "costs": costs}


def _experiment(name: str):
    from drake_curio import experiments

    return experiments.get(name)


def by_algorithm(runs) -> dict[str, list[dict]]:
    """The runs of each group (an algorithm, or the experiment's
    :meth:`~drake_curio.experiments.base.Experiment.run_label`; sorted by
    name); runs of one group must have one length and evaluation period."""
    groups = defaultdict(list)
    for run in runs:
        groups[run.get("label", run["algorithm"])].append(run)
    for algorithm, group in groups.items():
        shapes = {(run["config"]["episodes"], run["config"]["eval_every"]) for run in group}
        if len(shapes) > 1:
            raise RunFileError(f"the {algorithm} runs differ in episodes or eval_every ({sorted(shapes)}); "
                               f"report runs of one length together")
    return dict(sorted(groups.items()))


def error_figure(runs, column="overall", stepwise: bool = False, distance: bool = True):
    """An evaluation column over the run, mean and spread per algorithm: on
    a log scale the episodic runs' distances, on a linear one a stepwise
    run's counts and an experiment's own columns (``distance`` False)."""
    figure, axes = plt.subplots(figsize=(6.4, 4))
    for algorithm, group in by_algorithm(runs).items():
        x = group[0]["evaluation"]["episode"]
        ys = np.array([run["evaluation"][column] for run in group])
        mean = ys.mean(axis=0)
        std = ys.std(axis=0, ddof=1) if len(ys) > 1 else np.zeros_like(mean)
        axes.plot(x, mean, label=f"{algorithm} (n={len(ys)})")
        axes.fill_between(x, mean - std, mean + std, alpha=0.2)
    if stepwise or not distance:
        axes.set_xlabel("steps" if stepwise else "executions")
        axes.set_ylabel(column.replace("_", " "))
    else:
        axes.set_yscale("log")
        axes.set_xlabel("executions")
        axes.set_ylabel(f"mean distance to the evaluation set ({column})")
    axes.legend(fontsize=8)
    return figure


INTEREST_CHOICES = ("interest", "greatest-interest")


def choosing_algorithm(runs, presets=PRESETS) -> str | None:
    """The algorithm whose choices the report shows: of those choosing by
    interest, the one with the most strategies (SGIM-ACTSCL in seed 001,
    SGIM-ACTS in seed 000); ``presets``: the experiment's algorithm names."""
    groups = by_algorithm(runs)
    candidates = [label for label, group in groups.items()
                  if _preset(group, presets) is not None and _preset(group, presets).choice in INTEREST_CHOICES]
    return max(candidates, key=lambda label: (len(_preset(groups[label], presets).strategies), label), default=None)


def _preset(group, presets):
    """The preset of a group's runs (None: not one of ``presets``)."""
    return presets.get(group[0]["algorithm"])


def share_figure(runs, field, algorithm, bins=10):
    """Share of executions per value of ``field`` (strategy or task_space) over time."""
    group = by_algorithm(runs).get(algorithm, [])
    figure, axes = plt.subplots(figsize=(6.4, 3.5))
    if not group:
        return figure
    episodes = min(len(run["episodes"]) for run in group)
    edges = np.unique(np.linspace(0, episodes, min(bins, episodes) + 1).astype(int))  # no empty window in a short run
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


def pair_shares(run) -> dict[tuple[str, str], float]:
    """Share of a run's executions per (strategy, task space) pair."""
    pairs = [(e["strategy"], str(e["task_space"])) for e in run["episodes"]]
    return {pair: pairs.count(pair) / len(pairs) for pair in set(pairs)}


def synergy_figure(runs, algorithm):
    """Seed 001 Fig. 9: the share of executions of each strategy with each
    task space over the whole run, mean and spread over the runs."""
    group = by_algorithm(runs).get(algorithm, [])
    figure, axes = plt.subplots(figsize=(6.4, 3.5))
    if not group:
        return figure
    shares = [pair_shares(run) for run in group]
    strategies = sorted({s for share in shares for s, _ in share})
    spaces = sorted({t for share in shares for _, t in share})
    width = 0.8 / len(strategies)
    for k, strategy in enumerate(strategies):
        values = np.array([[share.get((strategy, space), 0.0) for space in spaces] for share in shares])
        x = np.arange(len(spaces)) + (k - (len(strategies) - 1) / 2) * width
        mean, spread = values.mean(axis=0), values.std(axis=0, ddof=1) if len(values) > 1 else 0 * values[0]
        axes.bar(x, 100 * mean, width, yerr=100 * np.array([np.minimum(spread, mean), spread]), capsize=3,
                 label=strategy)
    axes.set_xticks(np.arange(len(spaces)), spaces)
    axes.set_ylabel("% of executions (bars: std over runs)")
    axes.set_title(f"{algorithm}: strategy x task space over the whole run ({len(group)} runs)")
    axes.legend(fontsize=8)
    return figure


def summary_table(runs, stepwise: bool = False) -> list[dict]:
    """Per algorithm: the final evaluation columns and the share of
    executions reaching a task space, mean ± standard deviation over runs
    (ddof 1), and Welch's t-test p-value of the final overall distance
    against the algorithm lowest on it (the first column where there is no
    overall one).  For stepwise runs (counts, not distances): each column's
    mean ± standard deviation and every run's value, seed by seed."""
    from scipy.stats import ttest_ind

    groups = by_algorithm(runs)
    columns = [k for k in next(iter(groups.values()))[0]["evaluation"] if k != "episode"]
    finals = {a: {k: np.array([run["evaluation"][k][-1] for run in group]) for k in columns}
              for a, group in groups.items()}
    if stepwise:
        return [{"algorithm": algorithm, "runs": len(group),
                 **{k: f"{v.mean():g} ± {_std(v):g} ({' / '.join(f'{x:g}' for x in v)})"
                    for k, v in finals[algorithm].items()}}
                for algorithm, group in groups.items()]
    main = "overall" if "overall" in columns else columns[0]  # the column the learners are ranked by
    lowest = min(finals, key=lambda a: finals[a][main].mean())
    rows = []
    for algorithm, group in groups.items():
        final = finals[algorithm]
        reached = np.array([np.mean([e["reached"] for e in run["episodes"]]) for run in group])
        if algorithm == lowest:
            p = "lowest"
        elif min(len(final[main]), len(finals[lowest][main])) < 2:
            p = "-"
        else:
            p = f"{ttest_ind(final[main], finals[lowest][main], equal_var=False).pvalue:.3f}"
        rows.append({"algorithm": algorithm, "runs": len(group),
                     **{k: f"{v.mean():.4f} ± {_std(v):.4f}" for k, v in final.items()},
                     "reached": f"{100 * reached.mean():.1f} % ± {100 * _std(reached):.1f}",
                     f"{main} vs lowest (Welch p)": p})
    return rows


def _std(values) -> float:
    return float(np.std(values, ddof=1)) if len(values) > 1 else 0.0


def share_table(runs, field: str, algorithm: str, window: int = 500) -> list[dict]:
    """Share of executions per value of ``field`` in consecutive windows of
    ``window`` executions, pooled over the algorithm's runs (the numbers
    behind Figs. 7 and 8)."""
    group = by_algorithm(runs).get(algorithm, [])
    if not group:
        return []
    episodes = min(len(run["episodes"]) for run in group)
    values = sorted({str(e[field]) for run in group for e in run["episodes"]})
    rows = []
    for a in range(0, episodes, window):
        chosen = [str(e[field]) for run in group for e in run["episodes"][a : min(a + window, episodes)]]
        rows.append({"executions": f"{a}-{min(a + window, episodes)}",
                     **{v: f"{100 * chosen.count(v) / len(chosen):.0f} %" for v in values}})
    return rows


def _html_table(rows: list[dict]) -> str:
    if not rows:
        return ""
    head = "".join(f"<th>{html.escape(k)}</th>" for k in rows[0])
    body = "".join("<tr>" + "".join(f"<td>{html.escape(str(v))}</td>" for v in row.values()) + "</tr>" for row in rows)
    return f"<table border=1><tr>{head}</tr>{body}</table>"


def interest_figure(runs, algorithm, space, presets=PRESETS):
    """The final interest map of one run (the first of ``algorithm``, from
    its final checkpoint): the SAGG-RIAC regions of the 2-D task space
    ``space``, coloured by competence progress per strategy (seed 003 eq. 1),
    with the goals attempted in them."""
    from matplotlib.collections import PatchCollection

    group = by_algorithm(runs).get(algorithm, [])
    if not group:
        return plt.subplots(figsize=(6.4, 3))[0]
    run = group[0]
    tree, window, costs = RegionTree.from_json(run["trees"][space]), run["window"], run["costs"]
    preset = _preset(group, presets)
    strategies = (None,) if preset.pooled else preset.strategies  # a pooled map counts every strategy's goals
    leaves = tree.leaves()
    figure, axes = plt.subplots(1, len(strategies), figsize=(4.2 * len(strategies), 3.6), squeeze=False)
    for ax, strategy in zip(axes[0], strategies):
        interests = np.array([r.interest(strategy, window, costs.get(strategy, 1.0)) for r in leaves])
        patches = [plt.Rectangle(r.lower, *(r.upper - r.lower)) for r in leaves]
        collection = PatchCollection(patches, cmap="viridis", edgecolor="0.3", linewidth=0.4)
        collection.set_array(interests)
        ax.add_collection(collection)
        goals = np.array([g for r in leaves for g, s, _ in r.entries if strategy in (None, s)]).reshape(-1, 2)
        ax.plot(goals[:, 0], goals[:, 1], ".", ms=1.5, color="white", alpha=0.6)
        figure.colorbar(collection, ax=ax, label="competence progress")
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1)
        ax.set_title(f"{strategy or 'all strategies'}: {len(goals)} goals", fontsize=9)
    figure.suptitle(f"{run['dir'].name}: interest map of {space} after {run['config']['episodes']} executions "
                    f"({len(leaves)} regions)", fontsize=10)
    return figure


def write_report(runs: list[dict], out: Path) -> Path:
    """The figures and report.html of ``runs`` (from :func:`load_run`, all of
    one experiment) in ``out``."""
    from drake_curio import experiments

    out = Path(out)
    names = sorted({run["experiment"] for run in runs})
    if len(names) != 1:
        raise RunFileError(f"report runs of one experiment at a time; these are of {', '.join(names)}")
    experiment = experiments.get(names[0])
    groups = by_algorithm(runs)
    columns = [k for k in runs[0]["evaluation"] if k != "episode"]
    stepwise = experiment.style == "stepwise"
    distances = {*runs[0].get("trees", {}), "overall"}  # the learner's own columns: distances per task space
    figures = {f"{'error' if column in distances and not stepwise else 'evaluation'}_{column}.png":
               error_figure(runs, column, stepwise, column in distances) for column in columns}
    presets = getattr(experiment.learner_config_type, "presets", PRESETS)  # a stepwise agent's configuration has none
    chooser = choosing_algorithm(runs, presets)
    tables = {}
    if chooser is not None:
        group = groups[chooser]
        for field in ("strategy", "task_space"):
            if len({str(e[field]) for run in group for e in run["episodes"]}) > 1:
                figures[f"{field}_over_time.png"] = share_figure(runs, field, chooser)
                tables[field] = share_table(runs, field, chooser)
        if len(_preset(group, presets).strategies) > 1:
            figures["strategy_x_task_space.png"] = synergy_figure(runs, chooser)
        planar = [space for space, tree in group[0]["trees"].items() if tree["dim"] == 2]
        if planar:
            figures[f"interest_map_{planar[0]}.png"] = interest_figure(runs, chooser, planar[0], presets)
    for stem, _, figure in experiment.report_figures(groups):
        figures[f"{stem}.png"] = figure
    paths = [save(figure, out / name) for name, figure in figures.items()]
    images = "".join(
        f'<h2>{html.escape(p.stem)}</h2><img src="data:image/png;base64,{base64.b64encode(p.read_bytes()).decode()}">'
        for p in paths
    )
    choices = "".join(f"<h2>{chooser}: {field} per 500 executions</h2>{_html_table(rows)}"
                      for field, rows in tables.items() if rows)
    summary = _html_table(summary_table(runs, stepwise))
    page = (f"<!doctype html><meta charset='utf-8'><title>drake-curio report</title>"
            f"<h1>{html.escape(experiment.name)}: {len(runs)} runs</h1>{summary}{choices}{images}")
    write_atomic(out / "report.html", page)
    return out / "report.html"
