"""Run directories of ``run_learner``: checkpoints, --resume and refusals,
once for every experiment (parametrised).

A run is killed (a KeyboardInterrupt from the progress callback, with a torn
half line left in episodes.jsonl) and resumed; its files must equal those of
the run that was never stopped."""

import hashlib
import json

import numpy as np
import pytest

from drake_curio import experiments
from drake_curio.runner.checkpoint import SCHEMA, CheckpointError, write_checkpoint
from drake_curio.runner.config import ConfigError
from drake_curio.runner.learning_run import run_learner
from drake_curio.files import RunDirectoryInUse, RunFileError, locked

EPISODES = 150
EXPERIMENTS = ["poppy-tablet", "planar-arm", "drift-line"]
LEARNERS = {"poppy-tablet": ("sgim-actscl", "saggriac"), "planar-arm": ("saggriac", "random-goal"),
            "drift-line": ("estimate-drift", "ignore-drift")}
"""Per experiment: the learner that runs, and another of its algorithms (refused in its directory).
drift-line is a stepwise experiment defined in the tests (stepwise_toy.py)."""


@pytest.fixture(scope="module", params=EXPERIMENTS)
def case(request):
    if request.param == "drift-line" and "drift-line" not in experiments.names():
        from stepwise_toy import EXPERIMENT

        experiments.register(EXPERIMENT)
        request.addfinalizer(lambda: experiments.unregister("drift-line"))
    experiment = experiments.get(request.param)
    mine, other = LEARNERS[request.param]
    return experiment, experiment.learner_config_type(algorithm=mine), experiment.learner_config_type(algorithm=other)


def run(case, out, resume=False, kill_at=None, world=None, learner=None):
    experiment, mine, _ = case

    def progress(done, total):
        if done == kill_at:
            raise KeyboardInterrupt

    world = world or experiment.config_type(seed=4)
    return run_learner(experiment, world, learner or mine, EPISODES, out, eval_every=30, progress=progress,
                       resume=resume, checkpoint_every=40)


def records(out):
    """episodes.jsonl without the wall-clock field."""
    return [{k: v for k, v in json.loads(line).items() if k != "wall_seconds"}
            for line in (out / "episodes.jsonl").read_text().splitlines()]


def snapshot(out):
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(out.iterdir())}


@pytest.fixture(scope="module")
def whole(case, tmp_path_factory):
    out = tmp_path_factory.mktemp("whole") / "run"
    run(case, out)
    return out


@pytest.mark.parametrize("kill_at", [1, 97, 120, EPISODES])
def test_a_killed_run_resumed_ends_with_the_files_of_a_run_never_stopped(case, whole, tmp_path, kill_at):
    out = tmp_path / "run"
    with pytest.raises(KeyboardInterrupt):
        run(case, out, kill_at=kill_at)
    with open(out / "episodes.jsonl", "a") as log:
        log.write('{"episode": 9999, "the execution in fli')
    summary = run(case, out, resume=True)
    assert summary.resumed_at == (EPISODES if kill_at == EPISODES else (kill_at // 40) * 40)  # the last checkpoint
    assert records(out) == records(whole)
    assert (out / "evaluation.csv").read_text() == (whole / "evaluation.csv").read_text()


def test_resume_on_an_empty_directory_starts_the_run_and_on_a_finished_one_changes_nothing(case, whole, tmp_path):
    out = tmp_path / "run"
    run(case, out, resume=True)
    assert records(out) == records(whole)
    before = snapshot(out)
    summary = run(case, out, resume=True)
    assert summary.resumed_at == EPISODES and max(summary.final_errors.values()) > 0
    after = snapshot(out)
    assert {k: v for k, v in after.items() if not k.endswith(".png")} == \
           {k: v for k, v in before.items() if not k.endswith(".png")}


def test_a_directory_with_a_run_is_refused_without_resume_and_with_another_experiment(case, whole):
    before = snapshot(whole)
    with pytest.raises(RunDirectoryInUse, match="already holds this run; add --resume"):
        run(case, whole)
    experiment, mine, other = case
    with pytest.raises(RunDirectoryInUse, match=rf"different experiment \(learner.algorithm: '{mine.algorithm}' there, "
                                                 rf"'{other.algorithm}'"):
        run(case, whole, resume=True, learner=other)
    with pytest.raises(RunDirectoryInUse, match=r"different experiment \(world.seed: 4 there, 5 asked"):
        run(case, whole, resume=True, world=experiment.config_type(seed=5))
    assert snapshot(whole) == before


def copy_run(source, target):
    target.mkdir()
    for path in source.iterdir():
        (target / path.name).write_bytes(path.read_bytes())
    return target


def test_a_corrupt_or_foreign_checkpoint_is_refused_and_nothing_is_written(case, whole, tmp_path):
    out = copy_run(whole, tmp_path / "run")
    checkpoint = out / "checkpoint.npz"
    checkpoint.write_bytes(checkpoint.read_bytes()[: checkpoint.stat().st_size // 2])  # a truncated file
    before = snapshot(out)
    with pytest.raises(CheckpointError, match="checkpoint.npz is not a checkpoint of this version .no checksum"):
        run(case, out, resume=True)
    write_checkpoint(checkpoint, {"fingerprint": "0" * 64}, {"x": np.zeros(2)})
    with pytest.raises(CheckpointError, match="belongs to another configuration"):
        run(case, out, resume=True)
    write_checkpoint(checkpoint, {"schema": "other/9"}, {})
    with pytest.raises(CheckpointError, match=f"schema 'other/9'; this version reads '{SCHEMA}'"):
        run(case, out, resume=True)
    assert {k: v for k, v in snapshot(out).items() if k != "checkpoint.npz"} == \
           {k: v for k, v in before.items() if k != "checkpoint.npz"}


def test_a_log_that_does_not_replay_or_is_damaged_is_refused(case, whole, tmp_path):
    out = copy_run(whole, tmp_path / "run")
    (out / "checkpoint.npz").unlink()  # continue from the start: every logged line is replayed
    lines = (out / "episodes.jsonl").read_text().splitlines()
    tampered = json.loads(lines[10])
    field = "theta" if "theta" in tampered else "m"  # the policy (episodic) or the action (stepwise)
    tampered[field][0] = 0.123
    lines[10] = json.dumps(tampered)
    (out / "episodes.jsonl").write_text("\n".join(lines) + "\n")
    before = snapshot(out)
    with pytest.raises(CheckpointError, match=rf"line 11 \({field}\) differs from its execution again from the start"):
        run(case, out, resume=True)
    assert snapshot(out) == before  # refused with the directory as it was
    lines[10] = "{not json"
    (out / "episodes.jsonl").write_text("\n".join(lines) + "\n")
    with pytest.raises(RunFileError, match="line 11 is damaged"):
        run(case, out, resume=True)


def test_a_run_logged_with_policies_to_9_decimals_continues(case, whole, tmp_path):
    """Runs logged before policies were logged exactly continue: the lines
    they hold stay as they are, the new ones hold exact policies."""
    out = copy_run(whole, tmp_path / "run")
    lines = (out / "episodes.jsonl").read_text().splitlines()
    if "theta" not in json.loads(lines[0]):
        pytest.skip("a stepwise run logs actions, not policies")
    older = [json.dumps({**json.loads(line), "theta": np.round(json.loads(line)["theta"], 9).tolist()})
             for line in lines[:EPISODES // 2]]
    assert older != lines[:EPISODES // 2]  # the exact policies have more than 9 decimals
    (out / "checkpoint.npz").unlink()
    (out / "episodes.jsonl").write_text("\n".join(older) + "\n")
    run(case, out, resume=True)
    again = (out / "episodes.jsonl").read_text().splitlines()
    assert again[:EPISODES // 2] == older and _without_seconds(again[EPISODES // 2:]) == _without_seconds(
        lines[EPISODES // 2:])


def _without_seconds(lines):
    return [{k: v for k, v in json.loads(line).items() if k != "wall_seconds"} for line in lines]


def test_a_malformed_config_json_is_refused(case, whole, tmp_path):
    out = copy_run(whole, tmp_path / "run")
    (out / "config.json").write_text("{\"experiment\": ")
    with pytest.raises(ConfigError, match="is not valid JSON"):
        run(case, out, resume=True)
    (out / "config.json").write_text(json.dumps({"experiment": case[0].name}))
    with pytest.raises(ConfigError, match="malformed: no 'episodes', 'eval_every', 'world', 'learner'"):
        run(case, out, resume=True)


def test_a_directory_another_process_is_writing_is_refused(case, tmp_path):
    out = tmp_path / "run"
    with locked(out):  # as a second process would hold it
        with pytest.raises(RunDirectoryInUse, match="being written by another process"):
            run(case, out, resume=True)
    assert [p.name for p in out.iterdir()] == [".lock"]


def test_a_refused_replay_after_a_checkpoint_writes_nothing(case, whole, tmp_path):
    out = copy_run(whole, tmp_path / "run")
    (out / "checkpoint.npz").unlink()
    lines = (out / "episodes.jsonl").read_text().splitlines()
    tampered = json.loads(lines[130])  # after evaluation and checkpoint points of the replay
    field = "outcome" if "outcome" in tampered else "observed"  # what the world returned
    tampered[field] = {"tampered": True}
    lines[130] = json.dumps(tampered)
    (out / "episodes.jsonl").write_text("\n".join(lines) + "\n")
    before = snapshot(out)
    with pytest.raises(CheckpointError, match=rf"line 131 \({field}\)"):
        run(case, out, resume=True)
    assert snapshot(out) == before


def test_the_report_reads_runs_of_the_experiment(case, whole, tmp_path):
    from drake_curio.runner.report import write_report
    from drake_curio.runner.runs import load_run

    page = write_report([load_run(whole)], tmp_path / "report").read_text()
    assert case[0].name in page and page.count("data:image/png;base64") >= 1


@pytest.mark.parametrize("name", ["planar-arm", "drift-line"])
def test_each_evaluation_draws_noise_of_its_own_time(name, tmp_path):
    """The runner hands the evaluation after n units the seed (S, 3, n)
    (drake_curio/seeds.py) for both interactions: evaluations at different
    times draw different noise."""
    from drake_curio import seeds
    from drake_curio.runner.learning_run import EVALUATION_FILE

    registered = name == "drift-line" and name not in experiments.names()
    if registered:
        from stepwise_toy import EXPERIMENT

        experiments.register(EXPERIMENT)
    try:
        base = experiments.get(name)
        given = []

        class Noisy(type(base)):
            def evaluate(self, agent, config, seed):
                given.append(seed)
                return {"noise": float(np.random.default_rng(seed).normal())}

        experiment = Noisy()
        world = experiment.config_type(seed=5)
        learner = experiment.learner_config_type(algorithm=experiment.presets[-1])
        run_learner(experiment, world, learner, 30, tmp_path / "run", eval_every=10)
        assert given[1:] == [seeds.evaluation(5, n) for n in (0, 10, 20, 30)]  # the first: the columns' names
        noise = [line.split(",")[-1] for line in (tmp_path / "run" / EVALUATION_FILE).read_text().splitlines()[1:]]
        assert len(set(noise)) == 4
    finally:
        if registered:
            experiments.unregister(name)



def test_a_finished_runs_learner_is_restored_as_its_checkpoint_holds_it_and_an_edited_config_is_refused(case, whole,
                                                                                                     tmp_path):
    import shutil

    from drake_curio.runner.checkpoint import read_checkpoint
    from drake_curio.runner.learning_run import restored_run

    meta, arrays = read_checkpoint(whole / "checkpoint.npz", _fingerprint_of(whole))
    values, restored = restored_run(whole).state()
    assert values == {k: meta[k] for k in values}  # every part of the run's state, the checkpoint's
    for k, array in restored.items():
        np.testing.assert_array_equal(array, arrays[k])
    copy = tmp_path / "edited"
    shutil.copytree(whole, copy)
    edited = json.loads((copy / "config.json").read_text())
    edited["world"]["seed"] = 5
    (copy / "config.json").write_text(json.dumps(edited))
    with pytest.raises(CheckpointError):
        restored_run(copy)


def _fingerprint_of(out):
    from drake_curio.runner.checkpoint import fingerprint
    from drake_curio.runner.learning_run import RUN_KEYS

    config = json.loads((out / "config.json").read_text())
    return fingerprint({k: config[k] for k in RUN_KEYS})
