"""Checkpoints of a run: one NPZ archive and its checksum, written
atomically, no pickle.

The archive holds numpy arrays (the episodic memory, :meth:`Learner.state
<drake_curio.learning.sgim.Learner.state>`) and one ``meta`` entry, the UTF-8
bytes of a JSON document with the schema name, the fingerprint of the run's
configuration and every other value that changes during the run.  After the
archive come 73 bytes, ``\nsha256:`` and the hex SHA-256 of the archive and
a line end (``numpy.load`` still opens the file: zip readers find the archive
before trailing bytes).  Every flipped bit and every truncation therefore
fails the checksum.  Reading never unpickles (``allow_pickle=False``); a
file that is not such a checkpoint, damaged, of another schema, or of another
run is refused with a :class:`CheckpointError` naming the file and the
reason.
"""

from __future__ import annotations

import hashlib
import io
import json
from pathlib import Path

import numpy as np

from drake_curio.files import RunFileError, parse_json, write_atomic

SCHEMA = "drake-curio-checkpoint/2"
CHECKSUM = b"\nsha256:"
TRAILER_BYTES = len(CHECKSUM) + 64 + 1
CHECKPOINT_FILE = "checkpoint.npz"


class CheckpointError(RunFileError):
    """A checkpoint that cannot be continued from (one line: file and reason)."""


def fingerprint(config: dict) -> str:
    """SHA-256 of the configuration's canonical JSON."""
    return hashlib.sha256(json.dumps(config, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def write_checkpoint(path: Path, meta: dict, arrays: dict[str, np.ndarray]) -> None:
    if "meta" in arrays:
        raise ValueError("checkpoint arrays may not be named 'meta'")
    document = json.dumps({"schema": SCHEMA, **meta}, separators=(",", ":")).encode()
    buffer = io.BytesIO()
    np.savez(buffer, meta=np.frombuffer(document, dtype=np.uint8), **arrays)
    archive = buffer.getvalue()
    write_atomic(path, archive + CHECKSUM + hashlib.sha256(archive).hexdigest().encode() + b"\n")


def read_checkpoint(path: Path, expected_fingerprint: str) -> tuple[dict, dict[str, np.ndarray]]:
    """(meta, arrays) of the checkpoint at ``path`` for the run whose
    configuration has ``expected_fingerprint``."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as error:
        raise CheckpointError(f"{path} cannot be read ({error.strerror})") from None
    archive, trailer = data[:-TRAILER_BYTES], data[-TRAILER_BYTES:]
    if len(data) < TRAILER_BYTES or not trailer.startswith(CHECKSUM) or not trailer.endswith(b"\n"):
        raise CheckpointError(f"{path} is not a checkpoint of this version (no checksum at its end: "
                              f"truncated, or written by another program)")
    if hashlib.sha256(archive).hexdigest().encode() != trailer[len(CHECKSUM):-1]:
        raise CheckpointError(f"{path} is damaged (its contents do not match its checksum)")
    try:
        stored = np.load(io.BytesIO(archive), allow_pickle=False)
        if not isinstance(stored, np.lib.npyio.NpzFile):
            raise ValueError("an .npy array, not an .npz archive")
        with stored:
            arrays = {name: stored[name] for name in stored.files}
        meta = parse_json(arrays.pop("meta").tobytes().decode())
    except Exception as error:  # noqa: BLE001 - whatever a file that passed its checksum but is no archive raises
        raise CheckpointError(f"{path} is not a readable checkpoint ({type(error).__name__}: {error})") from None
    if not isinstance(meta, dict) or meta.get("schema") != SCHEMA:
        schema = meta.get("schema") if isinstance(meta, dict) else None
        raise CheckpointError(f"{path} has schema {schema!r}; this version reads {SCHEMA!r}")
    if meta.get("fingerprint") != expected_fingerprint:
        raise CheckpointError(f"{path} belongs to another configuration than the run's config.json")
    return meta, arrays
