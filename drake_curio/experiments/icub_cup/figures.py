"""Figures of a CCSA run on the iCub cup (seed 002 Figs. 8b-c, 9b-c, 11b,
12g), drawn from its log (steps.jsonl lines: :meth:`.experiment.IcubCup.step_record`).

``ccsa_events.png``     topples, grasps, drops and external rewards so far, over steps
``fig8bc_modules.png``  the adaptive modules' slow feature y and error xi per
                        ROC node over module time (samples since each was
                        created), delta, and where modules froze
``fig11b_internal_reward.png``  Curious Dr. MISFA's R_int(s, a) over its iterations
``fig9a_cluster_centres.png``  each frozen module's ROC centres over the grid
``fig9bc_policies.png`` each target option's last policy as arrows on the
                        grid, per feature state (a circle: Hand-close, a
                        cross: Hand-open)

From an agent (a run's checkpoint, :func:`model_figures`):

``fig12af_target_K_reward.png``  target option K's reward model R(s, a)
                        (eq. 13) per action over the grid, one row per
                        discretised feature state
``fig10_biased_K.png``  the biased-initialisation option of target option
                        K: (b) the target's normalised value max_a Q (its
                        initial reward), (d-i) its LSPI-Exploration reward
                        per action, learnt from the novelty signal
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from drake_curio.experiments.base import ReportFigure
from drake_curio.experiments.icub_cup.analysis import step_events
from drake_curio.experiments.icub_cup.systems import ACTIONS, STEPS


def events(records: list[dict]) -> dict[str, np.ndarray]:
    """Per step of a log, whether the step toppled the cup, began a grasp,
    ended one (as :func:`.analysis.step_events` counts them: a topple only
    from a standing cup, not a down cup rolling past 45 degrees), and
    whether it earned an external reward."""
    happened = step_events(records)
    return {"topples": happened["toppled"], "grasps": happened["grasp"], "drops": happened["drop"],
            "external rewards": np.array([r["reward"] > 0 for r in records], dtype=bool)}


def ccsa_figures(records: list[dict], out: Path, label: str) -> list[Path]:
    from drake_curio.figures import moving_average, plt, save
    from drake_curio.learning.misfa import MisfaConfig

    out = Path(out)
    files = []
    steps = np.arange(1, len(records) + 1)
    figure, ax = plt.subplots(figsize=(8, 3))
    for name, happened in events(records).items():
        ax.plot(steps, np.cumsum(happened), label=f"{name} ({int(happened.sum())})")
    ax.set_xlabel("step")
    ax.set_ylabel("so far")
    ax.set_title(f"{label}: what the hand did to the cup")
    ax.legend(fontsize=8)
    files.append(save(figure, out / "ccsa_events.png"))

    iterations = [(k, r["misfa"]) for k, r in enumerate(records) if r.get("misfa")]
    trained = [(k, m) for k, m in iterations if m["y"]]
    if trained:
        delta = trained[-1][1].get("delta", MisfaConfig().delta)
        figure, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 5), sharex=True)
        modules = []  # per module: module time, y, xi, the module time it froze at (None if not)
        for _, m in trained:
            n = len(m["y"])
            t = np.arange(m["module_samples"] - n + 1, m["module_samples"] + 1)
            if not modules or t[0] == 1:
                modules.append([[], [], [], None])
            current = modules[-1]
            current[0].extend(t)
            current[1].extend(m["y"])
            current[2].extend(m["xi"])
            if m["frozen"]:
                current[3] = int(t[-1])
        for index, (t, y, xi, frozen) in enumerate(modules):
            colour = f"C{index % 10}"
            ema = moving_average(xi, 0.05)
            ax1.plot(t, y, lw=0.6, color=colour)
            ax2.plot(t, xi, lw=0.5, color=colour, alpha=0.6)
            ax2.plot(t, ema, lw=1.2, color=colour, ls="--", label="moving average (0.05)" if index == 0 else None)
            if frozen is not None:
                for ax in (ax1, ax2):
                    ax.axvline(frozen, color=colour, ls=":", lw=0.8)
        module = len(modules) - 1
        ax1.set_ylabel("y (slow feature)")
        ax1.set_title(f"(b) adaptive modules' IncSFA output over module time ({module + 1} modules; dotted: frozen)")
        ax2.axhline(delta, color="k", ls="--", lw=0.8, label=f"delta = {delta}")
        ax2.set_ylabel("xi per ROC node")
        ax2.set_xlabel("module time (samples)")
        ax2.set_title("(c) ROC estimation error")
        ax2.legend(fontsize=8)
        files.append(save(figure, out / "fig8bc_modules.png"))
    if iterations:
        figure, ax = plt.subplots(figsize=(8, 3))
        size = max(len(m["internal_reward"]) for _, m in iterations)
        for stream in range(size):
            for action, name in enumerate(("stay", "switch")):
                values = [m["internal_reward"][stream][action] if stream < len(m["internal_reward"]) else np.nan
                          for _, m in iterations]
                ax.plot(range(1, len(iterations) + 1), values, lw=0.8, label=f"s_int {stream + 1}, {name}")
        ax.set_xlabel("Curious Dr. MISFA iteration")
        ax.set_ylabel("R_int(s, a)")
        ax.set_title("(11b) internal reward")
        ax.legend(fontsize=7, ncol=2)
        files.append(save(figure, out / "fig11b_internal_reward.png"))
        frozen = [m["centres"] for _, m in iterations if m.get("centres")]
        if frozen:
            files.append(_centres_figure(frozen, out, plt, save))
        policies = iterations[-1][1]["policies"]
        if policies:
            files.append(_policy_figure(policies, out, plt, save))
    return files


def _policy_figure(policies, out, plt, save):
    """Figs. 9b-c / 12g: each target option's policy over (node, feature states)."""
    from drake_curio.experiments.icub_cup.roadmap import load_roadmap
    from drake_curio.learning.ccsa import augmented_state

    spec = load_roadmap().spec
    panels = [(k, bits) for k, policy in enumerate(policies) for bits in np.ndindex(*(2,) * (k + 1))]
    figure, axes = plt.subplots(1, len(panels), figsize=(3.2 * len(panels), 3.2), squeeze=False)
    for ax, (k, bits) in zip(axes[0], panels):
        policy = np.asarray(policies[k])
        for i in range(spec.columns):
            for j in range(spec.rows):
                name = ACTIONS[int(policy[augmented_state(i * spec.rows + j, bits, len(bits))])]
                if name in STEPS:
                    di, dj = STEPS[name]
                    ax.arrow(i, j, 0.35 * di, 0.35 * dj, head_width=0.15, length_includes_head=True)
                else:
                    ax.plot(i, j, "o" if name == "Hand-close" else "x", color="tab:red", ms=6, mfc="none")
        ax.set_xlim(-0.7, spec.columns - 0.3)
        ax.set_ylim(-0.7, spec.rows - 0.3)
        ax.set_aspect("equal")
        ax.set_title(f"target option {k + 1}, features {''.join('+' if b else '-' for b in bits)}", fontsize=8)
        ax.set_xlabel("S_x (node i)")
    axes[0][0].set_ylabel("S_y (node j)")
    return save(figure, Path(out) / "fig9bc_policies.png")


def first_reward(records: list[dict]) -> int | None:
    """The step (1-based) of the first external reward, None without one."""
    return next((k + 1 for k, r in enumerate(records) if r["reward"] > 0), None)


def report_figures(groups: dict[str, list[dict]]) -> list[ReportFigure]:
    """Across runs: the steps to the first external reward per run (a run
    without one drawn at its length, hollow), and each run's topples and
    grasps over steps."""
    from drake_curio.figures import plt

    figure, ax = plt.subplots(figsize=(6, 3))
    for row, runs in enumerate(groups.values()):
        for run in runs:
            records = run["episodes"]
            first = first_reward(records)
            ax.plot(first or len(records), row, "o", color=f"C{row}", mfc=None if first else "none", ms=8)
    ax.set_yticks(range(len(groups)), list(groups))
    ax.set_xlabel("steps to the first external reward (hollow: none within the run)")
    panels = [ReportFigure("first_external_reward", "Steps to the first external reward",
                           "One dot per run: the step at which the cup was first placed (pick-and-place's external "
                           "reward); hollow, a run that never got it, drawn at its length.", figure)]
    figure, axes = plt.subplots(1, 2, figsize=(10, 3.2))
    for row, (algorithm, runs) in enumerate(groups.items()):
        for n, run in enumerate(runs):
            happened = events(run["episodes"])
            label = algorithm if n == 0 else None
            axes[0].plot(np.cumsum(happened["topples"]), color=f"C{row}", lw=0.8, label=label)
            axes[1].plot(np.cumsum(happened["grasps"]), color=f"C{row}", lw=0.8, label=label)
    for ax, what in zip(axes, ("topples", "grasps")):
        ax.set_xlabel("step")
        ax.set_ylabel(f"{what} so far")
        ax.legend(fontsize=8)
    panels.append(ReportFigure("topples_and_grasps", "Topples and grasps",
                               "The cumulative topples and grasps of the cup over steps, one line per run.", figure))
    return panels


def _centres_figure(frozen, out, plt, save):
    """Fig. 9a: each frozen module's ROC cluster centres over the grid, coloured by their sign."""
    from drake_curio.experiments.icub_cup.roadmap import load_roadmap

    rows = load_roadmap().spec.rows
    figure = plt.figure(figsize=(5 * len(frozen), 4.5))
    for k, centres in enumerate(frozen):
        ax = figure.add_subplot(1, len(frozen), k + 1, projection="3d")
        for index, node in enumerate(centres):
            i, j = divmod(index, rows)
            for c in node:
                ax.scatter(i, j, c, c="tab:red" if c >= 0 else "gold", s=12)
        ax.set_xlabel("S_x (node i)")
        ax.set_ylabel("S_y (node j)")
        ax.set_zlabel("y")
        ax.set_title(f"(9a) module {k + 1}: ROC centres", fontsize=9)
    return save(figure, Path(out) / "fig9a_cluster_centres.png")


def _grid_rows(table: np.ndarray, columns: int, rows: int) -> list[tuple[str, np.ndarray]]:
    """A table over augmented states (node x 2^depth feature bits, the
    bits last, :func:`~drake_curio.learning.ccsa.augmented_state`) split
    per feature state: [(label, values (nodes, ...))]."""
    nodes = columns * rows
    depth = int(round(np.log2(table.shape[0] // nodes)))
    per_bits = table.reshape(nodes, 2 ** depth, *table.shape[1:])
    return [("features " + "".join("+" if b else "-" for b in bits), per_bits[:, index])
            for index, bits in enumerate(np.ndindex(*(2,) * depth))]


def _heatmaps(grid, titles, columns: int, rows: int, out: Path, title: str, shared: bool = True):
    """One heat map per (row label, column) of ``grid`` [(label, (nodes, k))]
    over the nodes' (i, j) (i to the right, j up); one colour scale for
    all, or (``shared=False``) one per column, its top in the title."""
    from drake_curio.figures import plt, save

    tops = np.array([max(float(values[:, c].max()) for _, values in grid) for c in range(len(titles))])
    tops = np.where(tops > 0, tops, 1.0)
    if shared:
        tops[:] = tops.max()
    figure, axes = plt.subplots(len(grid), len(titles), figsize=(2.1 * len(titles), 1.5 * len(grid) + 0.7),
                                squeeze=False)
    for r, (label, values) in enumerate(grid):
        for c, name in enumerate(titles):
            ax = axes[r][c]
            ax.imshow(values[:, c].reshape(columns, rows).T, origin="lower", vmin=0.0, vmax=tops[c], cmap="viridis")
            ax.set_xticks([])
            ax.set_yticks([])
            ax.set_title(f"{name}, {label}" + ("" if shared else f"\n(top {tops[c]:.2g})"), fontsize=7)
    figure.suptitle(f"{title}\nnode i to the right, j up; colour 0 (dark) to "
                    f"{'%.2g' % tops.max() if shared else 'each top'} (yellow)", fontsize=9)
    return save(figure, out)


def model_figures(agent, out: Path) -> list[Path]:
    """Figs. 10 and 12a-f of a :class:`~drake_curio.learning.ccsa.CcsaAgent`
    (module docstring): every target option's reward model, and every
    biased-initialisation option's initial and learnt reward.  The models
    are those of the agent as it is (a run's end): a target option goes on
    learning after it is made, so its value here is not the one its
    biased option started from."""
    from drake_curio.experiments.icub_cup.roadmap import load_roadmap
    from drake_curio.learning.options import LspiExploration, biased_initial_reward

    spec, out = load_roadmap().spec, Path(out)
    files = []
    biased = [option for option in agent.options if option.depth and isinstance(option.policy, LspiExploration)]
    for k, target in enumerate(agent.targets):
        files.append(_heatmaps(_grid_rows(target.R, spec.columns, spec.rows),
                               ACTIONS, spec.columns, spec.rows,
                               out / f"fig12af_target_{k + 1}_reward.png",
                               f"(12a-f) target option {k + 1}: reward model R(s, a), eq. 13 (max {target.R.max():.2f})"))
        if k < len(biased):
            value = biased_initial_reward(target).max(axis=1, keepdims=True)
            table = np.concatenate([value, biased[k].policy.R], axis=1)
            files.append(_heatmaps(_grid_rows(table, spec.columns, spec.rows),
                                   ("(b) normalised value",) + tuple(f"(d-i) {a}" for a in ACTIONS),
                                   spec.columns, spec.rows, out / f"fig10_biased_{k + 1}.png",
                                   f"(10) the biased option of target option {k + 1}: the target's normalised value "
                                   f"(b) and the option's LSPI-Exploration reward (d-i)", shared=False))
    return files
