"""Checkpoints of a run: one NPZ file, written atomically, no pickle.

The file holds numpy arrays (the episodic memory, :meth:`Learner.state
<drake_curio.learning.sgim.Learner.state>`) and one ``meta`` entry, the UTF-8
bytes of a JSON document with the schema name, the fingerprint of the run's
configuration and every other value that changes during the run.  Reading
never unpickles (``allow_pickle=False``); a file that is not such a
checkpoint, of another schema, or of another run is refused with a
:class:`CheckpointError` naming the file and the reason.
"""

from __future__ import annotations

import hashlib
import io
import json
import zipfile
from pathlib import Path

import numpy as np

from drake_curio.runner.files import RunFileError, write_atomic

SCHEMA = "drake-curio-checkpoint/1"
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
    write_atomic(path, buffer.getvalue())


def read_checkpoint(path: Path, expected_fingerprint: str) -> tuple[dict, dict[str, np.ndarray]]:
    """(meta, arrays) of the checkpoint at ``path`` for the run whose
    configuration has ``expected_fingerprint``."""
    path = Path(path)
    try:
        stored = np.load(io.BytesIO(path.read_bytes()), allow_pickle=False)  # no file left open on damage
        if not isinstance(stored, np.lib.npyio.NpzFile):
            raise ValueError("an .npy array, not an .npz archive")
        with stored:
            arrays = {name: stored[name] for name in stored.files}
        meta = json.loads(arrays.pop("meta").tobytes().decode())
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile, UnicodeDecodeError) as error:
        raise CheckpointError(f"{path} is not a readable checkpoint ({type(error).__name__}: {error})") from None
    if not isinstance(meta, dict) or meta.get("schema") != SCHEMA:
        schema = meta.get("schema") if isinstance(meta, dict) else None
        raise CheckpointError(f"{path} has schema {schema!r}; this version reads {SCHEMA!r}")
    if meta.get("fingerprint") != expected_fingerprint:
        raise CheckpointError(f"{path} belongs to another configuration than the run's config.json")
    return meta, arrays
