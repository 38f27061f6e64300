"""Seed 003's figures: the outcomes explored (Fig. 7), the demonstrated
trajectories of joint 1 (Fig. 9), the demonstration sets and evaluation
goals in Y (Fig. 5), and a Meshcat replay of casts."""

from __future__ import annotations


import numpy as np

from drake_curio.figures import plt

BINS = 20


def explored_figure(panels: list[tuple[str, np.ndarray]], columns: int = 4):
    """One 2-D histogram of outcomes in Y per (title, hooks (n, 2)) panel
    (Fig. 7), counts on a log scale (random casts pile up at the natural
    position)."""
    from matplotlib.colors import LogNorm

    rows = max(1, -(-len(panels) // columns))
    figure, axes = plt.subplots(rows, columns, figsize=(3.0 * columns, 2.9 * rows), squeeze=False)
    for ax in axes.ravel():
        ax.set_visible(False)
    for ax, (title, hooks) in zip(axes.ravel(), panels):
        ax.set_visible(True)
        if len(hooks):
            ax.hist2d(hooks[:, 0], hooks[:, 1], bins=BINS, range=[[-1, 1], [-1, 1]], cmap="magma", cmin=1, norm=LogNorm())
        ax.set_xlim(-1, 1)
        ax.set_ylim(-1, 1)
        ax.set_aspect("equal")
        ax.set_title(f"{title}\n{len(hooks)} outcomes", fontsize=7)
        ax.set_xlabel("y1", fontsize=7)
        ax.set_ylabel("y2", fontsize=7)
        ax.tick_params(labelsize=6)
    figure.tight_layout()
    return figure


def errors_figure(curves: dict[str, tuple[np.ndarray, np.ndarray]], title: str):
    """Mean distance to the evaluation goals over the actions, one line per
    group (label -> (actions, distances (runs, evaluations))), the mean and
    each run's curve thin beside it (Figs. 6 and 8)."""
    figure, axes = plt.subplots(figsize=(6.4, 4.2))
    for k, (label, (x, ys)) in enumerate(curves.items()):
        colour, kept = f"C{k % 10}", np.asarray(x) > 0  # nothing reached before the first action: the diagonal
        x, ys = np.asarray(x)[kept], np.asarray(ys)[:, kept]
        for y in ys:
            axes.plot(x, y, color=colour, lw=0.5, alpha=0.35)
        axes.plot(x, ys.mean(axis=0), color=colour, lw=2, marker="o", ms=3, label=f"{label} (n={len(ys)})")
    axes.set_yscale("log")
    axes.set_xlabel("actions")
    axes.set_ylabel("mean distance to the evaluation goals (Y)")
    axes.set_title(title, fontsize=10)
    axes.legend(fontsize=7)
    figure.tight_layout()
    return figure


def demonstrations_figure(teachers: dict):
    """Joint 1's demonstrated trajectories, one panel per demonstrator (Fig. 9);
    ``teachers``: demonstrator number -> its Teacher."""
    from drake_curio.experiments.fishing_rod.world import VIA_POINTS

    figure, axes = plt.subplots(1, len(teachers), figsize=(4 * len(teachers), 3), sharey=True, squeeze=False)
    for ax, (n, teacher) in zip(axes[0], teachers.items()):
        demos = teacher.demonstrations
        for demo in demos:
            tau = VIA_POINTS.to_parameters(demo.theta).tau
            t = np.linspace(0.0, tau, 60)
            ax.plot(t, VIA_POINTS.positions(demo.theta, t)[:, 0], lw=0.6, alpha=0.6)
        ax.set_title(f"demonstrator {n}: {len(demos)} demonstrations", fontsize=9)
        ax.set_xlabel("time (s)")
    axes[0][0].set_ylabel("joint 1 (rad)")
    figure.tight_layout()
    return figure


def demonstration_sets_figure(goals: np.ndarray, teachers: dict):
    """The evaluation goals and each demonstrator's outcomes in Y (Fig. 5);
    ``teachers``: demonstrator number -> its Teacher."""
    figure, axes = plt.subplots(1, 1 + len(teachers), figsize=(3 * (1 + len(teachers)), 3.1))
    panels = [(f"{len(goals)} evaluation goals", goals)]
    for n, teacher in teachers.items():
        hooks = np.array([d.outcome["hook"] for d in teacher.demonstrations])
        panels.append((f"demonstrator {n}: {len(hooks)}", hooks))
    for ax, (title, points) in zip(axes, panels):
        ax.plot(points[:, 0], points[:, 1], ".", ms=2.5)
        ax.set_xlim(-1, 1)
        ax.set_ylim(-1, 1)
        ax.set_aspect("equal")
        ax.set_title(title, fontsize=8)
    figure.tight_layout()
    return figure
