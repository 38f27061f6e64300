"""The fishing-rod experiment through the generic runner and the CLI: smoke
runs of the five learners, the teacher's schedule in the log, Observation
never casting, a killed run continuing to the same log, the report's groups
per demonstrator, and the data files' promises (seed 003 Sec. IV-C)."""

import json

import numpy as np
import pytest

from drake_curio import experiments
from drake_curio.cli import main
from drake_curio.experiments.fishing_rod import datasets
from drake_curio.experiments.fishing_rod.experiment import evaluation_goals, load_teacher
from drake_curio.experiments.fishing_rod.learner import FishingLearnerConfig
from drake_curio.experiments.fishing_rod.world import C_ORG, VIA_POINTS, FishingRodConfig
from drake_curio.runner.learning_run import run_learner


def _lines(path):
    return [{k: v for k, v in json.loads(line).items() if k != "wall_seconds"} for line in path.read_text().splitlines()]


def test_sgim_d_imitates_each_demonstration_briefly_then_explores(tmp_path):
    out = tmp_path / "run"
    assert main(["run", "fishing-rod", "--algorithm", "sgim-d", "--demonstrator", "3", "--episodes", "36",
                 "--eval-every", "12", "--seed", "1", "--out", str(out)]) == 0
    records = _lines(out / "episodes.jsonl")
    strategies = [r["strategy"] for r in records]
    assert strategies[:5] == ["imitation"] * 5 and strategies[30:35] == ["imitation"] * 5
    assert set(strategies[5:30]) == {"autonomous"}
    header, *rows = (out / "evaluation.csv").read_text().splitlines()
    assert header.split(",")[:2] == ["episode", "hook"] and "distance" in header
    assert [row.split(",")[0] for row in rows] == ["0", "12", "24", "36"]
    errors = [float(row.split(",")[header.split(",").index("distance")]) for row in rows]
    units = [float(row.split(",")[1]) for row in rows]
    np.testing.assert_allclose(errors, 2 * np.array(units), atol=2e-6)  # Y is twice its unit square (6 decimals logged)
    assert errors[-1] < errors[0] and (out / "explored.png").exists()
    assert main(["replay", str(out), "--episodes", "28..33"]) == 0
    page = (out / "replay-28-33.html").read_text()
    assert page.count("strategy imitation") == 4 and page.count("strategy autonomous") == 2


def test_a_cast_is_replayed_from_its_exact_policy(tmp_path):
    """The second cast of this run lands 1 cm elsewhere when its theta is
    rounded to 9 decimals (and the first misses the water at 1e-10): the
    log holds policies exactly, so the replay executes the same casts."""
    out = tmp_path / "run"
    assert main(["run", "fishing-rod", "--algorithm", "sgim-d", "--episodes", "3", "--eval-every", "3",
                 "--out", str(out)]) == 0
    assert main(["replay", str(out), "--episodes", "0..2"]) == 0


def test_only_the_social_learners_see_the_teacher():
    experiment = experiments.get("fishing-rod")
    config = FishingRodConfig(demonstrator=2)
    for algorithm in ("random", "saggriac", "imitation", "observation", "sgim-d"):
        learner = experiment.make_learner(config, FishingLearnerConfig(algorithm=algorithm), 0)
        assert (learner.teacher is not None) == (algorithm in ("imitation", "observation", "sgim-d"))
        if learner.teacher is not None:
            assert learner.teacher.name == "demonstrator 2" and learner.teacher.schedule == 30


def test_observation_never_casts_and_learns_the_demonstrations_it_is_shown(tmp_path):
    experiment = experiments.get("fishing-rod")
    config = FishingRodConfig(seed=2, demonstrator=1)

    class NoWorld:  # an observer must not simulate anything
        def __init__(self):
            self.config, self.noise_state = config, {}

        def execute(self, theta):
            raise AssertionError("the observer cast")

    experiment_world = experiment.make_world
    experiment.make_world = lambda c: NoWorld()
    try:
        run_learner(experiment, config, FishingLearnerConfig(algorithm="observation"), 61, tmp_path / "obs",
                    eval_every=30)
    finally:
        experiment.make_world = experiment_world
    records = _lines(tmp_path / "obs" / "episodes.jsonl")
    assert {r["strategy"] for r in records} == {"observation"}
    teacher = load_teacher(1)
    shown = [records[n]["demonstration"] for n in (0, 30, 60)]
    for n in (0, 30, 60):
        np.testing.assert_allclose(records[n]["outcome"]["hook"], teacher.demonstrations[records[n]["demonstration"]]
                                   .outcome["hook"], atol=1e-6)
    assert len(set(shown)) == 3


def test_a_killed_imitation_run_continues_to_the_same_log(tmp_path):
    experiment = experiments.get("fishing-rod")
    world, learner = FishingRodConfig(seed=3, demonstrator=2), FishingLearnerConfig(algorithm="imitation")

    def kill_at(n, total):
        if n == 9:
            raise KeyboardInterrupt

    whole, killed = tmp_path / "whole", tmp_path / "killed"
    run_learner(experiment, world, learner, 12, whole, eval_every=6, checkpoint_every=5)
    with pytest.raises(KeyboardInterrupt):
        run_learner(experiment, world, learner, 12, killed, eval_every=6, checkpoint_every=5, progress=kill_at)
    summary = run_learner(experiment, world, learner, 12, killed, eval_every=6, checkpoint_every=5, resume=True)
    assert summary.resumed_at == 5
    assert _lines(killed / "episodes.jsonl") == _lines(whole / "episodes.jsonl")
    assert (killed / "evaluation.csv").read_text() == (whole / "evaluation.csv").read_text()


def test_the_report_groups_social_runs_by_demonstrator(tmp_path, capsys):
    for algorithm, demonstrator in (("random", 1), ("sgim-d", 4), ("sgim-d", 5)):
        assert main(["run", "fishing-rod", "--algorithm", algorithm, "--demonstrator", str(demonstrator),
                     "--actions", "6", "--eval-every", "3", "--out", str(tmp_path / f"{algorithm}{demonstrator}")]) == 0
    assert main(["report", *(str(tmp_path / n) for n in ("random1", "sgim-d4", "sgim-d5")),
                 "--out", str(tmp_path / "report")]) == 0
    page = (tmp_path / "report" / "report.html").read_text()
    assert "sgim-d (demonstrator 4)" in page and "sgim-d (demonstrator 5)" in page and "random (demonstrator" not in page
    assert {"explored.png", "demonstrations_joint1.png"} <= {p.name for p in (tmp_path / "report").glob("*.png")}
    capsys.readouterr()
    assert main(["analyse", *(str(tmp_path / n) for n in ("random1", "sgim-d4", "sgim-d5")),
                 "--figures", str(tmp_path / "analysis")]) == 0  # the experiment's own tests, through the registry
    printed = capsys.readouterr().out
    assert "| sgim-d (demonstrator 4) | random |" in printed and "| sgim-d (demonstrator 5) | random |" in printed
    assert (tmp_path / "analysis" / "fig6_sgim_d_per_demonstrator.png").exists()


def test_the_data_files_keep_their_promises():
    goals = evaluation_goals()
    tiles = datasets.tile_of(goals)
    assert len(np.unique(tiles)) == len(goals) > 100  # one goal per reachable tile
    third = {tuple(d.theta) for d in load_teacher(3).demonstrations}
    fourth, fifth = load_teacher(4).demonstrations, load_teacher(5).demonstrations
    assert all(d.outcome["hook"][0] < 0 for d in fourth) and all(d.outcome["hook"][0] > 0 for d in fifth)
    assert {tuple(d.theta) for d in fourth} | {tuple(d.theta) for d in fifth} <= third
    for demo in load_teacher(3).demonstrations:  # monotone, one shape scaled to the final value, from c_org
        points = VIA_POINTS.to_parameters(demo.theta).points
        np.testing.assert_allclose(points[:, 0], C_ORG, atol=1e-9)
        steps = np.diff(points, axis=1) * np.sign(points[:, 3] - points[:, 0])[:, None]
        assert np.all(steps >= -1e-9)
        span = points[:, 3] - points[:, 0]
        moving = np.abs(span) > 1e-2  # theta is stored to 9 decimals
        shares = (points[moving] - points[moving, :1]) / span[moving, None]
        np.testing.assert_allclose(shares, np.broadcast_to(shares[:1], shares.shape), atol=1e-6)
    for n in (1, 2):
        assert len(load_teacher(n).demonstrations) > 50
