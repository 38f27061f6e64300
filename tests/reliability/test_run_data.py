"""Run data that does not belong to the run is refused, on resume and by the
report, in one line and with every file left as it was (issue 11, part 2)."""

import json

import pytest

from drake_curio.cli import main
from arm_runs import EPISODES, copy_run, files, finished_run, one_line_refusal, records, run_argv


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    return finished_run(tmp_path_factory.mktemp("finished") / "run")


@pytest.fixture(scope="module")
def other_seed(tmp_path_factory):
    return finished_run(tmp_path_factory.mktemp("other") / "run", seed=1)


def resume_and_report(out, tmp_path, capsys) -> tuple[str, str]:
    """The refusals of --resume and of report on ``out``; neither changes a file."""
    before = files(out)
    assert main(run_argv(out) + ["--resume"]) == 2
    resumed = one_line_refusal(capsys)
    assert main(["report", str(out), "--out", str(tmp_path / "report")]) == 2
    reported = one_line_refusal(capsys)
    assert files(out) == before and not (tmp_path / "report").exists()
    return resumed, reported


def rewrite(path, change):
    lines = path.read_text().splitlines(keepends=True)
    path.write_text("".join(change(lines)))


def test_an_edited_theta_before_the_checkpoint_is_refused(finished, tmp_path, capsys):
    out = copy_run(finished, tmp_path / "run")

    def edit(lines):
        record = json.loads(lines[29])
        record["theta"][0] += 0.001
        lines[29] = json.dumps(record, separators=(",", ":")) + "\n"
        return lines

    rewrite(out / "episodes.jsonl", edit)
    resumed, reported = resume_and_report(out, tmp_path, capsys)
    assert f"lines 1-{EPISODES} are not the executions" in resumed and "checkpoint.npz" in resumed
    assert resumed == reported


def test_another_seeds_log_is_refused(finished, other_seed, tmp_path, capsys):
    out = copy_run(finished, tmp_path / "run")
    (out / "episodes.jsonl").write_bytes((other_seed / "episodes.jsonl").read_bytes())
    resumed, reported = resume_and_report(out, tmp_path, capsys)
    assert "are not the executions" in resumed and "are not the executions" in reported


def test_a_log_longer_than_the_run_is_refused_on_resume_as_by_report(finished, tmp_path, capsys):
    out = copy_run(finished, tmp_path / "run")
    rewrite(out / "episodes.jsonl", lambda lines: lines + lines[-1:])  # a duplicated last line
    resumed, reported = resume_and_report(out, tmp_path, capsys)
    assert f"holds {EPISODES + 1} executions but the run has {EPISODES}" in resumed
    assert resumed == reported


def test_a_removed_last_newline_is_refused_before_anything_is_cut(finished, tmp_path, capsys):
    out = copy_run(finished, tmp_path / "run")
    (out / "episodes.jsonl").write_bytes((out / "episodes.jsonl").read_bytes()[:-1])
    resumed, _ = resume_and_report(out, tmp_path, capsys)  # the complete 60th record is still there
    assert "are not the executions" in resumed


def test_a_torn_line_after_a_finished_run_is_cut_by_resume_and_refused_by_report(finished, tmp_path, capsys):
    out = copy_run(finished, tmp_path / "run")
    with open(out / "episodes.jsonl", "a") as log:
        log.write('{"episode": 60, "the execu')
    assert main(["report", str(out), "--out", str(tmp_path / "report")]) == 2
    assert "ends in a torn line" in one_line_refusal(capsys)
    assert main(run_argv(out) + ["--resume"]) == 0
    assert files(out) == files(finished)


@pytest.mark.parametrize("damage", ["deleted", "edited"])
def test_a_finished_runs_evaluation_is_restored_by_resume_and_refused_by_report(finished, tmp_path, capsys, damage):
    out = copy_run(finished, tmp_path / "run")
    evaluation = out / "evaluation.csv"
    if damage == "deleted":
        evaluation.unlink()
    else:
        evaluation.write_text(evaluation.read_text().replace(",0.", ",0.0", 1))
    assert main(["report", str(out), "--out", str(tmp_path / "report")]) == 2
    assert "evaluation.csv is not the evaluation its checkpoint holds" in one_line_refusal(capsys)
    assert main(run_argv(out) + ["--resume"]) == 0
    assert evaluation.read_text() == (finished / "evaluation.csv").read_text()
    assert main(["report", str(out), "--out", str(tmp_path / "report")]) == 0


def killed_at(out, n):
    """The run of run_argv(out), killed after execution ``n`` (its checkpoint at 40 for n = 45)."""
    from drake_curio import experiments
    from drake_curio.runner.learning_run import run_learner

    def progress(done, total):
        if done == n:
            raise KeyboardInterrupt

    experiment = experiments.get("planar-arm")
    with pytest.raises(KeyboardInterrupt):
        run_learner(experiment, experiment.config_type(seed=0), experiment.learner_config_type(algorithm="saggriac"),
                    EPISODES, out, eval_every=20, checkpoint_every=20, progress=progress)
    with open(out / "episodes.jsonl", "a") as log:
        log.write('{"episode": 45, "the execu')  # the line in flight
    return out


def test_an_unfinished_run_with_an_edited_covered_line_is_refused_and_left_as_it_was(finished, tmp_path, capsys):
    killed = killed_at(tmp_path / "killed", 45)
    damaged = copy_run(killed, tmp_path / "damaged")
    rewrite(damaged / "episodes.jsonl", lambda lines: [lines[3].replace('"episode":3,', '"episode":3,"note":1,')
                                                       if i == 3 else line for i, line in enumerate(lines)])
    before = files(damaged)
    assert main(run_argv(damaged) + ["--resume"]) == 2
    assert "lines 1-40 are not the executions" in one_line_refusal(capsys)
    assert files(damaged) == before  # nor the torn line cut
    assert main(run_argv(killed) + ["--resume"]) == 0  # undamaged, the same run continues
    assert records(killed) == records(finished)


def test_a_temporary_left_by_a_kill_mid_write_is_removed_when_the_run_continues(finished, tmp_path):
    killed = killed_at(tmp_path / "killed", 45)
    stray = killed / ".evaluation.csv.k1ll3d.tmp"  # a SIGKILL between the temporary's creation and its rename
    stray.write_text("episode,half written")
    assert main(run_argv(killed) + ["--resume"]) == 0
    assert not stray.exists() and records(killed) == records(finished)
