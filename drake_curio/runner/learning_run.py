"""``drake-curio run EXPERIMENT --algorithm A``: one learner on one
experiment's world (:mod:`drake_curio.experiments`), into a run directory.

DIR/config.json     the run's parameters (experiment, episodes, eval_every,
                    world, learner) and its provenance (package version, git
                    commit)
DIR/episodes.jsonl  one line per execution, appended and flushed as it ends:
                    goal episode, strategy, task space, goal, theta (exact,
                    so the execution can be replayed), outcome,
                    whether any task space was reached, competence, wall
                    seconds
DIR/evaluation.csv  every ``eval_every`` executions the frozen learner's mean
                    distance to the experiment's evaluation sets per task
                    space and overall (seed 001 Fig. 5), and the experiment's
                    own columns; evaluating never changes the learner
DIR/checkpoint.npz  every ``checkpoint_every`` executions and at the end, the
                    learner, the world's noise generator and the run's
                    counters (:mod:`.checkpoint`), written atomically
DIR/*.png           the experiment's figures of the run

Resuming (``resume=True``) continues the run in DIR from its checkpoint (or
from the start when it has none yet): the executions logged after the
checkpoint are executed again, checked equal to their lines in the log and
not written twice, so a run killed at any point loses at most the execution
in flight and ends with the same files as a run never stopped.  ``resume``
on a directory without a run starts one, so a job's command can always
carry it.
"""

from __future__ import annotations

import dataclasses as dc
import hashlib
import json
import subprocess
import time
from collections import Counter
from pathlib import Path

import numpy as np

import drake_curio
from drake_curio.experiments.base import Experiment
from drake_curio.runner import interaction
from drake_curio.runner.checkpoint import CHECKPOINT_FILE, CheckpointError, fingerprint, read_checkpoint, write_checkpoint
from drake_curio.runner.config import ConfigError, read_json
from drake_curio.files import (EPISODES_FILE, EpisodeLog, LogContents, RunDirectoryInUse, RunFileError, locked,
                                      scan_log, write_atomic)

CONFIG_FILE = "config.json"
EVALUATION_FILE = "evaluation.csv"
RUN_KEYS = ("experiment", "episodes", "eval_every", "world", "learner")
"""The keys of config.json that define a run (the others record provenance)."""


def _git_commit() -> str | None:
    """The commit of the checkout this package is imported from, with
    "-dirty" when the package has uncommitted changes; None outside git."""
    package = Path(__file__).resolve().parents[1]
    try:
        def git(*args):
            return subprocess.run(["git", *args], capture_output=True, text=True, check=True, cwd=package).stdout

        commit = git("rev-parse", "HEAD").strip()
        return commit + ("-dirty" if git("status", "--porcelain", "--", ".").strip() else "")
    except (OSError, subprocess.CalledProcessError):
        return None


COMMIT = _git_commit()
"""Read once, when this module is imported: the code a run executes, even if
the checkout changes while it runs."""


def run_config(experiment: Experiment, world, learner, episodes: int, eval_every: int) -> dict:
    """The run-defining part of config.json, as its JSON reads back."""
    config = {"experiment": experiment.name, "episodes": episodes, "eval_every": eval_every,
              "world": dc.asdict(world), "learner": dc.asdict(learner)}
    return json.loads(json.dumps(config))


def read_run_config(out: Path) -> dict | None:
    """The run-defining part of ``out``/config.json, None when there is none;
    a ConfigError when the file is not a run configuration."""
    path = Path(out) / CONFIG_FILE
    if not path.exists():
        return None
    stored = read_json(path, "run configuration")
    missing = [key for key in RUN_KEYS if key not in stored]
    if missing:
        raise ConfigError(f"run configuration {path} is malformed: no {', '.join(repr(k) for k in missing)}")
    return {key: stored[key] for key in RUN_KEYS}


def difference(stored, wanted, where: str = "") -> str | None:
    """The first difference between two JSON values, as 'key: A there, B here'."""
    if isinstance(stored, dict) and isinstance(wanted, dict):
        for key in sorted(set(stored) | set(wanted)):
            found = difference(stored.get(key), wanted.get(key), f"{where}.{key}" if where else key)
            if found:
                return found
        return None
    return None if stored == wanted else f"{where}: {stored!r} there, {wanted!r} asked"


@dc.dataclass
class LearningRunSummary:
    episodes: int
    reached: int
    """Executions that reached at least one task space (touched the tablet)."""
    seconds: float
    final_errors: dict[str, float]
    files: list[Path]
    strategies: dict[str, int]
    task_spaces: dict[str, int]
    resumed_at: int | None = None
    """The execution the run continued from, None for a run started here."""


def run_learner(experiment: Experiment, world_config, learner_config, episodes: int, out: Path,
                eval_every: int = 100, progress=None, resume: bool = False,
                checkpoint_every: int = 100) -> LearningRunSummary:
    """Run (or with ``resume`` continue) one learner of ``experiment`` into ``out`` (module
    docstring).  Refused before anything is written, with
    :class:`~drake_curio.files.RunDirectoryInUse`,
    :class:`~drake_curio.runner.config.ConfigError` or
    :class:`~drake_curio.runner.checkpoint.CheckpointError`: a directory holding another experiment, a
    run without ``resume``, a malformed config.json, a checkpoint that is
    unreadable or of another run, a log that does not replay, a directory
    another process is writing."""
    with locked(out):
        return _run_learner(experiment, world_config, learner_config, episodes, Path(out), eval_every, progress,
                            resume, checkpoint_every)


def _run_learner(experiment, world_config, learner_config, episodes, out, eval_every, progress, resume,
                 checkpoint_every):
    config = run_config(experiment, world_config, learner_config, episodes, eval_every)
    stored = read_run_config(out)
    log_path, checkpoint_path = out / EPISODES_FILE, out / CHECKPOINT_FILE
    if stored is None:
        if log_path.exists() or checkpoint_path.exists():
            raise RunDirectoryInUse(f"{out} holds run files but no {CONFIG_FILE}; choose another --out")
    elif found := difference(stored, config):
        raise RunDirectoryInUse(f"{out} holds a different experiment ({found}); choose another --out")
    elif not resume:
        raise RunDirectoryInUse(f"{out} already holds this run; add --resume to continue it, or choose another --out")

    run = interaction.of(experiment).run(experiment, world_config, learner_config)
    columns = ["episode", *run.columns]
    key = fingerprint(config)
    done, reached, rows = 0, 0, []
    logged = scan_log(log_path) if stored is not None and log_path.exists() else LogContents([])
    _check_length(logged, episodes, log_path)
    if stored is not None and checkpoint_path.exists():
        meta, arrays = read_checkpoint(checkpoint_path, key)
        try:
            run.restore(meta, arrays)
            done, reached, rows = int(meta["episodes_done"]), int(meta["reached"]), list(meta["evaluation"])
            if meta["evaluation_columns"] != columns:
                raise ValueError(f"its evaluation has the columns {meta['evaluation_columns']}, this run {columns}")
        except (KeyError, TypeError, ValueError, IndexError, AttributeError) as error:
            raise CheckpointError(f"{checkpoint_path} does not fit this run ({type(error).__name__}: {error})") from None
        check_covered(logged, meta, log_path, checkpoint_path)
    if stored is None:
        provenance = {"version": getattr(drake_curio, "__version__", None), "commit": COMMIT}
        write_atomic(out / CONFIG_FILE, json.dumps({**config, **provenance}, indent=1) + "\n")

    def evaluate(n):
        errors = run.evaluate(n)
        rows.append([n] + [errors[c] for c in columns[1:]])

    def write_evaluation():
        write_atomic(out / EVALUATION_FILE, evaluation_text(columns, rows))

    # The log up to here is the checkpoint's (checked); its digest goes on
    # with every line, so each checkpoint covers the lines before it.
    covered = log_digest(logged.records[:done])

    def checkpoint(n):
        values, arrays = run.state()
        meta = {"fingerprint": key, "episodes_done": n, "reached": reached, "evaluation": rows,
                "evaluation_columns": columns, "log_sha256": covered.hexdigest(), **values}
        write_checkpoint(checkpoint_path, meta, arrays)

    # Executions already in the log are executed again and checked, and nothing
    # is written (nor the torn line of a kill cut) until the first new one: a
    # log that does not replay is refused with the directory as it was.
    replay_until = min(len(logged.records), episodes)
    origin = f"the checkpoint at execution {done}" if done else "the start (no checkpoint yet)"
    if done == 0:
        evaluate(0)
        if replay_until == 0:
            write_evaluation()
    records = list(logged.records[:done])
    torn = logged.torn  # the line in flight at a kill, cut once the run is known to go on
    start = time.perf_counter()
    with EpisodeLog(log_path) as log:
        for episode in range(done, episodes):
            record = run.execute(episode)
            reached += record["reached"]
            records.append(record)
            new = episode >= replay_until
            if new:
                if torn:  # every logged line has replayed: appending goes on after the last of them
                    log.cut(logged.complete)
                    torn = False
                log.append(record)
                covered.update(_digested(record))
            else:
                _check_replay(logged.records[episode], record, log_path, episode, origin)
                covered.update(_digested(logged.records[episode]))
            n = episode + 1
            if n % eval_every == 0 or n == episodes:
                evaluate(n)
                if new:
                    write_evaluation()
            if new and (n % checkpoint_every == 0 or n == episodes):
                checkpoint(n)
            if progress:
                progress(n, episodes)
        if torn:
            log.cut(logged.complete)
    if done < replay_until == episodes:  # the whole rest was replayed: its files are written now
        write_evaluation()
        checkpoint(episodes)
    if _text(out / EVALUATION_FILE) != evaluation_text(columns, rows):  # deleted or edited: restored
        write_evaluation()
    seconds = time.perf_counter() - start
    figures = experiment.run_figures(records, world_config, out, learner_config.algorithm)
    for stray in out.glob(".*.tmp"):  # the atomic writer's, left by a kill mid-write (the directory is ours: locked)
        stray.unlink(missing_ok=True)
    files = [out / CONFIG_FILE, log_path, out / EVALUATION_FILE, checkpoint_path, *figures]
    final = dict(zip(columns[1:], rows[-1][1:]))
    return LearningRunSummary(episodes, reached, seconds, final, files,
                              dict(Counter(str(r.get("strategy")) for r in records)),
                              dict(Counter(str(r.get("task_space")) for r in records)),
                              resumed_at=done if stored is not None else None)


def evaluation_text(columns: list[str], rows: list[list]) -> str:
    """evaluation.csv of ``rows`` (the checkpoint holds the rows, so a
    finished run's file is restored from it and checked against it)."""
    lines = [",".join(columns)] + [",".join([str(r[0])] + [f"{v:.6f}" for v in r[1:]]) for r in rows]
    return "\n".join(lines) + "\n"


def _text(path: Path) -> str | None:
    try:
        return path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return None


def _check_length(logged: LogContents, episodes: int, log_path: Path) -> None:
    if len(logged.records) > episodes:
        raise RunFileError(f"{log_path} holds {len(logged.records)} executions but the run has {episodes}; "
                           f"lines after {episodes} do not belong to it")


def _digested(record: dict) -> bytes:
    """A log record as its digest reads it: compact JSON without the
    wall-clock seconds, so equal runs have equal checkpoints."""
    return json.dumps({k: v for k, v in record.items() if k != "wall_seconds"}, separators=(",", ":")).encode() + b"\n"


def log_digest(records: list[dict]):
    """The SHA-256 (a running ``hashlib`` object) of ``records`` as the checkpoint covers them."""
    digest = hashlib.sha256()
    for record in records:
        digest.update(_digested(record))
    return digest


def check_covered(logged: LogContents, meta: dict, log_path: Path, checkpoint_path: Path) -> None:
    """Refuse a log whose lines before the checkpoint are not those the
    checkpoint was written after (their SHA-256 is in it)."""
    lines = int(meta["episodes_done"])
    digest = meta.get("log_sha256")
    if not isinstance(digest, str):
        raise CheckpointError(f"{checkpoint_path} does not record the log it covers")
    if len(logged.records) < lines or log_digest(logged.records[:lines]).hexdigest() != digest:
        raise CheckpointError(f"{log_path} lines 1-{lines} are not the executions {checkpoint_path} was written "
                              f"after (edited, cut, or another run's log)")


@dc.dataclass
class FinishedRun:
    """A finished run directory as :func:`read_finished_run` checked it."""

    config: dict
    """config.json, provenance included."""
    records: list[dict]
    evaluation: dict[str, np.ndarray]
    """evaluation.csv by column."""
    meta: dict
    """The final checkpoint's values (the learner's state among them)."""


def read_finished_run(directory: Path) -> FinishedRun:
    """A run directory whose every execution is logged and evaluated, with
    each file what the final checkpoint says it is: the log's SHA-256 and
    evaluation.csv's rows.  Anything else is a RunFileError (one line)."""
    directory = Path(directory)
    log_path, checkpoint_path = directory / EPISODES_FILE, directory / CHECKPOINT_FILE
    config = read_json(directory / CONFIG_FILE, "run configuration")
    try:
        episodes = int(config["episodes"])
        key = fingerprint({k: config[k] for k in RUN_KEYS})
    except (KeyError, TypeError, ValueError) as error:
        raise RunFileError(f"{directory / CONFIG_FILE} is not a run configuration ({type(error).__name__}: {error})") from None
    try:
        logged = scan_log(log_path)
    except OSError as error:
        raise RunFileError(f"{log_path} cannot be read ({error.strerror})") from None
    _check_length(logged, episodes, log_path)
    meta = read_checkpoint(checkpoint_path, key)[0] if checkpoint_path.exists() else {}
    if meta.get("episodes_done") != episodes:
        at = f"checkpoint at execution {meta['episodes_done']}" if meta else "no checkpoint yet"
        raise RunFileError(f"{directory} is not a finished run ({len(logged.records)} of {episodes} executions "
                           f"logged, {at}); continue it with --resume")
    check_covered(logged, meta, log_path, checkpoint_path)
    if logged.torn:
        raise RunFileError(f"{log_path} ends in a torn line after the run's last execution; "
                           f"`drake-curio run ... --resume` on the run cuts it")
    columns, rows = meta["evaluation_columns"], meta["evaluation"]
    if _text(directory / EVALUATION_FILE) != evaluation_text(columns, rows):
        raise RunFileError(f"{directory / EVALUATION_FILE} is not the evaluation its checkpoint holds (deleted or "
                           f"edited); `drake-curio run ... --resume` on the run restores it")
    evaluation = {column: np.array([float(f"{row[i]:.6f}") if i else row[i] for row in rows])
                  for i, column in enumerate(columns)}
    return FinishedRun(config, logged.records, evaluation, meta)


def restored_run(directory: Path):
    """The interaction run of a run directory as its checkpoint left it
    (its learner at ``.agent``), read as ``--resume`` reads it: the
    configuration's fingerprint over RUN_KEYS, not the one the file holds.
    For reading what a learner learnt; errors are one line, as ``--resume``'s."""
    from drake_curio.experiments import get
    from drake_curio.runner.config import from_mapping

    directory = Path(directory)
    config = read_json(directory / CONFIG_FILE, "run configuration")
    try:
        key = fingerprint({k: config[k] for k in RUN_KEYS})
        experiment = get(config["experiment"])
    except (KeyError, TypeError, ValueError) as error:
        raise RunFileError(f"{directory / CONFIG_FILE} is not a run configuration ({type(error).__name__}: {error})") from None
    world = from_mapping(experiment.config_type, config["world"], "world")
    learner = from_mapping(experiment.learner_config_type, config["learner"], "learner")
    run = interaction.of(experiment).run(experiment, world, learner)
    meta, arrays = read_checkpoint(directory / CHECKPOINT_FILE, key)
    try:
        run.restore(meta, arrays)
    except (KeyError, TypeError, ValueError, IndexError, AttributeError) as error:
        raise CheckpointError(f"{directory / CHECKPOINT_FILE} does not fit this run ({type(error).__name__}: {error})") from None
    return run


def _check_replay(logged: dict, record: dict, log_path: Path, episode: int, origin: str) -> None:
    replayed = json.loads(json.dumps(record))
    for field, value in replayed.items():
        if field == "theta" and logged.get(field) == np.round(value, 9).tolist():
            continue  # a line logged before policies were logged exactly (to 9 decimals): the same execution
        if field != "wall_seconds" and logged.get(field) != value:
            raise CheckpointError(f"{log_path} line {episode + 1} ({field}) differs from its execution again "
                                  f"from {origin}; the run does not replay here, so it is not continued")
