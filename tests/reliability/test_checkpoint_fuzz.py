"""Every damaged checkpoint is refused with one CheckpointError line: random
single-bit flips anywhere in the file and truncations at random lengths (a
few hundred cases in CI; CHECKPOINT_FUZZ_CASES raises the count)."""

import os

import numpy as np
import pytest

from drake_curio.cli import main
from drake_curio.runner.checkpoint import CheckpointError, read_checkpoint
from drake_curio.runner.learning_run import read_run_config
from drake_curio.runner.checkpoint import fingerprint
from arm_runs import copy_run, files, finished_run, one_line_refusal, run_argv

CASES = int(os.environ.get("CHECKPOINT_FUZZ_CASES", "300"))


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    return finished_run(tmp_path_factory.mktemp("finished") / "run")


def refused(path, key) -> str:
    with pytest.raises(CheckpointError) as caught:
        read_checkpoint(path, key)
    message = str(caught.value)
    assert "\n" not in message and str(path) in message
    return message


def test_every_flipped_bit_and_every_truncation_is_refused_in_one_line(finished, tmp_path):
    key = fingerprint(read_run_config(finished))
    original = (finished / "checkpoint.npz").read_bytes()
    read_checkpoint(finished / "checkpoint.npz", key)  # the undamaged file reads
    rng = np.random.default_rng(11)
    path = tmp_path / "checkpoint.npz"
    reasons = set()
    for bit in rng.choice(8 * len(original), size=CASES, replace=False):
        damaged = bytearray(original)
        damaged[bit // 8] ^= 1 << (bit % 8)
        path.write_bytes(bytes(damaged))
        reasons.add(refused(path, key).split(" ", 1)[1])
    for length in rng.integers(0, len(original), size=CASES // 3):
        path.write_bytes(original[:length])
        reasons.add(refused(path, key).split(" ", 1)[1])
    assert reasons <= {"is damaged (its contents do not match its checksum)",
                       "is not a checkpoint of this version (no checksum at its end: truncated, "
                       "or written by another program)"}


@pytest.mark.parametrize("where", [0.02, 0.5, 0.999])
def test_resume_from_a_damaged_checkpoint_is_refused_and_changes_nothing(finished, tmp_path, capsys, where):
    out = copy_run(finished, tmp_path / "run")
    data = bytearray((out / "checkpoint.npz").read_bytes())
    data[int(where * len(data))] ^= 0x10
    (out / "checkpoint.npz").write_bytes(bytes(data))
    before = files(out)
    assert main(run_argv(out) + ["--resume"]) == 2
    assert "checkpoint.npz is damaged" in one_line_refusal(capsys)
    assert main(["report", str(out), "--out", str(tmp_path / "r")]) == 2
    assert "checkpoint.npz is damaged" in one_line_refusal(capsys)
    assert files(out) == before
