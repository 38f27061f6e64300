"""Run-directory files: append-only episode logs, the directory lock and
JSON reading, below every layer (the runner writes run directories with
them, and so does an experiment's own demo run)."""

from __future__ import annotations

import contextlib
import dataclasses as dc
import fcntl
import json
import os
from pathlib import Path

from drake_curio.atomic import write_atomic  # noqa: F401  (the run directory's writer, re-exported)

EPISODES_FILE = "episodes.jsonl"

LOCK_FILE = ".lock"


class RunFileError(ValueError):
    """A run directory or file that cannot be used as asked (one line)."""


class RunDirectoryInUse(RunFileError):
    """A run directory that may not be written: it holds another run, or
    another process is writing it."""


@contextlib.contextmanager
def locked(directory: Path, busy: str | None = None):
    """Hold an exclusive advisory lock (flock) on ``directory``/.lock while
    writing a run, so two processes never write one directory; the second
    gets :class:`RunDirectoryInUse` at once (``busy``: its message).  The
    lock goes with the process."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    with open(directory / LOCK_FILE, "a") as handle:
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise RunDirectoryInUse(busy or f"{directory} is being written by another process") from None
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


def parse_json(text: str | bytes):
    """``json.loads``, with every unreadable document a ValueError: a syntax
    error, an integer of more digits than Python converts, and a document
    nested too deeply to parse (a RecursionError otherwise)."""
    try:
        return json.loads(text)
    except RecursionError:
        raise ValueError("nested too deeply to read") from None


class EpisodeLog:
    """``episodes.jsonl``: one JSON object per line, appended and flushed (and
    fsynced) as each episode ends, so a killed run loses at most the episode
    in flight.  Opening never truncates; :meth:`cut` does, when a run that
    is known to continue drops the torn line of a kill."""

    def __init__(self, path: Path):
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._file = open(self.path, "ab")

    def append(self, record: dict) -> None:
        """Append one record as a line."""
        line = (json.dumps(record, separators=(",", ":")) + "\n").encode()
        try:
            self._file.write(line)
            self._file.flush()
            os.fsync(self._file.fileno())
        except OSError as error:  # a full disk: name the file
            raise OSError(error.errno, error.strerror, str(self.path)) from None

    def cut(self, size: int) -> None:
        """Truncate the file to ``size`` bytes (appending goes on there)."""
        os.ftruncate(self._file.fileno(), size)

    def close(self) -> None:
        self._file.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


@dc.dataclass
class LogContents:
    """An episode log as read, nothing changed: its complete records, the
    bytes their lines take, and the file's size (larger when a torn last
    line follows: the execution in flight at a kill)."""

    records: list[dict]
    complete: int = 0
    size: int = 0

    @property
    def torn(self) -> bool:
        return self.size > self.complete


def scan_log(path: Path) -> LogContents:
    """The episode log at ``path``, read and checked, changing nothing.  A
    last line without its line end or not JSON is the torn line of a kill
    (left out); a bad line before the last is damage: a RunFileError names
    it."""
    path = Path(path)
    data = path.read_bytes()
    records, complete = [], 0
    lines = data.splitlines(keepends=True)
    for number, line in enumerate(lines, start=1):
        try:
            if not line.endswith(b"\n"):
                raise ValueError("no line end")
            record = parse_json(line)
            if not isinstance(record, dict):
                raise ValueError("not a record")
        except ValueError:
            if number < len(lines):
                raise RunFileError(f"{path} line {number} is damaged (not a JSON record)") from None
            break
        complete += len(line)
        records.append(record)
    return LogContents(records, complete, len(data))
