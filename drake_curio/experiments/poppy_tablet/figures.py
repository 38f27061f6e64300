"""The poppy-tablet experiment's own figures (tablet metres, seed 001)."""

from __future__ import annotations

import numpy as np

from drake_curio.experiments.poppy_tablet.tablet import ActiveArea
from drake_curio.figures import plt


def touches_figure(outcomes: list[dict], area: ActiveArea = ActiveArea(), title: str = ""):
    """Touched points of episodes (``Outcome.to_json`` dicts) over the tablet
    outline, in tablet metres: each drawing a thin line, M_start a dot."""
    width, height = area.size
    figure, axes = plt.subplots(figsize=(6.4, 6.4 * height / width + 0.6))
    axes.add_patch(plt.Rectangle((0, 0), width, height, fill=False, lw=1.5, color="0.2"))
    starts = []
    for outcome in outcomes:
        if not outcome["touched"]:
            continue
        points = np.asarray(outcome["points"]) * area.size
        strokes = np.asarray(outcome["strokes"])
        for stroke in np.unique(strokes):
            segment = points[strokes == stroke]
            axes.plot(segment[:, 0], segment[:, 1], lw=0.6, alpha=0.5, color="tab:blue")
        starts.append(points[0])
    if starts:
        starts = np.array(starts)
        axes.plot(starts[:, 0], starts[:, 1], "o", ms=3, color="tab:red", label="M_start")
        axes.legend(loc="upper right", fontsize=8)
    axes.set_xlim(-0.01, width + 0.01)
    axes.set_ylim(-0.01, height + 0.01)
    axes.set_aspect("equal")
    axes.set_xlabel("tablet x (m)")
    axes.set_ylabel("tablet y (m)")
    axes.set_title(title or f"{len(starts)} of {len(outcomes)} episodes touched the tablet")
    return figure


SCATTER_POINTS = 4000


def reached_figure(groups: dict[str, list[dict]], demonstrations=None):
    """Seed 001 Fig. 6: per algorithm, the points M_start reached (Omega_1,
    tablet coordinates in [0, 1]^2, every run pooled; the teacher's
    demonstrated M_start as crosses) and the histogram of the lengths l
    (Omega_3's last coordinate) of the drawings.  ``groups``: the loaded runs
    of each algorithm."""
    figure, axes = plt.subplots(len(groups), 2, figsize=(8, 2.6 * len(groups)), squeeze=False)
    bins = np.linspace(0, 1, 21)
    for row, (algorithm, group) in enumerate(groups.items()):
        starts = np.array([e["outcome"]["omega1"] for run in group for e in run["episodes"] if e["outcome"]["touched"]])
        lengths = [e["outcome"]["length"] for run in group for e in run["episodes"] if e["outcome"]["touched"]]
        points, histogram = axes[row]
        shown = starts
        if len(starts) > SCATTER_POINTS:  # a fixed subset keeps the PNG small; the histogram uses them all
            shown = starts[np.random.default_rng(0).choice(len(starts), SCATTER_POINTS, replace=False)]
        if len(shown):
            points.plot(shown[:, 0], shown[:, 1], ".", ms=1.5, alpha=0.4, color="tab:blue")
        if demonstrations is not None:
            points.plot(demonstrations[:, 0], demonstrations[:, 1], "x", ms=5, color="tab:red", label="demonstrations")
            points.legend(fontsize=7, loc="upper right")
        points.set_xlim(0, 1)
        points.set_ylim(0, 1)
        points.set_title(f"{algorithm}: M_start of {len(shown)} of {len(starts)} touches ({len(group)} runs)", fontsize=9)
        histogram.hist(lengths, bins=bins, color="tab:green")
        histogram.set_yscale("log")
        histogram.set_title(f"{algorithm}: length l of the drawings", fontsize=9)
    axes[-1, 0].set_xlabel("tablet x (normalised)")
    axes[-1, 1].set_xlabel("l (normalised by the tablet diagonal)")
    figure.tight_layout()
    return figure
