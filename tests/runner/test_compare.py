"""``drake-curio compare``: the job list and a small grid end to end."""

import json

from drake_curio.cli import main
from drake_curio.runner.compare import JOBS_FILE, Job, job_list, read_jobs, run_job, write_jobs


def test_the_job_list_is_commands_with_resume_and_round_trips(tmp_path):
    jobs = job_list("poppy-tablet", ["saggriac", "imitation"], range(3), 50, tmp_path, "dynamic", 10)
    assert [j.name for j in jobs] == [f"{a}-s{s}" for a in ("saggriac", "imitation") for s in range(3)]
    assert all(j.argv[:3] == ("drake-curio", "run", "poppy-tablet") and j.argv[-1] == "--resume" for j in jobs)
    assert jobs[4].argv[jobs[4].argv.index("--seed") + 1] == "1" and "dynamic" in jobs[4].argv
    path = write_jobs(tmp_path, jobs)
    assert read_jobs(path) == jobs
    assert main(["report", str(tmp_path), "--out", str(tmp_path / "r")]) == 2  # its runs do not exist yet
    assert write_jobs(tmp_path, jobs) == path  # the same list again is accepted
    more = job_list("poppy-tablet", ["saggriac", "imitation"], range(5), 50, tmp_path, "dynamic", 10)
    write_jobs(tmp_path, more)  # more seeds extend the grid
    assert read_jobs(path) == more


def test_a_job_run_twice_continues_rather_than_repeats(tmp_path):
    job = job_list("poppy-tablet", ["imitation"], [0], 20, tmp_path, "kinematic", eval_every=10)[0]
    assert run_job(job, tmp_path / "logs", main).code == 0
    first = (tmp_path / job.name / "episodes.jsonl").read_text()
    again = run_job(job, tmp_path / "logs", main)
    assert again.code == 0 and "continued from execution 20" in (tmp_path / "logs" / f"{job.name}.txt").read_text()
    assert (tmp_path / job.name / "episodes.jsonl").read_text() == first


def test_compare_runs_the_grid_in_processes_into_one_report_and_refuses_another_grid_there(tmp_path, capsys):
    out = tmp_path / "grid"
    argv = ["compare", "poppy-tablet", "--algorithms", "random,sgim-actscl", "--seeds", "2", "--episodes", "30",
            "--eval-every", "10", "--jobs", "2", "--out", str(out)]
    assert main(argv) == 0
    printed = capsys.readouterr().out
    assert "4 of 4 jobs finished" in printed and "sgim-actscl  2" in printed
    page = (out / "report" / "report.html").read_text()
    assert main(["report", str(out), "--out", str(tmp_path / "again")]) == 0  # a compare directory stands for its runs
    assert "4 runs" in (tmp_path / "again" / "report.html").read_text()
    assert "4 runs" in page and "random" in page
    assert len(json.loads((out / JOBS_FILE).read_text())["jobs"]) == 4
    assert main(argv[:-4] + ["--episodes", "40", "--out", str(out)]) == 2
    assert "jobs this one would drop or change" in capsys.readouterr().err
    assert main(["compare", "poppy-tablet", "--algorithms", "random,greedy", "--episodes", "5", "--plan",
                 "--out", str(tmp_path / "g")]) == 2
    assert not (tmp_path / "g").exists()


def _contents(run_dir):
    """A run's files as a reader compares them: the log without wall-clock
    seconds, the evaluation, the checkpoint's arrays."""
    import numpy as np

    log = [{k: v for k, v in json.loads(line).items() if k != "wall_seconds"}
           for line in (run_dir / "episodes.jsonl").read_text().splitlines()]
    with np.load(run_dir / "checkpoint.npz") as stored:
        arrays = {name: stored[name].tolist() for name in stored.files}
    return log, (run_dir / "evaluation.csv").read_text(), arrays


def test_a_grid_on_a_dask_local_cluster_gives_the_files_of_the_local_executor(tmp_path, capsys):
    grid = ["--algorithms", "random-goal,saggriac", "--seeds", "1", "--episodes", "40", "--eval-every", "20",
            "--jobs", "2"]
    assert main(["compare", "planar-arm", *grid, "--out", str(tmp_path / "local")]) == 0
    assert main(["compare", "planar-arm", *grid, "--executor", "dask", "--out", str(tmp_path / "dask")]) == 0
    assert "2 of 2 jobs finished" in capsys.readouterr().out
    for name in ("random-goal-s0", "saggriac-s0"):
        assert _contents(tmp_path / "dask" / name) == _contents(tmp_path / "local" / name)
    assert main(["compare", "planar-arm", *grid, "--scheduler", "tcp://127.0.0.1:1", "--out", str(tmp_path / "x")]) == 2
    assert "--scheduler goes with --executor dask" in capsys.readouterr().err


def test_a_dask_job_whose_worker_is_lost_is_resubmitted_and_continues_from_its_checkpoint(tmp_path):
    """The first attempt dies with its worker process after 30 of 60
    executions; Dask resubmits the job, which resumes from the checkpoint at
    execution 30 and ends with the files of a run never stopped."""
    from drake_curio.runner.compare import run_jobs_dask

    (planned,) = job_list("planar-arm", ["saggriac"], [0], 60, tmp_path / "grid", "kinematic", eval_every=10)
    job = Job(planned.name, planned.argv[:-1] + ("--checkpoint-every", "10", "--resume"), planned.out)
    killer = tmp_path / "kill_once.py"
    killer.write_text(
        "import os, pathlib, drake_curio.runner.learning_run as run\n"
        "real = run.__dict__.setdefault('_undying_write_checkpoint', run.write_checkpoint)  # imported twice\n"
        f"flag = pathlib.Path({str(tmp_path / 'killed')!r})\n"
        "def dying(path, meta, arrays):\n"
        "    real(path, meta, arrays)\n"
        "    if meta['episodes_done'] == 30 and not flag.exists():\n"
        "        flag.write_text('x'); os._exit(9)\n"
        "run.write_checkpoint = dying\n")
    results = run_jobs_dask([job], 1, tmp_path / "logs", main, preload=[str(killer)])  # a preload file of the workers
    assert (tmp_path / "killed").exists() and results[0].code == 0
    assert "continued from execution 30" in (tmp_path / "logs" / f"{job.name}.txt").read_text()
    (reference,) = job_list("planar-arm", ["saggriac"], [0], 60, tmp_path / "ref", "kinematic", eval_every=10)
    reference = Job(reference.name, reference.argv[:-1] + ("--checkpoint-every", "10", "--resume"), reference.out)
    assert run_job(reference, tmp_path / "ref-logs", main).code == 0
    assert _contents(tmp_path / "grid" / job.name) == _contents(tmp_path / "ref" / job.name)


def test_each_job_gets_its_share_of_the_cores_for_blas_threads_unless_the_user_set_it(monkeypatch):
    from drake_curio.runner.compare import THREAD_VARIABLES, job_environment

    monkeypatch.setattr("os.cpu_count", lambda: 8)
    shared = job_environment(4, {"PATH": "/bin"})
    assert shared["PATH"] == "/bin" and all(shared[name] == "2" for name in THREAD_VARIABLES)
    assert all(job_environment(16, {})[name] == "1" for name in THREAD_VARIABLES)  # at least one
    assert job_environment(1, {})["OPENBLAS_NUM_THREADS"] == "8"
    assert job_environment(4, {"OMP_NUM_THREADS": "3"})["OMP_NUM_THREADS"] == "3"  # the user's
