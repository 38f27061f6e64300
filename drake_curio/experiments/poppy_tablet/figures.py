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
