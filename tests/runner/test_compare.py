"""``drake-curio compare``: the job list and a small grid end to end."""

import json

from drake_curio.cli import main
from drake_curio.runner.compare import JOBS_FILE, job_list, read_jobs, run_job, write_jobs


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
    assert run_job(job, tmp_path / "logs").code == 0
    first = (tmp_path / job.name / "episodes.jsonl").read_text()
    again = run_job(job, tmp_path / "logs")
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
