"""The icub-toys experiment through the generic runner and the CLI: a short
SGIM-ACTS run (episodes of two trials on one toy with one strategy, the
recogniser's competence logged, the database evaluated), a run killed
after a checkpoint continuing to the same log, and the report's figures."""

import json

import numpy as np
import pytest

from drake_curio import experiments
from drake_curio.cli import main
from drake_curio.experiments.icub_toys.learner import STRATEGIES, IcubToysLearnerConfig
from drake_curio.experiments.icub_toys.views import TOYS
from drake_curio.experiments.icub_toys.world import IcubToysConfig
from drake_curio.runner.learning_run import run_learner


@pytest.fixture(autouse=True)
def cache(tmp_path_factory, monkeypatch):
    monkeypatch.setenv("DRAKE_CURIO_CACHE", str(tmp_path_factory.getbasetemp() / "cache"))


def _lines(path):
    return [{k: v for k, v in json.loads(line).items() if k != "wall_seconds"} for line in path.read_text().splitlines()]


def test_a_short_run_logs_episodes_of_one_toy_and_strategy_and_evaluates_the_recogniser(tmp_path):
    out = tmp_path / "run"
    assert main(["run", "icub-toys", "--algorithm", "sgim-acts", "--episodes", "6", "--eval-every", "3",
                 "--database", "2", "--seed", "1", "--out", str(out)]) == 0
    records = _lines(out / "episodes.jsonl")
    assert len(records) == 6
    for episode in (records[:2], records[2:4], records[4:]):
        assert len({(r["goal"], r["strategy"]) for r in episode}) == 1
        assert episode[0]["goal"] in TOYS and episode[0]["strategy"] in STRATEGIES
        assert all(r["outcome"]["toy"] == r["goal"] for r in episode)
        assert all(-1.0 <= r["competence"] for r in episode)
    assert records[0]["competence"] == -1.0  # nothing known yet: gamma = c1
    # the opening (seed 000 Sec. V-B): the caregiver presents each object in turn, one ask episode each
    assert [(r["goal"], r["strategy"], r["chosen"]) for r in records] == [
        (toy, "ask", "opening") for toy in TOYS[:3] for _ in range(2)]
    header, *rows = (out / "evaluation.csv").read_text().splitlines()
    assert header == "episode,correct," + ",".join(f"f_{toy}" for toy in sorted(TOYS))
    assert [row.split(",")[0] for row in rows] == ["0", "3", "6"]
    correct = [float(row.split(",")[1]) for row in rows]
    assert correct[0] == 0 and 0 <= correct[-1] <= 10 and correct[-1] >= 2  # the toys seen are recognised
    assert (out / "f_measure.png").exists()
    assert main(["report", str(out), "--out", str(tmp_path / "report")]) == 0
    figures = {p.name for p in (tmp_path / "report").glob("*.png")}
    assert {"recognised_over_time.png", "shares.png", "evaluation_correct.png"} <= figures
    assert any(name.startswith("f_measure_sgim-acts_unbiased") for name in figures)
    # The replay simulates the trials again (the world's part of each outcome checked) and shows trials 4 and 5.
    assert main(["replay", str(out), "--episodes", "4..5"]) == 0
    page = (out / "replay-4-5.html").read_text()
    assert page.count(f"goal {records[4]['goal']}") == 2 and f"strategy {records[4]['strategy']}" in page


def test_a_run_killed_after_a_checkpoint_continues_to_the_same_log(tmp_path):
    experiment = experiments.get("icub-toys")
    world, learner = IcubToysConfig(seed=3, teacher="biased", database=1), IcubToysLearnerConfig(algorithm="random")

    def kill_at_five(n, total):
        if n == 5:
            raise KeyboardInterrupt

    whole, killed = tmp_path / "whole", tmp_path / "killed"
    run_learner(experiment, world, learner, 7, whole, eval_every=3, checkpoint_every=3)
    with pytest.raises(KeyboardInterrupt):
        run_learner(experiment, world, learner, 7, killed, eval_every=3, checkpoint_every=3, progress=kill_at_five)
    assert len(_lines(killed / "episodes.jsonl")) == 5
    summary = run_learner(experiment, world, learner, 7, killed, eval_every=3, checkpoint_every=3, resume=True)
    assert summary.resumed_at == 3
    assert _lines(killed / "episodes.jsonl") == _lines(whole / "episodes.jsonl")
    assert (killed / "evaluation.csv").read_text() == (whole / "evaluation.csv").read_text()


def test_the_learner_configuration_names_its_own_presets():
    with pytest.raises(ValueError, match="IcubToysLearnerConfig.algorithm='saggriac'; allowed: sgim-acts, random"):
        IcubToysLearnerConfig(algorithm="saggriac")
    assert experiments.get("icub-toys").presets == ("sgim-acts", "random")
    assert np.isclose(IcubToysLearnerConfig().cost("ask"), 3.0)


def test_the_learner_inside_the_diagram_makes_the_runner_path_s_run(tmp_path):
    """The CuriosityController in the world's Diagram (one event per trial,
    the trial performed as world events just after it, its view absorbed at
    the next event) chooses the trials the runner's path does for the same
    seeds: the same policies, toys and strategies, and it judges and learns
    every view.  The competences are not the same: between two events the
    world runs on for the rest of the period, and a toy not yet at rest
    (a toy on its side creeps, a bear rolls) starts the next trial elsewhere."""
    from drake_curio.experiments.icub_toys.world import IcubToysWorld, run_curious_toys
    from drake_curio import seeds
    from drake_curio.runner.interaction import EpisodicRun

    experiment, config, learner_config = experiments.get("icub-toys"), IcubToysConfig(seed=4, database=1), \
        IcubToysLearnerConfig()
    path = EpisodicRun(experiment, config, learner_config)
    records = [path.execute(i) for i in range(4)]
    learner = experiment.make_learner(config, learner_config, seeds.learner(config.seed))
    world = IcubToysWorld(config, learner=learner)
    run_curious_toys(world, 4)
    inside = world.controller.learner_state(world.controller.GetMyContextFromRoot(world.context)).learner
    np.testing.assert_array_equal(inside.memory.thetas, path.learner.memory.thetas)
    outcomes = "outcomes.object"  # the toys' labels, one-hot
    np.testing.assert_array_equal(inside.memory.to_arrays()[outcomes], path.learner.memory.to_arrays()[outcomes])
    assert [r["goal"] for r in records] == [TOYS[i] for i in np.argmax(inside.memory.to_arrays()[outcomes], axis=1)]
    mine = [(tuple(g), s, c) for leaf in inside.trees["object"].leaves() for g, s, c in leaf.entries]
    theirs = [(tuple(g), s, c) for leaf in path.learner.trees["object"].leaves() for g, s, c in leaf.entries]
    assert len(mine) == 2 and [m[:2] for m in mine] == [t[:2] for t in theirs]
    assert all(-1.0 <= m[2] for m in mine)
    assert set(inside.models["object"].recognizer.labels) == {r["goal"] for r in records}
