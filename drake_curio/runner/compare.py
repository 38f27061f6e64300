"""``drake-curio compare EXPERIMENT``: a grid of learning runs (algorithms
x seeds), run in parallel processes here, then one report.

The grid is a list of :class:`Job`, each one ``drake-curio run`` command line
writing its own run directory, and carrying ``--resume``: running a job
again continues or leaves its run, whatever stopped it.  The list is written
to ``OUT/jobs.json`` before anything runs (a grid with more seeds or
algorithms may later extend it in place), so another executor (a cluster
engine's array job) can take the same commands unchanged; here
:func:`run_jobs` runs each as a process of its own (at most ``workers`` at a
time, each dying with the compare: :mod:`.child`), so a job that crashes,
even inside Drake, fails alone; :func:`run_jobs_dask` gives them to a Dask
cluster (a LocalCluster here, or any scheduler's address: docs/cluster.md).
One compare at a time writes OUT (its lock is held while the grid runs).

OUT/jobs.json          the job list (schema ``drake-curio-jobs/1``)
OUT/<job>/             each job's run directory (:mod:`.learning_run`)
OUT/logs/<job>.txt     each job's terminal output, appended
OUT/report/            the report over every finished job (:mod:`.report`)
"""

from __future__ import annotations

import contextlib
import dataclasses as dc
import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

from drake_curio.files import RunFileError, locked, parse_json, write_atomic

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
    any other list is refused.  The caller holds OUT's lock (:func:`comparing`)."""
    path = Path(out) / JOBS_FILE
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


def comparing(out: Path):
    """OUT's lock, held by one compare while it plans, runs and reports; a
    second compare into OUT is refused at once (RunDirectoryInUse)."""
    return locked(out, busy=f"{out} is being written by another compare; wait for it to end, or choose another --out")


def read_jobs(path: Path) -> list[Job]:
    try:
        document = parse_json(Path(path).read_text(encoding="utf-8"))
        assert document["schema"] == JOBS_SCHEMA
        jobs = [Job(j["name"], tuple(j["argv"]), j["out"]) for j in document["jobs"]]
        assert all(isinstance(a, str) for job in jobs for a in (job.name, job.out, *job.argv)) and all(j.argv for j in jobs)
        return jobs
    except (OSError, ValueError, KeyError, TypeError, AssertionError):
        raise RunFileError(f"{path} is not a job list of this version ({JOBS_SCHEMA})") from None


@dc.dataclass
class JobResult:
    job: Job
    code: int
    """The job's exit status; negative: the signal that ended it."""
    seconds: float
    last_line: str
    log: Path | None = None
    """The job's terminal output."""

    @property
    def state(self) -> str:
        if self.code == 0:
            return "done"
        how = f"signal {signal.Signals(-self.code).name}" if self.code < 0 and -self.code in _SIGNALS else f"exit {self.code}"
        return f"FAILED ({how}): {self.last_line} [log: {self.log}]"


_SIGNALS = {s.value for s in signal.Signals}


def run_job(job: Job, log_dir: Path, main: Callable[[list[str]], int]) -> JobResult:
    """Run one job's command in this process (a Dask worker's) through
    ``main``, the command line's entry point (``drake_curio.cli.main``, given
    by the caller: the runner stands below the CLI), its output appended to
    ``log_dir/<name>.txt``; any exception or exit of the job, SystemExit
    included, is its result, not the worker's."""
    log_dir.mkdir(parents=True, exist_ok=True)
    log = log_dir / f"{job.name}.txt"
    began = time.perf_counter()
    with open(log, "a", encoding="utf-8") as file, contextlib.redirect_stdout(file), contextlib.redirect_stderr(file):
        try:
            code = main(list(job.argv[1:]))
        except SystemExit as exit:
            code = exit.code if isinstance(exit.code, int) else 1
            if not isinstance(exit.code, int):
                print(exit.code)  # sys.exit("message")
        except Exception as error:  # a failed job is reported, the others go on
            print(f"{type(error).__name__}: {error}")
            code = 1
    return JobResult(job, code, time.perf_counter() - began, _last_line(log), log)


def _last_line(log: Path) -> str:
    lines = log.read_text(encoding="utf-8", errors="replace").strip().splitlines()
    return lines[-1][:300] if lines else ""


def command(argv) -> list[str]:
    """A job's command as this machine runs it: ``drake-curio`` is this
    interpreter's (the installed script need not be on the PATH)."""
    argv = list(argv)
    return [sys.executable, "-m", "drake_curio.cli", *argv[1:]] if argv[0] == "drake-curio" else argv


THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
"""The BLAS / OpenMP thread counts a job's process is started with."""


def job_environment(workers: int, environ=None) -> dict[str, str]:
    """The environment of a job among ``workers`` running at once: each gets
    an equal share of the machine's cores for its BLAS threads (at least
    one), unless the user set the count.  Without it every job's OpenBLAS
    starts a thread per core and two jobs on two cores fight over them
    (benchmarks/compare_speedup.py: ``--jobs 2`` 1.40x faster than
    ``--jobs 1`` with them, 1.53x with one thread a job)."""
    environ = dict(os.environ if environ is None else environ)
    threads = str(max(1, (os.cpu_count() or 1) // max(1, workers)))
    return {**environ, **{name: threads for name in THREAD_VARIABLES if name not in environ}}


def run_jobs(jobs: list[Job], workers: int, log_dir: Path, done=None, poll: float = 0.05) -> list[JobResult]:
    """Every job as a process of its own, at most ``workers`` at a time,
    its output appended to ``log_dir/<name>.txt``; ``done(result, finished,
    total)`` is called as each ends.  A job that fails or crashes (a signal)
    is its result; the others go on.  Each job dies with this process
    (:mod:`.child`), and jobs still running when this returns early (an
    interrupt) are killed."""
    log_dir = Path(log_dir)
    log_dir.mkdir(parents=True, exist_ok=True)
    waiting, running, results = list(jobs), {}, []
    environment = job_environment(workers)
    try:
        while waiting or running:
            while waiting and len(running) < workers:
                job = waiting.pop(0)
                log = log_dir / f"{job.name}.txt"
                with open(log, "ab") as output:  # the child holds its own descriptor
                    process = subprocess.Popen([sys.executable, "-m", "drake_curio.runner.child", str(os.getpid()),
                                                *command(job.argv)], stdout=output, stderr=subprocess.STDOUT,
                                               stdin=subprocess.DEVNULL, env=environment)
                running[process] = (job, time.perf_counter(), log)
            ended = [process for process in running if process.poll() is not None]
            if not ended:
                time.sleep(poll)
            for process in ended:
                job, began, log = running.pop(process)
                results.append(JobResult(job, process.returncode, time.perf_counter() - began, _last_line(log), log))
                if done:
                    done(results[-1], len(results), len(jobs))
    finally:
        for process in running:
            process.kill()
            process.wait()
    return _in_job_order(results, jobs)


def _in_job_order(results: list[JobResult], jobs: list[Job]) -> list[JobResult]:
    order = {job.name: i for i, job in enumerate(jobs)}
    return sorted(results, key=lambda r: order[r.job.name])


def _gather(completed, pending: dict, jobs: list[Job], done, log_dir: Path) -> list[JobResult]:
    """The results of ``pending`` futures (future -> job) as ``completed``
    yields them, ``done`` called as each ends, in the order of ``jobs``.  A
    future whose worker died (killed, out of memory, lost more often than
    retried) fails its job, not the grid."""
    results = []
    for future in completed:
        try:
            results.append(future.result())
        except Exception as error:
            job = pending[future]
            results.append(JobResult(job, 1, 0.0, f"worker lost ({type(error).__name__}: {error})",
                                     Path(log_dir) / f"{job.name}.txt"))
        if done:
            done(results[-1], len(results), len(jobs))
    return _in_job_order(results, jobs)


class ExecutorUnavailable(RunFileError):
    """The executor asked for is not installed or not reachable."""


def run_jobs_dask(jobs: list[Job], workers: int, log_dir: Path, main: Callable[[list[str]], int], done=None,
                  scheduler: str | None = None, retries: int = 3, preload=()) -> list[JobResult]:
    """Every job on a Dask cluster through ``main`` (:func:`run_job`): the scheduler at ``scheduler``, or a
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
        submitted = {client.submit(run_job, job, Path(log_dir).resolve(), main, key=f"drake-curio-{job.name}-{id(jobs)}",
                                   pure=False, retries=retries): job for job in jobs}
        return _gather(as_completed(submitted), submitted, jobs, done, log_dir)
