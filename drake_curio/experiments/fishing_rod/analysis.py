"""Seed 003's findings as tests at the last evaluation, over finished runs
grouped by their label (``drake-curio analyse DIR [DIR ...]``, run or
compare directories, through :meth:`FishingRodExperiment.analysis
<drake_curio.experiments.fishing_rod.experiment.FishingRodExperiment.analysis>`):
per group (algorithm, and demonstrator for the social learners),
the ``distance`` of every run at the last evaluation (``--at N``: after N
actions), their mean and standard deviation, and
Welch's t-tests of the comparisons the source reports (Sec. V-A, VI-A):
SGIM-D against every other learner for each demonstrator, demonstrator 2
against 1, 3 against 1 and 4 against 3 for SGIM-D, demonstrator 5 against
Random and SAGG-RIAC, and Observation with demonstrators 1 and 2 against 3.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from scipy.stats import ttest_ind

from drake_curio.experiments.fishing_rod.learner import SCHEDULE

COLUMN = "distance"


def explored(records) -> np.ndarray:
    """The outcomes in Y of a run's log records (n, 2): every cast, and of an
    observer's watching only each demonstration's first showing (the one it
    learns from; it watches it again until the next, every SCHEDULE
    actions)."""
    hooks = [r["outcome"]["hook"] for r in records if r["outcome"]["hook"] is not None
             and (r.get("strategy") != "observation" or (r["execution"] == 0 and r["episode"] % SCHEDULE == 0))]
    return np.array(hooks, dtype=float).reshape(-1, 2)


def finals(groups: dict[str, list[dict]], at: int | None = None) -> dict[str, np.ndarray]:
    """Each group's ``distance`` per run (seed order) at the last evaluation,
    or at the evaluation after ``at`` actions (groups that have none left out)."""
    def value(run):
        episodes = list(run["evaluation"]["episode"])
        return run["evaluation"][COLUMN][-1 if at is None else episodes.index(at)]

    return {label: np.array([value(run) for run in sorted(group, key=lambda r: r["config"]["world"]["seed"])])
            for label, group in groups.items() if at is None or at in group[0]["evaluation"]["episode"]}


def exploration(groups: dict[str, list[dict]], at: int | None = None) -> dict[str, dict[str, np.ndarray]]:
    """Per group and run (the first ``at`` actions, or all): the tiles of Y
    (0.1 wide) the outcomes reached, the share of casts landing in Y and the
    casts that diverged (an observer's are the demonstrations it watched)."""
    from drake_curio.experiments.fishing_rod.datasets import tile_of

    found = {}
    for label, group in groups.items():
        rows = {"tiles": [], "landed": [], "diverged": []}
        for run in sorted(group, key=lambda r: r["config"]["world"]["seed"]):
            episodes = run["episodes"][:at]
            hooks = explored(episodes)
            rows["tiles"].append(len(np.unique(tile_of(hooks))) if len(hooks) else 0)
            rows["landed"].append(len(hooks) / len(episodes))
            rows["diverged"].append(sum(bool(e["outcome"].get("diverged")) for e in episodes))
        found[label] = {key: np.array(values) for key, values in rows.items()}
    return found


def exploration_table(found: dict[str, dict[str, np.ndarray]]) -> str:
    lines = ["| group | tiles of Y reached, each run | casts landing in Y | diverged casts |", "|---|---|---|---|"]
    for label, rows in found.items():
        lines.append(f"| {label} | {' / '.join(str(int(t)) for t in rows['tiles'])} | "
                     f"{100 * rows['landed'].mean():.1f} % | {int(rows['diverged'].sum())} |")
    return "\n".join(lines)


def comparisons(groups: dict[str, np.ndarray]) -> list[tuple[str, str]]:
    """The (A, B) pairs of the module docstring present in ``groups``."""
    def social(algorithm, n):
        return f"{algorithm} (demonstrator {n})"

    pairs = []
    for n in range(1, 6):
        mine = social("sgim-d", n)
        others = ["random", "saggriac", social("imitation", n), social("observation", n)]
        pairs += [(mine, other) for other in others]
    pairs += [(social("sgim-d", 2), social("sgim-d", 1)), (social("sgim-d", 3), social("sgim-d", 1)),
              (social("sgim-d", 4), social("sgim-d", 3)), (social("sgim-d", 5), "random"),
              (social("sgim-d", 5), "saggriac"), (social("observation", 1), social("observation", 3)),
              (social("observation", 2), social("observation", 3))]
    return [pair for k, pair in enumerate(pairs) if pair[0] in groups and pair[1] in groups and pair not in pairs[:k]]


def table(groups: dict[str, np.ndarray]) -> str:
    lines = ["| group | runs | distance, each run | mean ± std |", "|---|---|---|---|"]
    for label, values in groups.items():
        spread = values.std(ddof=1) if len(values) > 1 else 0.0
        lines.append(f"| {label} | {len(values)} | {' / '.join(f'{v:.3f}' for v in values)} | "
                     f"{values.mean():.3f} ± {spread:.3f} |")
    lines += ["", "| A | B | mean A − mean B | Welch p | A lower, p < 0.05 |", "|---|---|---|---|---|"]
    for a, b in comparisons(groups):
        x, y = groups[a], groups[b]
        p = ttest_ind(x, y, equal_var=False).pvalue if min(len(x), len(y)) > 1 else float("nan")
        lines.append(f"| {a} | {b} | {x.mean() - y.mean():+.3f} | {p:.3g} | "
                     f"{'yes' if p < 0.05 and x.mean() < y.mean() else 'no'} |")
    return "\n".join(lines)


def curves(groups: dict[str, list[dict]]) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Each group's evaluation times and ``distance`` per run."""
    return {label: (np.asarray(group[0]["evaluation"]["episode"]),
                    np.array([run["evaluation"][COLUMN] for run in group]))
            for label, group in groups.items()}


def write_figures(groups: dict[str, list[dict]], out: Path) -> list[Path]:
    """Fig. 6 (SGIM-D with each demonstrator beside Random and SAGG-RIAC) and
    Fig. 8 (the social learners with demonstrators 1-3) of the runs."""
    from drake_curio.experiments.fishing_rod.figures import errors_figure
    from drake_curio.figures import save

    found = curves(groups)

    def some(labels):
        return {label: found[label] for label in labels if label in found}

    solo = ["random", "saggriac"]
    figures = {"fig6_sgim_d_per_demonstrator.png": errors_figure(
        some(solo + [f"sgim-d (demonstrator {n})" for n in range(1, 6)]), "SGIM-D with each demonstrator (Fig. 6)")}
    for n in (1, 2, 3):
        social = [f"{algorithm} (demonstrator {n})" for algorithm in ("sgim-d", "imitation", "observation")]
        figures[f"fig8_demonstrator_{n}.png"] = errors_figure(some(solo + social), f"demonstrator {n} (Fig. 8)")
    return [save(figure, Path(out) / name) for name, figure in figures.items()]


def analysis(groups: dict[str, list[dict]], at: int | None = None, figures: Path | None = None) -> tuple[str, list[Path]]:
    """The tables (the distances and their tests, then the exploration) and,
    with ``figures``, Figs. 6 and 8 written there."""
    text = table(finals(groups, at)) + "\n\n" + exploration_table(exploration(groups, at))
    return text, [] if figures is None else write_figures(groups, figures)
