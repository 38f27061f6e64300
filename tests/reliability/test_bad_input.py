"""Bad values and failing disks: one line on stderr, exit 2, no traceback, no
hang, and nothing a later --resume cannot continue (issue 11, part 3)."""

import errno
import os

import pytest

from drake_curio.cli import main
from arm_runs import EPISODES, copy_run, files, finished_run, one_line_refusal, records, run_argv

HUGE_INTEGER = "9" * 5000
DEEP = "[" * 100_000 + "]" * 100_000


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    return finished_run(tmp_path_factory.mktemp("finished") / "run")


@pytest.mark.parametrize("bad", [HUGE_INTEGER, DEEP], ids=["5000-digit integer", "100000-deep nesting"])
def test_unreadable_json_in_config_json_config_and_jobs_json_is_one_line(finished, tmp_path, capsys, bad):
    out = copy_run(finished, tmp_path / "run")
    (out / "config.json").write_text('{"experiment": "planar-arm", "episodes": ' + bad + "}")
    before = files(out)
    assert main(run_argv(out) + ["--resume"]) == 2
    assert "config.json is not valid JSON" in one_line_refusal(capsys)
    assert main(["report", str(out), "--out", str(tmp_path / "r")]) == 2
    assert "config.json is not valid JSON" in one_line_refusal(capsys)
    assert files(out) == before

    config = tmp_path / "parameters.json"
    config.write_text('{"learner": {"window": ' + bad + "}}")
    assert main(run_argv(tmp_path / "new") + ["--config", str(config)]) == 2
    assert "--config file" in one_line_refusal(capsys) and not (tmp_path / "new").exists()

    grid = tmp_path / "grid"
    grid.mkdir()
    (grid / "jobs.json").write_text('{"schema": "drake-curio-jobs/1", "jobs": ' + bad + "}")
    assert main(["report", str(grid)]) == 2
    assert "jobs.json is not a job list" in one_line_refusal(capsys)
    assert main(["compare", "planar-arm", "--episodes", "5", "--plan", "--out", str(grid)]) == 2
    assert "jobs.json is not a job list" in one_line_refusal(capsys)


@pytest.mark.parametrize("section, value, says", [
    ("world", '{"seed_noise": 1}', "unknown parameter"),
    ("learner", '{"window": 4000000000000000000000}', "must be at most 9223372036854775807 in size"),
    ("learner", '{"window": ' + "9" * 4000 + "}", "an integer of 4000 digits"),
    ("learner", '{"trust_radius": ' + "9" * 400 + "}", "must be a finite number"),
    ("learner", '{"trust_radius": 1e400}', "must be a finite number, not inf"),
    ("learner", '{"trust_radius": NaN}', "must be a finite number, not nan"),
    ("world", '{"noise": Infinity}', "world.noise must be a finite number, not inf"),
], ids=["unknown", "beyond 64 bits", "4000 digits", "400-digit float", "1e400", "NaN", "Infinity"])
def test_numbers_no_parameter_can_be_are_refused_in_one_line(tmp_path, capsys, section, value, says):
    config = tmp_path / "parameters.json"
    config.write_text(f'{{"{section}": {value}}}')
    assert main(run_argv(tmp_path / "run") + ["--config", str(config)]) == 2
    assert says in one_line_refusal(capsys)
    assert not (tmp_path / "run").exists()


@pytest.mark.parametrize("argv, says", [
    (["--html"], "--html goes with --policy random"),
], ids=["html with algorithm"])
def test_an_option_a_learning_run_would_ignore_is_refused(tmp_path, capsys, argv, says):
    assert main(run_argv(tmp_path / "run") + argv) == 2
    assert says in one_line_refusal(capsys) and not (tmp_path / "run").exists()


@pytest.mark.parametrize("argv, says", [
    (["--eval-every", "5"], "--eval-every goes with --algorithm"),
    (["--checkpoint-every", "5"], "--checkpoint-every goes with --algorithm"),
    (["--eval-every", "5", "--resume"], "--resume, --eval-every go with --algorithm"),
])
def test_an_option_a_random_run_would_ignore_is_refused(tmp_path, capsys, argv, says):
    out = tmp_path / "run"
    assert main(["run", "planar-arm", "--policy", "random", "--episodes", "5", "--out", str(out), *argv]) == 2
    assert says in one_line_refusal(capsys) and not out.exists()


@pytest.mark.parametrize("argv, says", [
    (["--jobs", "2"], "--jobs does nothing with --plan"),
    (["--executor", "dask", "--jobs", "4"], "--jobs, --executor do nothing with --plan"),
])
def test_an_option_a_plan_would_ignore_is_refused(tmp_path, capsys, argv, says):
    out = tmp_path / "grid"
    assert main(["compare", "planar-arm", "--episodes", "5", "--plan", "--out", str(out), *argv]) == 2
    assert says in one_line_refusal(capsys) and not out.exists()


def full_disk_after(monkeypatch, calls: int):
    """os.fsync fails with ENOSPC from its ``calls``-th call on (a disk that fills)."""
    real, count = os.fsync, [0]

    def fsync(fd):
        count[0] += 1
        if count[0] >= calls:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        real(fd)

    monkeypatch.setattr(os, "fsync", fsync)


@pytest.mark.parametrize("calls", [1, 2, 25, 33], ids=["config.json", "first evaluation", "a log line",
                                                      "a checkpoint or evaluation"])
def test_a_full_disk_names_the_file_and_the_run_resumes_when_there_is_room(finished, tmp_path, capsys,
                                                                            monkeypatch, calls):
    out = tmp_path / "run"
    with monkeypatch.context() as patch:
        full_disk_after(patch, calls)
        assert main(run_argv(out)) == 2
    message = one_line_refusal(capsys)
    assert "No space left on device" in message and f"cannot use {out}/" in message
    assert not [p.name for p in out.iterdir() if p.name.endswith(".tmp")]
    assert main(run_argv(out) + ["--resume"]) == 0
    assert records(out) == records(finished) and len(records(out)) == EPISODES
    assert (out / "evaluation.csv").read_text() == (finished / "evaluation.csv").read_text()


def test_an_unwritable_output_path_names_the_file(tmp_path, capsys):
    blocker = tmp_path / "a-file"
    blocker.write_text("x")
    assert main(run_argv(blocker / "run")) == 2
    assert f"cannot use {blocker}" in one_line_refusal(capsys)
    assert main(["report", str(blocker), "--out", str(tmp_path / "r")]) == 2
    one_line_refusal(capsys)
    (tmp_path / "run").mkdir()
    json_out = tmp_path / "run" / "sub"
    assert main(["run", "planar-arm", "--policy", "random", "--episodes", "3", "--out", "/proc/drake-curio-run"]) == 2
    assert "cannot use /proc/drake-curio-run" in one_line_refusal(capsys)
    assert not json_out.exists()


def test_an_unwritable_snapshot_path_names_the_file_and_leaves_no_temporary(tmp_path, capsys):
    assert main(["snapshot", "poppy-tablet", "--camera", "tablet_camera", "--out", "/proc/drake-curio.png"]) == 2
    assert one_line_refusal(capsys) == "drake-curio: cannot use /proc/drake-curio.png: No such file or directory\n"
