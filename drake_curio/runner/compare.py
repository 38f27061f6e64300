"""``drake-curio compare EXPERIMENT``: a grid of learning runs (algorithms
x seeds), run in parallel processes here, then one report.

The grid is a list of :class:`Job`, each one ``drake-curio run`` command line
writing its own run directory, and carrying ``--resume``: running a job
again continues or leaves its run, whatever stopped it.  The list is written
to ``OUT/jobs.json`` before anything runs (a grid with more seeds or
algorithms may later extend it in place), so another executor (a cluster
engine's array job) can take the same commands unchanged; here
:func:`run_jobs` gives them to a :class:`concurrent.futures.ProcessPoolExecutor`,
and :func:`run_jobs_dask` to a Dask cluster (a LocalCluster here, or any
scheduler's address: docs/cluster.md).

OUT/jobs.json          the job list (schema ``drake-curio-jobs/1``)
OUT/<job>/             each job's run directory (:mod:`.learning_run`)
OUT/logs/<job>.txt     each job's terminal output, appended
OUT/report/            the report over every finished job (:mod:`.report`)
"""

from __future__ import annotations

import concurrent.futures as futures
import contextlib
import dataclasses as dc
import json
import multiprocessing
import time
from pathlib import Path

from drake_curio.runner.files import RunFileError, locked, write_atomic

JOBS_SCHEMA = "drake-curio-jobs/1"
JOBS_FILE = "jobs.json"


@dc.dataclass(frozen=True)
class Job:
    name: str
    argv: tuple[str, ...]
    """The whole command, program name first."""
    out: str
    """The job's run directory."""


class ComparisonInUse(RunFileError):
    """OUT holds the job list of another comparison."""


def job_list(experiment: str, algorithms, seeds, episodes: int, out: Path, mode: str,
             eval_every: int = 100, config: Path | None = None, world_argv=()) -> list[Job]:
    """One resumable ``drake-curio run`` per algorithm and seed; ``world_argv``:
    world options given to every run."""
    out = Path(out).resolve()
    jobs = []
    for algorithm in algorithms:
        for seed in seeds:
            name = f"{algorithm}-s{seed}"
            argv = ["drake-curio", "run", experiment, "--algorithm", algorithm, "--episodes", str(episodes),
                    "--mode", mode, "--seed", str(seed), "--eval-every", str(eval_every), "--out", str(out / name)]
            if config is not None:
                argv += ["--config", str(Path(config).resolve())]
            argv += list(world_argv)
            jobs.append(Job(name, tuple(argv + ["--resume"]), str(out / name)))
    return jobs


def write_jobs(out: Path, jobs: list[Job]) -> Path:
    """``OUT/jobs.json``.  A list that extends the stored one (more seeds or
    algorithms, every stored job unchanged) replaces it; a directory holding
    any other list is refused.  OUT is locked while the list is checked and
    written."""
    path = Path(out) / JOBS_FILE
    with locked(out):
        if path.exists():
            stored = read_jobs(path)
            dropped = [job.name for job in stored if job not in jobs]
            if dropped:
                raise ComparisonInUse(f"{out} holds a comparison with jobs this one would drop or change "
                                      f"({', '.join(dropped[:3])}{', ...' if len(dropped) > 3 else ''}); "
                                      f"ask for the same grid or a larger one, or choose another --out")
            if stored == jobs:
                return path
        document = {"schema": JOBS_SCHEMA, "jobs": [dc.asdict(job) | {"argv": list(job.argv)} for job in jobs]}
        write_atomic(path, json.dumps(document, indent=1) + "\n")
    return path


def read_jobs(path: Path) -> list[Job]:
    try:
        document = json.loads(Path(path).read_text())
        assert document["schema"] == JOBS_SCHEMA
        return [Job(j["name"], tuple(j["argv"]), j["out"]) for j in document["jobs"]]
    except (OSError, ValueError, KeyError, TypeError, AssertionError):
        raise RunFileError(f"{path} is not a job list of this version ({JOBS_SCHEMA})") from None


@dc.dataclass
class JobResult:
    job: Job
    code: int
    seconds: float
    last_line: str


def run_job(job: Job, log_dir: Path) -> JobResult:
    """Run one job's command in this process, its output appended to
    ``log_dir/<name>.txt``."""
    from drake_curio.cli import main

    log_dir.mkdir(parents=True, exist_ok=True)
    log = log_dir / f"{job.name}.txt"
    began = time.perf_counter()
    with open(log, "a", encoding="utf-8") as file, contextlib.redirect_stdout(file), contextlib.redirect_stderr(file):
        try:
            code = main(list(job.argv[1:]))
        except Exception as error:  # a failed job is reported, the others go on
            print(f"{type(error).__name__}: {error}")
            code = 1
    lines = log.read_text(encoding="utf-8").strip().splitlines()
    return JobResult(job, code, time.perf_counter() - began, lines[-1] if lines else "")


def run_jobs(jobs: list[Job], workers: int, log_dir: Path, done=None) -> list[JobResult]:
    """Every job in ``workers`` processes (spawned, each imports Drake once);
    ``done(result, finished, total)`` is called as each ends."""
    context = multiprocessing.get_context("spawn")
    with futures.ProcessPoolExecutor(max_workers=workers, mp_context=context) as pool:
        pending = {pool.submit(run_job, job, Path(log_dir)): job for job in jobs}
        return _gather(futures.as_completed(pending), pending, jobs, done)


def _gather(completed, pending: dict, jobs: list[Job], done) -> list[JobResult]:
    """The results of ``pending`` futures (future -> job) as ``completed``
    yields them, ``done`` called as each ends, in the order of ``jobs``.  A
    future whose worker died (killed, out of memory, lost more often than
    retried) fails its job, not the grid."""
    results = []
    for future in completed:
        try:
            results.append(future.result())
        except Exception as error:
            results.append(JobResult(pending[future], -1, 0.0, f"worker lost ({type(error).__name__}: {error})"))
        if done:
            done(results[-1], len(results), len(jobs))
    order = {job.name: i for i, job in enumerate(jobs)}
    return sorted(results, key=lambda r: order[r.job.name])


class ExecutorUnavailable(RunFileError):
    """The executor asked for is not installed or not reachable."""


def run_jobs_dask(jobs: list[Job], workers: int, log_dir: Path, done=None, scheduler: str | None = None,
                  retries: int = 3, preload=()) -> list[JobResult]:
    """Every job on a Dask cluster: the scheduler at ``scheduler``, or a
    LocalCluster of ``workers`` single-threaded worker processes.  A job
    whose worker is lost is resubmitted (up to ``retries`` times) and, being
    ``drake-curio run ... --resume``, continues from its checkpoint; the
    files are those of the local executor.  The run directories and logs must
    be on a file system every worker sees.  ``preload``: modules a
    LocalCluster's workers import at start."""
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise ExecutorUnavailable("the dask executor needs dask.distributed: pip install 'drake-curio[cluster]'") from None
    with contextlib.ExitStack() as stack:
        if scheduler is None:
            cluster = stack.enter_context(LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                                       dashboard_address=None, preload=list(preload)))
            client = stack.enter_context(Client(cluster))
        else:
            try:
                client = stack.enter_context(Client(scheduler, timeout="20s"))
            except (OSError, TimeoutError) as error:
                raise ExecutorUnavailable(f"no Dask scheduler at {scheduler} ({type(error).__name__}: {error})") from None
        submitted = {client.submit(run_job, job, Path(log_dir).resolve(), key=f"drake-curio-{job.name}-{id(jobs)}",
                                   pure=False, retries=retries): job for job in jobs}
        return _gather(as_completed(submitted), submitted, jobs, done)
