"""The source's comparisons at the last evaluation, from runs' final distances."""

import numpy as np

from drake_curio.experiments.fishing_rod.analysis import comparisons, finals, table


def _groups(runs):
    groups = {}
    for run in runs:
        groups.setdefault(run["label"], []).append(run)
    return groups


def _run(label, algorithm, seed, distances):
    return {"label": label, "algorithm": algorithm, "config": {"episodes": 3000, "eval_every": 1000, "world": {"seed": seed}},
            "evaluation": {"episode": [0, 1000, 2000, 3000], "distance": distances}}


def test_sgim_d_is_tested_against_every_other_learner_and_the_demonstrators_against_each_other():
    runs = []
    for seed in range(4):
        runs.append(_run("random", "random", seed, [0.9, 0.5, 0.4, 0.30 + 0.01 * seed]))
        runs.append(_run("sgim-d (demonstrator 1)", "sgim-d", seed, [0.9, 0.3, 0.2, 0.10 + 0.01 * seed]))
        runs.append(_run("sgim-d (demonstrator 2)", "sgim-d", seed, [0.9, 0.3, 0.2, 0.12 - 0.01 * seed]))
    groups = finals(_groups(runs))
    np.testing.assert_allclose(groups["random"], [0.30, 0.31, 0.32, 0.33])
    np.testing.assert_allclose(finals(_groups(runs), at=1000)["random"], [0.5] * 4)
    assert finals(_groups(runs), at=4000) == {}
    pairs = comparisons(groups)
    assert ("sgim-d (demonstrator 1)", "random") in pairs and ("sgim-d (demonstrator 2)", "sgim-d (demonstrator 1)") in pairs
    assert all(a in groups and b in groups for a, b in pairs)
    text = table(groups)
    row = next(line for line in text.splitlines() if line.startswith("| sgim-d (demonstrator 1) | random |"))
    assert "-0.200" in row and row.endswith("| yes |")  # lower, and significantly
    row = next(line for line in text.splitlines() if line.startswith("| sgim-d (demonstrator 2) | sgim-d (demonstrator 1)"))
    assert row.endswith("| no |")  # equal means: not lower


def test_exploration_counts_tiles_landings_and_divergences():
    from drake_curio.experiments.fishing_rod.analysis import exploration

    run = _run("random", "random", 0, [0.9, 0.5, 0.4, 0.3])
    run["episodes"] = [{"episode": n, "execution": 0, "strategy": "random", "outcome": outcome} for n, outcome in enumerate([
        {"hook": [0.01, 0.01], "diverged": False}, {"hook": [0.02, 0.03], "diverged": False},  # the same 0.1 tile
        {"hook": [-0.55, 0.95], "diverged": False}, {"hook": None, "diverged": True}])]
    found = exploration(_groups([run]))["random"]
    assert found["tiles"].tolist() == [2] and found["landed"].tolist() == [0.75] and found["diverged"].tolist() == [1]
    assert exploration(_groups([run]), at=2)["random"]["tiles"].tolist() == [1]
    watching = _run("observation (demonstrator 1)", "observation", 0, [0.9, 0.5, 0.4, 0.3])
    watching["episodes"] = [{"episode": n, "execution": n % 5, "strategy": "observation",
                             "outcome": {"hook": [0.05 + 0.1 * (n // 30), 0.0], "diverged": False}} for n in range(60)]
    seen = exploration(_groups([watching]))["observation (demonstrator 1)"]
    assert seen["tiles"].tolist() == [2] and seen["landed"].tolist() == [2 / 60]  # each shown once, not 30 times


def test_figs_6_and_8_are_drawn_from_the_groups_present(tmp_path):
    from drake_curio.experiments.fishing_rod.analysis import write_figures

    runs = [_run(label, label.split(" ")[0], seed, [2.8, 0.5, 0.4, 0.3 - 0.01 * seed])
            for label in ("random", "sgim-d (demonstrator 3)") for seed in range(2)]
    names = sorted(path.name for path in write_figures(_groups(runs), tmp_path))
    assert names == ["fig6_sgim_d_per_demonstrator.png", "fig8_demonstrator_1.png", "fig8_demonstrator_2.png",
                     "fig8_demonstrator_3.png"]
    assert all((tmp_path / name).stat().st_size > 10_000 for name in names)
