"""Run-directory files: append-only episode logs and atomic writes."""

from __future__ import annotations

import contextlib
import fcntl
import json
import os
from pathlib import Path

from drake_curio.atomic import write_atomic  # noqa: F401  (the runner's writer, re-exported)

EPISODES_FILE = "episodes.jsonl"

LOCK_FILE = ".lock"


class RunFileError(ValueError):
    """A run directory or file that cannot be used as asked (one line)."""


class RunDirectoryInUse(RunFileError):
    """A run directory that may not be written: it holds another run, or
    another process is writing it."""


@contextlib.contextmanager
def locked(directory: Path):
    """Hold an exclusive advisory lock (flock) on ``directory``/.lock while
    writing a run, so two processes never write one directory; the second
    gets :class:`RunDirectoryInUse` at once.  The lock goes with the process."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    with open(directory / LOCK_FILE, "a") as handle:
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise RunDirectoryInUse(f"{directory} is being written by another process") from None
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


class EpisodeLog:
    """``episodes.jsonl``: one JSON object per line, appended and flushed (and
    fsynced) as each episode ends, so a killed run loses at most the episode
    in flight.  Opening never truncates."""

    def __init__(self, path: Path):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._file = open(self.path, "a", encoding="utf-8")

    def append(self, record: dict) -> None:
        self._file.write(json.dumps(record, separators=(",", ":")) + "\n")
        self._file.flush()
        os.fsync(self._file.fileno())

    def close(self) -> None:
        self._file.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def read_episodes(path: Path) -> list[dict]:
    """The records of an episode log; a torn last line (a run killed while
    writing) is ignored."""
    records = []
    with open(path, encoding="utf-8") as file:
        for line in file:
            try:
                records.append(json.loads(line))
            except json.JSONDecodeError:
                break
    return records


def repair_log(path: Path) -> list[dict]:
    """The records of an episode log about to be continued, with a torn last
    line (the episode in flight when a run was killed) cut off the file, so
    appending goes on at a line boundary.  A bad line before the last is not
    a kill but damage: a RunFileError names it and the file is left as it is."""
    path = Path(path)
    records, good_bytes = [], 0
    with open(path, "rb") as file:
        lines = file.readlines()
    for number, line in enumerate(lines, start=1):
        try:
            if not line.endswith(b"\n"):
                raise ValueError("no line end")
            records.append(json.loads(line))
        except ValueError:
            if number < len(lines):
                raise RunFileError(f"{path} line {number} is damaged (not a JSON record)") from None
            break
        good_bytes += len(line)
    if good_bytes < path.stat().st_size:
        with open(path, "r+b") as file:
            file.truncate(good_bytes)
    return records
