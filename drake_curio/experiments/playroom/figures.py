"""Figures of a playroom run (seed 004 Figs. 4.1-4.3), drawn from its log
(steps.jsonl lines: :meth:`.experiment.Playroom.step_record`).

``fig4_1_regions.png``        left: SM(t) of every step coloured by the region
                              it ends in (the partition rebuilt from the log's
                              splits), over the robot's (x, y) (static room)
                              or over (f, d) (living toy); right: the
                              predicted distance of S^(t + 1) over the same
                              plane, the last half of the run
``fig4_2_region_errors.png``  each final region's error list (its ancestors'
                              and its own errors, in region time) smoothed
                              over ``SMOOTHING`` errors
``fig4_3_bands.png``          (living toy) the share of steps whistling in
                              each band over a moving window, the first split
                              marked
``regions.png``               the number of regions over steps
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from drake_curio.experiments.base import ReportFigure
from drake_curio.experiments.playroom import toy

SMOOTHING = 25
"""Errors per mean in Fig. 4.2 (the source does not say)."""
WINDOW = 100
"""Steps per share in Fig. 4.3 ("smoothing the selected frequency range in a small moving window")."""


def final_paths(records: list[dict]) -> list[str]:
    """For each step, the path of the region its SM(t) lies in at the end of
    the run: the partition is rebuilt from the splits the log records."""
    cuts: dict[str, tuple[int, float]] = {}
    for record in records:
        if record["split"] is not None:
            cuts[record["region"]] = (int(record["split"][0]), float(record["split"][1]))
    out = []
    for record in records:
        sm, path = np.r_[record["s"], record["m"]], ""
        while path in cuts:
            axis, value = cuts[path]
            path += "01"[not sm[axis] < value]
        out.append(path)
    return out


def region_errors(records: list[dict]) -> dict[str, np.ndarray]:
    """Each final region's error list: the errors of the steps recorded in
    it or in one of its ancestors, in order (seed 004 Sec. 2.2.4: children
    inherit the parent's list)."""
    leaves = sorted(set(final_paths(records)))
    return {leaf: np.array([r["error"] for r in records if leaf.startswith(r["region"])]) for leaf in leaves}


def band_shares(records: list[dict], behaviours=toy.BEHAVIOURS, window: int = WINDOW) -> dict[str, np.ndarray]:
    """Per behaviour, the share of the last ``window`` steps (fewer at the
    start) whose whistle it answered."""
    answered = np.array([r["behaviour"] for r in records])
    shares = {}
    for behaviour in behaviours:
        hits = np.cumsum(answered == behaviour, dtype=float)
        before = np.r_[np.zeros(window), hits[:-window]][: len(hits)]
        shares[behaviour] = (hits - before) / np.minimum(np.arange(1, len(hits) + 1), window)
    return shares


def first_split(records: list[dict]) -> int | None:
    """The step (1-based) of the first split, None without one."""
    return next((k + 1 for k, r in enumerate(records) if r["split"] is not None), None)


def _plane(records, living):
    """The two coordinates of Fig. 4.1 per step and their names."""
    if living:
        return np.array([[r["m"][2], r["s"][0]] for r in records]), ("whistle f", "distance d")
    return np.array([r["s"][:2] for r in records]), ("x (m)", "y (m)")


def run_figures(records: list[dict], config, out: Path, label: str, living: bool) -> list[Path]:
    from drake_curio.figures import plt, save

    out, files = Path(out), []
    if not records:
        return files
    title = f"{label} ({config.mode}): {len(records)} steps"
    plane, names = _plane(records, living)
    paths = final_paths(records)
    leaves = sorted(set(paths))
    colour = np.array([leaves.index(p) for p in paths])
    figure, (left, right) = plt.subplots(1, 2, figsize=(11, 4.5))
    left.scatter(plane[:, 0], plane[:, 1], c=colour % 20, cmap="tab20", s=4)
    left.set_title(f"{len(leaves)} regions of SM(t)")
    late = slice(len(records) // 2, None)
    shown = right.scatter(plane[late, 0], plane[late, 1], c=[r["predicted"][-1] for r in records[late]],
                          cmap="viridis", s=4)
    figure.colorbar(shown, ax=right, label="predicted distance (m)")
    right.set_title("S^(t + 1): predicted distance, last half")
    for ax in (left, right):
        ax.set_xlabel(names[0])
        ax.set_ylabel(names[1])
        if not living:
            ax.plot(config.toy_x, config.toy_y, "ko", ms=7)
            ax.set_aspect("equal")
    figure.suptitle(f"{title} (seed 004 Fig. 4.1)")
    files.append(save(figure, out / "fig4_1_regions.png"))

    figure, ax = plt.subplots(figsize=(8, 4))
    for k, errors in enumerate(region_errors(records).values()):
        if len(errors) >= SMOOTHING:
            smoothed = np.convolve(errors, np.ones(SMOOTHING) / SMOOTHING, mode="valid")
            ax.plot(np.arange(SMOOTHING, len(errors) + 1), smoothed, lw=0.8, color=plt.cm.tab20(k % 20))
    ax.set_yscale("log")
    ax.set_xlabel("region time (errors in the region's list)")
    ax.set_ylabel(f"error e, mean of {SMOOTHING}")
    ax.set_title(f"{title}: smoothed error per region (seed 004 Fig. 4.2)")
    files.append(save(figure, out / "fig4_2_region_errors.png"))

    if living:
        figure, ax = plt.subplots(figsize=(8, 3.5))
        for behaviour, share in band_shares(records, config.behaviours).items():
            ax.plot(np.arange(1, len(records) + 1), share, label=behaviour)
        split = first_split(records)
        if split:
            ax.axvline(split, color="k", ls=":", lw=1, label=f"first split ({split})")
        ax.set_ylim(0, 1)
        ax.set_xlabel("step")
        ax.set_ylabel(f"share of the last {WINDOW} steps")
        ax.set_title(f"{title}: the toy's answers to the whistle (seed 004 Fig. 4.3)")
        ax.legend(fontsize=8)
        files.append(save(figure, out / "fig4_3_bands.png"))

    figure, ax = plt.subplots(figsize=(6, 3))
    ax.plot(np.arange(1, len(records) + 1), [r["regions"] for r in records])
    ax.set_xlabel("step")
    ax.set_ylabel("regions")
    ax.set_title(title)
    files.append(save(figure, out / "regions.png"))
    return files


def report_figures(groups: dict[str, list[dict]], living: bool) -> list[ReportFigure]:
    """Across runs, per algorithm: (living toy) the share of each band over
    time, every run faint beside the mean; the number of regions over steps,
    every run."""
    from drake_curio.figures import plt

    panels = []
    if living:
        figure, axes = plt.subplots(1, len(groups), figsize=(4.2 * len(groups), 3.4), sharey=True, squeeze=False)
        for ax, (algorithm, runs) in zip(axes[0], groups.items()):
            behaviours = runs[0]["config"]["world"].get("behaviours", toy.BEHAVIOURS)
            for k, behaviour in enumerate(behaviours):
                curves = [band_shares(run["episodes"], behaviours)[behaviour] for run in runs]
                for curve in curves:
                    ax.plot(curve, color=f"C{k}", lw=0.5, alpha=0.3)
                length = min(len(c) for c in curves)
                ax.plot(np.mean([c[:length] for c in curves], axis=0), color=f"C{k}", lw=2, label=behaviour)
            ax.set_title(f"{algorithm} ({len(runs)} runs)")
            ax.set_xlabel("step")
            ax.set_ylim(0, 1)
        axes[0][0].set_ylabel(f"share of the last {WINDOW} steps")
        axes[0][0].legend(fontsize=8)
        panels.append(ReportFigure("band_shares", "The whistle's bands chosen over time",
                                   f"Per algorithm, the share of the last {WINDOW} steps whose whistle fell in each "
                                   f"band of the toy's behaviour: thick the mean over runs, faint each run.", figure,
                                   source="seed 004 Figure 4.3"))
    figure, ax = plt.subplots(figsize=(6, 3.2))
    for row, (algorithm, runs) in enumerate(groups.items()):
        for n, run in enumerate(runs):
            ax.plot([r["regions"] for r in run["episodes"]], color=f"C{row}", lw=0.8, label=None if n else algorithm)
    ax.set_xlabel("step")
    ax.set_ylabel("regions")
    ax.legend(fontsize=8)
    panels.append(ReportFigure("regions", "Regions of the sensorimotor space",
                               "The number of regions (leaves of the k-d tree of experts, seed 004 criteria C1 and "
                               "C2) over steps, one line per run.", figure))
    return panels
