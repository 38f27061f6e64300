"""Run directories of ``run_learner``: checkpoints, --resume and refusals.

A run is killed (a KeyboardInterrupt from the progress callback, with a torn
half line left in episodes.jsonl) and resumed; its files must equal those of
the run that was never stopped."""

import hashlib
import json

import numpy as np
import pytest

from drake_curio.experiments.poppy_tablet.world import PoppyTabletConfig
from drake_curio.learning.sgim import LearnerConfig
from drake_curio.runner.checkpoint import SCHEMA, CheckpointError, write_checkpoint
from drake_curio.runner.config import ConfigError
from drake_curio.runner.learning_run import run_learner
from drake_curio.runner.files import RunDirectoryInUse, RunFileError, locked

EPISODES = 150
WORLD, LEARNER = PoppyTabletConfig(seed=4), LearnerConfig(algorithm="sgim-actscl")


def run(out, resume=False, kill_at=None, world=WORLD, learner=LEARNER):
    def progress(done, total):
        if done == kill_at:
            raise KeyboardInterrupt

    return run_learner(world, learner, EPISODES, out, eval_every=30, progress=progress, resume=resume,
                       checkpoint_every=40)


def records(out):
    """episodes.jsonl without the wall-clock field."""
    return [{k: v for k, v in json.loads(line).items() if k != "wall_seconds"}
            for line in (out / "episodes.jsonl").read_text().splitlines()]


def snapshot(out):
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(out.iterdir())}


@pytest.fixture(scope="module")
def whole(tmp_path_factory):
    out = tmp_path_factory.mktemp("whole") / "run"
    run(out)
    return out


@pytest.mark.parametrize("kill_at", [1, 97, 120, EPISODES])
def test_a_killed_run_resumed_ends_with_the_files_of_a_run_never_stopped(whole, tmp_path, kill_at):
    out = tmp_path / "run"
    with pytest.raises(KeyboardInterrupt):
        run(out, kill_at=kill_at)
    with open(out / "episodes.jsonl", "a") as log:
        log.write('{"episode": 9999, "the execution in fli')
    summary = run(out, resume=True)
    assert summary.resumed_at == (EPISODES if kill_at == EPISODES else (kill_at // 40) * 40)  # the last checkpoint
    assert records(out) == records(whole)
    assert (out / "evaluation.csv").read_text() == (whole / "evaluation.csv").read_text()


def test_resume_on_an_empty_directory_starts_the_run_and_on_a_finished_one_changes_nothing(whole, tmp_path):
    out = tmp_path / "run"
    run(out, resume=True)
    assert records(out) == records(whole)
    before = snapshot(out)
    summary = run(out, resume=True)
    assert summary.resumed_at == EPISODES and summary.final_errors["overall"] > 0
    after = snapshot(out)
    assert {k: v for k, v in after.items() if k != "touches.png"} == {k: v for k, v in before.items() if k != "touches.png"}


def test_a_directory_with_a_run_is_refused_without_resume_and_with_another_experiment(whole):
    before = snapshot(whole)
    with pytest.raises(RunDirectoryInUse, match="already holds this run; add --resume"):
        run(whole)
    with pytest.raises(RunDirectoryInUse, match=r"different experiment \(learner.algorithm: 'sgim-actscl' there, 'saggriac'"):
        run(whole, resume=True, learner=LearnerConfig(algorithm="saggriac"))
    with pytest.raises(RunDirectoryInUse, match=r"different experiment \(world.seed: 4 there, 5 asked"):
        run(whole, resume=True, world=PoppyTabletConfig(seed=5))
    assert snapshot(whole) == before


def copy_run(source, target):
    target.mkdir()
    for path in source.iterdir():
        (target / path.name).write_bytes(path.read_bytes())
    return target


def test_a_corrupt_or_foreign_checkpoint_is_refused_and_nothing_is_written(whole, tmp_path):
    out = copy_run(whole, tmp_path / "run")
    checkpoint = out / "checkpoint.npz"
    checkpoint.write_bytes(checkpoint.read_bytes()[:5000])  # a truncated file
    before = snapshot(out)
    with pytest.raises(CheckpointError, match="checkpoint.npz is not a readable checkpoint"):
        run(out, resume=True)
    write_checkpoint(checkpoint, {"fingerprint": "0" * 64}, {"x": np.zeros(2)})
    with pytest.raises(CheckpointError, match="belongs to another configuration"):
        run(out, resume=True)
    np.savez(checkpoint, meta=np.frombuffer(json.dumps({"schema": "other/9"}).encode(), dtype=np.uint8))
    with pytest.raises(CheckpointError, match=f"schema 'other/9'; this version reads '{SCHEMA}'"):
        run(out, resume=True)
    assert {k: v for k, v in snapshot(out).items() if k != "checkpoint.npz"} == \
           {k: v for k, v in before.items() if k != "checkpoint.npz"}


def test_a_log_that_does_not_replay_or_is_damaged_is_refused(whole, tmp_path):
    out = copy_run(whole, tmp_path / "run")
    (out / "checkpoint.npz").unlink()  # continue from the start: every logged line is replayed
    lines = (out / "episodes.jsonl").read_text().splitlines()
    tampered = json.loads(lines[10])
    tampered["theta"][0] = 0.123
    lines[10] = json.dumps(tampered)
    (out / "episodes.jsonl").write_text("\n".join(lines) + "\n")
    before = snapshot(out)
    with pytest.raises(CheckpointError, match=r"line 11 \(theta\) differs from its execution again from the start"):
        run(out, resume=True)
    assert snapshot(out) == before  # refused with the directory as it was
    lines[10] = "{not json"
    (out / "episodes.jsonl").write_text("\n".join(lines) + "\n")
    with pytest.raises(RunFileError, match="line 11 is damaged"):
        run(out, resume=True)


def test_a_malformed_config_json_is_refused(whole, tmp_path):
    out = copy_run(whole, tmp_path / "run")
    (out / "config.json").write_text("{\"experiment\": ")
    with pytest.raises(ConfigError, match="is not valid JSON"):
        run(out, resume=True)
    (out / "config.json").write_text(json.dumps({"experiment": "poppy-tablet"}))
    with pytest.raises(ConfigError, match="malformed: no 'episodes', 'eval_every', 'world', 'learner'"):
        run(out, resume=True)


def test_a_directory_another_process_is_writing_is_refused(tmp_path):
    out = tmp_path / "run"
    with locked(out):  # as a second process would hold it
        with pytest.raises(RunDirectoryInUse, match="being written by another process"):
            run(out, resume=True)
    assert [p.name for p in out.iterdir()] == [".lock"]


def test_a_refused_replay_after_a_checkpoint_writes_nothing(whole, tmp_path):
    out = copy_run(whole, tmp_path / "run")
    (out / "checkpoint.npz").unlink()
    lines = (out / "episodes.jsonl").read_text().splitlines()
    tampered = json.loads(lines[130])  # after evaluation and checkpoint points of the replay
    tampered["outcome"]["touched"] = not tampered["outcome"]["touched"]
    lines[130] = json.dumps(tampered)
    (out / "episodes.jsonl").write_text("\n".join(lines) + "\n")
    before = snapshot(out)
    with pytest.raises(CheckpointError, match=r"line 131 \(outcome\)"):
        run(out, resume=True)
    assert snapshot(out) == before
