"""Atomic file writes, below every layer (scenes, experiments and the runner
all write files a reader must never see half-written)."""

from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path


def write_atomic(path: Path, data: bytes | str) -> None:
    """Write ``path`` through a temporary file and a rename: readers see the
    old or the new file, never half of one; the data is on disk (fsync)
    before the rename.  The temporary has a unique name in the same
    directory, so two processes writing one path never share it, and it is
    removed when the write fails (a full disk, an interrupt)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = None
    try:
        descriptor, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
        with os.fdopen(descriptor, "wb") as file:
            file.write(data.encode() if isinstance(data, str) else data)
            file.flush()
            os.fsync(file.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException as error:
        if tmp is not None:
            with contextlib.suppress(FileNotFoundError):
                os.unlink(tmp)
        if isinstance(error, OSError):  # a full disk, a directory not writable: name the file, not the temporary
            raise OSError(error.errno, error.strerror, str(path)) from None
        raise
