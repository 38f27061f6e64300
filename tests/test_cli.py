import pytest

from drake_curio.cli import main
from drake_curio.experiments.poppy_tablet.experiment import EXPERIMENT


def test_scenes_lists_every_scene(capsys):
    assert main(["scenes"]) == 0
    out = capsys.readouterr().out
    for scene in ["poppy-tablet", "icub-table", "icub-cup", "icub-toys"]:
        assert scene in out


@pytest.mark.parametrize(
    "argv, message",
    [
        (["view", "mars"], "unknown scene 'mars'; valid scenes: fishing-rod, icub-cup, icub-table, icub-toys, planar-arm, "
                           "playroom-static, playroom-toy, poppy-tablet"),
        (["snapshot", "mars", "--camera", "x", "--out", "x.png"], "unknown scene 'mars'"),
        (["snapshot", "poppy-tablet", "--camera", "eye", "--out", "x.png"], "valid cameras: tablet_camera"),
    ],
)
def test_bad_names_exit_2_with_one_line(argv, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert not (tmp_path / "x.png").exists()


def test_bad_number_is_a_usage_error(capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["view", "poppy-tablet", "--seconds", "-1"])
    assert exit_.value.code == 2


def test_snapshot_command_writes_files(tmp_path, capsys):
    out = tmp_path / "shot.png"
    assert main(["snapshot", "icub-cup", "--camera", "overhead", "--out", str(out)]) == 0
    assert out.exists() and (tmp_path / "shot_depth.png").exists()


def test_run_random_writes_the_log_and_the_touch_plot_and_never_overwrites(tmp_path, capsys):
    import json

    out = tmp_path / "run"
    assert main(["run", "poppy-tablet", "--policy", "random", "--episodes", "30", "--seed", "4", "--out", str(out)]) == 0
    lines = (out / "episodes.jsonl").read_text().splitlines()
    records = [json.loads(line) for line in lines]
    assert [r["episode"] for r in records] == list(range(30))
    assert all(len(r["theta"]) == 37 and "omega1" in r["outcome"] and r["wall_seconds"] > 0 for r in records)
    assert (out / "touches.png").stat().st_size > 1000
    summary = capsys.readouterr().out
    assert "30 episodes" in summary
    before = (out / "episodes.jsonl").read_bytes()
    assert main(["run", "poppy-tablet", "--episodes", "5", "--out", str(out)]) == 2
    assert "already holds a run" in capsys.readouterr().err
    assert (out / "episodes.jsonl").read_bytes() == before


def test_run_is_reproducible_from_its_seed(tmp_path):
    import json

    for name in ("a", "b"):
        assert main(["run", "poppy-tablet", "--episodes", "20", "--seed", "9", "--out", str(tmp_path / name)]) == 0
    def strip(path):
        return [{k: v for k, v in json.loads(line).items() if k != "wall_seconds"} for line in path.read_text().splitlines()]

    assert strip(tmp_path / "a" / "episodes.jsonl") == strip(tmp_path / "b" / "episodes.jsonl")


@pytest.mark.parametrize(
    "argv, message",
    [
        (["run", "poppy-fishing", "--episodes", "5"],
         "unknown experiment 'poppy-fishing'; valid: fishing-rod, icub-cup, icub-toys, planar-arm, playroom-static, "
         "playroom-toy, poppy-tablet"),
        (["run", "poppy-tablet", "--policy", "greedy", "--episodes", "5"], "unknown policy 'greedy'"),
        (["run", "poppy-tablet", "--mode", "fast", "--episodes", "5"], "unknown mode 'fast'; valid: kinematic, dynamic"),
    ],
)
def test_run_bad_choices_exit_2_with_one_line(argv, message, capsys, tmp_path):
    assert main(argv + ["--out", str(tmp_path / "x")]) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "x").exists()


def test_run_needs_a_positive_episode_count(capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["run", "poppy-tablet", "--episodes", "0"])
    assert exit_.value.code == 2


def test_run_algorithm_writes_config_log_and_evaluation_and_report_reads_them(tmp_path, capsys):
    import csv
    import json

    dirs = []
    for algorithm in ("random", "sgim-actscl"):
        out = tmp_path / algorithm
        assert main(["run", "poppy-tablet", "--algorithm", algorithm, "--episodes", "60", "--eval-every", "20",
                     "--seed", "1", "--out", str(out)]) == 0
        config = json.loads((out / "config.json").read_text())
        assert config["learner"]["algorithm"] == algorithm and config["episodes"] == 60
        rows = list(csv.DictReader((out / "evaluation.csv").read_text().splitlines()))
        assert [int(r["episode"]) for r in rows] == [0, 20, 40, 60]
        assert float(rows[-1]["overall"]) <= float(rows[0]["overall"])  # an empty memory is the worst
        records = [json.loads(line) for line in (out / "episodes.jsonl").read_text().splitlines()]
        assert len(records) == 60 and {"strategy", "task_space", "goal", "competence"} <= set(records[0])
        dirs.append(str(out))
    assert main(["run", "poppy-tablet", "--algorithm", "random", "--episodes", "5", "--out", dirs[0]]) == 2
    assert main(["run", "poppy-tablet", "--algorithm", "greedy", "--episodes", "5", "--out", str(tmp_path / "g")]) == 2
    assert "unknown algorithm 'greedy'" in capsys.readouterr().err
    assert main(["report", *dirs, "--out", str(tmp_path / "report")]) == 0
    page = (tmp_path / "report" / "report.html").read_text()
    figures = {p.name for p in (tmp_path / "report").glob("*.png")}
    assert figures == {"error_omega1.png", "error_omega2.png", "error_omega3.png", "error_overall.png",
                       "strategy_over_time.png", "task_space_over_time.png", "strategy_x_task_space.png",
                       "interest_map_omega1.png", "reached_and_lengths.png"}
    assert "sgim-actscl" in page and page.count("data:image/png;base64") == len(figures)
    assert main(["report", str(tmp_path / "nothing")]) == 2


@pytest.mark.parametrize("content, message", [
    ('{"learner": {"p_rando": 0.1}}', "learner: unknown parameter 'p_rando'; valid: algorithm, executions_per_goal"),
    ('{"learner": {"window": 2.5}}', "learner.window must be an integer, not 2.5"),
    ('{"learner": {"p_random": 3}}', "learner: LearnerConfig.p_random=3.0; must be in [0, 1]"),
    ('{"world": {"noise": {"execution_std": -1}}}', "world.noise: TabletNoise.execution_std=-1.0; must be in [0, 0.1]"),
    ('{"world": {"seed": 3}}', "set world.seed with --seed"),
    ('{"teacher": {}}', "unknown section 'teacher'; valid: learner, world"),
    ('[1, 2]', "must hold a JSON object, not list"),
    ('{"learner": ', "is not valid JSON"),
    ('{"world": 5}', "world must be a mapping of parameters, not int"),
    ('{"learner": {"window": 1}}', "LearnerConfig.window=1; must be >= 2"),
    ('{"learner": {"imitation_std": -0.1}}', "LearnerConfig.imitation_std=-0.1; must be >= 0"),
    ('{"learner": {"costs": {"autonomus": 2}}}', "costs names 'autonomus', not a strategy"),
    ('{"world": {"tau_min": 2.0}}', "need 0 < tau_min <= tau_max"),
])
def test_a_bad_config_file_is_one_line_and_exit_2(content, message, tmp_path, capsys):
    config = tmp_path / "config.json"
    config.write_text(content)
    out = tmp_path / "run"
    code = main(["run", "poppy-tablet", "--algorithm", "saggriac", "--episodes", "5", "--config", str(config),
                 "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2 and message in err and err.count("\n") == 1 and not out.exists()


def test_a_config_file_sets_learner_and_world_parameters_and_resume_is_for_learners(tmp_path, capsys):
    import json

    config = tmp_path / "config.json"
    config.write_text('{"learner": {"window": 10, "costs": {"autonomous": 1, "imitation": 3}}, "world": {"noise": null}}')
    out = tmp_path / "run"
    assert main(["run", "poppy-tablet", "--algorithm", "sgim-actscl", "--episodes", "12", "--config", str(config),
                 "--out", str(out)]) == 0
    stored = json.loads((out / "config.json").read_text())
    assert stored["learner"]["window"] == 10 and stored["learner"]["costs"] == [["autonomous", 1.0], ["imitation", 3.0]]
    assert stored["world"]["noise"] is None
    assert "final evaluation" in capsys.readouterr().out
    assert main(["run", "poppy-tablet", "--policy", "random", "--episodes", "5", "--resume", "--out", str(out)]) == 2
    assert "--resume goes with --algorithm, not --policy random" in capsys.readouterr().err


def test_paths_and_seeds_the_user_gave_wrong_are_one_line(tmp_path, capsys):
    blocker = tmp_path / "a-file"
    blocker.write_text("not a directory")
    assert main(["run", "poppy-tablet", "--algorithm", "random", "--episodes", "3", "--out", str(blocker)]) == 2
    err = capsys.readouterr().err
    assert f"cannot use {blocker}" in err and err.count("\n") == 1
    with pytest.raises(SystemExit) as exit_:
        main(["run", "poppy-tablet", "--algorithm", "random", "--episodes", "3", "--seed", "-1"])
    assert exit_.value.code == 2 and "must be >= 0" in capsys.readouterr().err


def test_compare_checks_everything_before_writing_its_plan(tmp_path, capsys):
    out = tmp_path / "grid"
    assert main(["compare", "poppy-tablet", "--algorithms", "random,random", "--episodes", "5", "--out", str(out)]) == 2
    assert "lists an algorithm twice" in capsys.readouterr().err
    config = tmp_path / "bad.json"
    config.write_text('{"learner": {"p_rando": 1}}')
    assert main(["compare", "poppy-tablet", "--episodes", "5", "--config", str(config), "--out", str(out)]) == 2
    assert "unknown parameter 'p_rando'" in capsys.readouterr().err and not out.exists()


def test_report_refuses_an_unfinished_run(tmp_path, capsys):
    from drake_curio.experiments.poppy_tablet.world import PoppyTabletConfig
    from drake_curio.learning.sgim import LearnerConfig
    from drake_curio.runner.learning_run import run_learner

    def stop(done, total):
        if done == 7:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_learner(EXPERIMENT, PoppyTabletConfig(), LearnerConfig(algorithm="random"), 20, tmp_path / "run",
                    progress=stop)
    assert main(["report", str(tmp_path / "run"), "--out", str(tmp_path / "report")]) == 2
    assert "is not a finished run (7 of 20 executions logged" in capsys.readouterr().err


def test_report_refuses_a_run_killed_before_its_final_checkpoint(tmp_path, capsys, monkeypatch):
    from drake_curio.experiments.poppy_tablet.world import PoppyTabletConfig
    from drake_curio.learning.sgim import LearnerConfig
    from drake_curio.runner import learning_run

    real = learning_run.write_checkpoint

    def killed_at_the_end(path, meta, arrays):
        if meta["episodes_done"] == 30:
            raise KeyboardInterrupt
        real(path, meta, arrays)

    monkeypatch.setattr(learning_run, "write_checkpoint", killed_at_the_end)
    with pytest.raises(KeyboardInterrupt):
        learning_run.run_learner(EXPERIMENT, PoppyTabletConfig(), LearnerConfig(algorithm="sgim-actscl"), 30,
                                 tmp_path / "run", eval_every=10, checkpoint_every=10)
    assert main(["report", str(tmp_path / "run"), "--out", str(tmp_path / "report")]) == 2
    assert "30 of 30 executions logged, checkpoint at execution 20" in capsys.readouterr().err


def test_a_snapshot_onto_a_directory_is_refused_in_one_line_and_leaves_nothing(tmp_path, capsys):
    target = tmp_path / "shots"
    target.mkdir()
    assert main(["snapshot", "poppy-tablet", "--camera", "tablet_camera", "--out", str(target)]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "cannot use" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["shots"] and list(target.iterdir()) == []


@pytest.mark.parametrize("argv, message", [
    (["compare", "planar-arm", "--episodes", "5", "--jobs", str(2**31)], "--jobs: must be <= 256"),
    (["compare", "planar-arm", "--episodes", "5", "--plan", "--seeds", str(10**18)], "--seeds: must be <= 10000"),
    (["run", "planar-arm", "--algorithm", "saggriac", "--episodes", "5", "--out", ""], "--out: an empty path"),
    (["run", "planar-arm", "--episodes", "9" * 5000], "--episodes/--steps/--actions: not a usable integer"),
    (["view", "poppy-tablet", "--seconds", "inf"], "--seconds: must be > 0 and <= 3600"),
    (["view", "poppy-tablet", "--seconds", "1e18"], "--seconds: must be > 0 and <= 3600"),
    (["run", "planar-arm", "--algorithm", "saggriac"], "the following arguments are required: --episodes"),
])
def test_bad_options_are_refused_in_one_line(argv, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(SystemExit) as exit_:
        main(argv)
    err = capsys.readouterr().err
    assert exit_.value.code == 2 and message in err and len(err.strip().splitlines()) == 1, err
    assert list(tmp_path.iterdir()) == []  # nothing written, not even into the current directory


def test_the_experiments_listing_names_modes_algorithms_and_policies(capsys):
    assert main(["experiments"]) == 0
    out = capsys.readouterr().out
    assert "modes: dynamic, fast; algorithms: ccsa, no-curiosity; policies: random-walk" in out
    assert "algorithms: random, saggriac, imitation, sgim-actscl; policies: random" in out


def test_an_experiment_without_algorithms_is_listed_as_having_none_yet(capsys):
    from drake_curio import experiments
    from drake_curio.experiments.base import Experiment

    class Bare(Experiment):
        name, description, modes, presets, policies = "bare", "no learner yet (test)", ("exact",), (), ("walk",)

    experiments.register(Bare())
    try:
        assert main(["experiments"]) == 0
    finally:
        experiments.unregister("bare")
    assert "modes: exact; algorithms: none yet; policies: walk" in capsys.readouterr().out


def test_analyse_is_for_experiments_that_have_an_analysis(tmp_path, capsys):
    """drake-curio analyse reaches an experiment's own analysis through the
    registry; one without one (planar-arm) or no finished run is one line."""
    out = tmp_path / "arm"
    assert main(["run", "planar-arm", "--algorithm", "saggriac", "--episodes", "20", "--eval-every", "10",
                 "--out", str(out)]) == 0
    capsys.readouterr()
    assert main(["analyse", str(out)]) == 2
    assert capsys.readouterr().err.strip().splitlines() == [
        "drake-curio: planar-arm has no analysis of its own; drake-curio report DIR shows its runs"]
    (tmp_path / "empty").mkdir()
    (tmp_path / "empty" / "jobs.json").write_text('{"schema": "drake-curio-jobs/1", "jobs": []}')
    assert main(["analyse", str(tmp_path / "empty")]) == 2
    assert "no finished runs in" in capsys.readouterr().err
