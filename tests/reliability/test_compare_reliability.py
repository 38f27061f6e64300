"""``compare`` under kills, a second compare and failing jobs (issue 11, part 1)."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from drake_curio.cli import main
from drake_curio.runner.compare import Job, run_job, run_jobs


def compare_argv(out, episodes=4000):
    return [sys.executable, "-m", "drake_curio.cli", "compare", "planar-arm", "--algorithms", "random-goal,saggriac",
            "--seeds", "1", "--episodes", str(episodes), "--eval-every", "500", "--jobs", "2", "--out", str(out)]


def descendants(pid: int) -> set[int]:
    """The processes below ``pid`` (from /proc's parent links)."""
    parents = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                parents[int(entry.name)] = int((entry / "stat").read_text().rsplit(")", 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                pass
    found, frontier = set(), {pid}
    while frontier:
        frontier = {child for child, parent in parents.items() if parent in frontier} - found
        found |= frontier
    return found


def alive(pid: int) -> bool:
    try:
        state = (Path("/proc") / str(pid) / "stat").read_text().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return False
    return state != "Z"


def logged(out: Path, job: str) -> int:
    path = out / job / "episodes.jsonl"
    return path.read_bytes().count(b"\n") if path.exists() else 0


@pytest.mark.parametrize("executor", ["local", "dask"])
def test_a_compare_killed_leaves_no_job_behind_and_runs_again_at_once(tmp_path, executor):
    """Local jobs die with the compare at once (PR_SET_PDEATHSIG) and the
    compare run again right away continues the grid; Dask's workers notice
    their parent's end within seconds."""
    out = tmp_path / "grid"
    argv = compare_argv(out) + ["--executor", executor]
    parent = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while min(logged(out, "random-goal-s0"), logged(out, "saggriac-s0")) < 50 and time.time() < deadline:
        assert parent.poll() is None
        time.sleep(0.05)
    jobs = descendants(parent.pid)
    assert len(jobs) >= 2
    os.kill(parent.pid, signal.SIGKILL)
    parent.wait()
    if executor == "local":
        again = subprocess.run(argv, capture_output=True, text=True)  # at once
    deadline = time.time() + 20
    while [pid for pid in jobs if alive(pid)] and time.time() < deadline:
        time.sleep(0.1)
    assert [pid for pid in jobs if alive(pid)] == []  # the jobs died with their compare
    if executor == "dask":
        again = subprocess.run(argv, capture_output=True, text=True)
    assert again.returncode == 0, again.stdout + again.stderr
    assert "2 of 2 jobs finished" in again.stdout and (out / "report" / "report.html").exists()
    assert "continued from execution" in (out / "logs" / "saggriac-s0.txt").read_text()


def test_two_compares_into_one_directory_run_one_grid_and_refuse_the_other(tmp_path):
    out = tmp_path / "grid"
    first, second = (subprocess.Popen(compare_argv(out, episodes=300), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                      text=True) for _ in range(2))
    results = sorted([(p.wait(), *p.communicate()) for p in (first, second)])
    (code_a, out_a, _), (code_b, _, err_b) = results
    assert (code_a, code_b) == (0, 2)
    assert "2 of 2 jobs finished" in out_a
    assert err_b.count("\n") == 1 and "is being written by another compare" in err_b
    assert (out / "report" / "report.html").exists()


def test_a_failing_job_is_reported_with_its_log_and_the_others_finish_into_the_report(tmp_path, capsys):
    out = tmp_path / "grid"
    (out / "saggriac-s0").mkdir(parents=True)
    (out / "saggriac-s0" / "episodes.jsonl").write_text("{}\n")  # run files without a config.json: refused
    argv = compare_argv(out, episodes=100)[3:]
    assert main(argv) == 1
    printed = capsys.readouterr().out
    assert "saggriac-s0 FAILED (exit 2)" in printed and str(out / "logs" / "saggriac-s0.txt") in printed
    assert "1 of 2 jobs finished" in printed and "failed: saggriac-s0" in printed
    from tests.pages import read_page

    page = read_page(out / "report" / "report.html")
    assert "random-goal: 1 run, seed 0" in page.text and [link.name for link in page.links] == ["random-goal-s0"]


def test_a_job_that_crashes_fails_alone(tmp_path):
    crash = Job("crash", (sys.executable, "-c", "import os; os.abort()"), str(tmp_path / "crash"))
    killed = Job("killed", (sys.executable, "-c", "import os, signal; os.kill(os.getpid(), signal.SIGSEGV)"),
                 str(tmp_path / "killed"))
    ok = Job("ok", ("drake-curio", "experiments"), str(tmp_path / "ok"))
    seen = []
    results = run_jobs([crash, killed, ok], 2, tmp_path / "logs", done=lambda r, n, total: seen.append(r.job.name))
    assert [r.code for r in results] == [-signal.SIGABRT, -signal.SIGSEGV, 0] and sorted(seen) == ["crash", "killed", "ok"]
    assert "signal SIGABRT" in results[0].state and str(tmp_path / "logs" / "crash.txt") in results[0].state
    assert "planar-arm" in (tmp_path / "logs" / "ok.txt").read_text()


def test_a_job_exiting_inside_a_worker_is_its_result_not_the_workers(tmp_path):
    """run_job (a Dask worker's): argparse's SystemExit is the job's exit status."""
    job = Job("bad", ("drake-curio", "run", "planar-arm", "--episodes", "many"), str(tmp_path / "bad"))
    result = run_job(job, tmp_path / "logs", main)
    assert result.code == 2 and "not an integer: 'many'" in result.last_line
