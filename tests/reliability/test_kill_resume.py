"""Kill and resume at random points: a ``drake-curio run`` process killed with
SIGKILL at a random moment (while it executes, appends to its log, writes its
evaluation or its checkpoint) and then resumed ends with the files of the run
never stopped.  KILL_RESUME_CASES kill points in CI (default 6)."""

import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from arm_runs import records

CASES = int(os.environ.get("KILL_RESUME_CASES", "6"))
EPISODES = 600


def argv(out):
    return [sys.executable, "-m", "drake_curio.cli", "run", "planar-arm", "--algorithm", "saggriac", "--episodes",
            str(EPISODES), "--eval-every", "10", "--checkpoint-every", "10", "--out", str(out)]


def contents(out):
    """What a reader of the run compares: the log without wall-clock seconds,
    the evaluation, the checkpoint's arrays and values."""
    from drake_curio.runner.checkpoint import fingerprint, read_checkpoint
    from drake_curio.runner.learning_run import read_run_config

    meta, arrays = read_checkpoint(out / "checkpoint.npz", fingerprint(read_run_config(out)))
    return records(out), (out / "evaluation.csv").read_text(), meta, {k: v.tolist() for k, v in arrays.items()}


@pytest.fixture(scope="module")
def whole(tmp_path_factory):
    out = tmp_path_factory.mktemp("whole") / "run"
    began = time.perf_counter()
    subprocess.run(argv(out), check=True, capture_output=True)
    return out, time.perf_counter() - began


def test_a_run_killed_at_random_moments_and_resumed_ends_as_the_run_never_stopped(whole, tmp_path):
    reference, seconds = whole
    rng = np.random.default_rng(2026)
    killed_after = []
    for case in range(CASES):
        out = tmp_path / f"run{case}"
        process = subprocess.Popen(argv(out), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        while not (out / "episodes.jsonl").exists() and process.poll() is None:
            time.sleep(0.002)
        time.sleep(rng.uniform(0, 0.8 * seconds))
        process.send_signal(signal.SIGKILL)
        process.wait()
        log = (out / "episodes.jsonl").read_bytes()
        killed_after.append((log.count(b"\n"), not log.endswith(b"\n")))
        resumed = subprocess.run(argv(out) + ["--resume"], capture_output=True, text=True)
        assert resumed.returncode == 0, resumed.stderr
        assert contents(out) == contents(reference), f"killed after {killed_after[-1]}"
        assert not [p.name for p in out.iterdir() if p.name.endswith(".tmp")]  # no temporary left behind
    print("killed after (lines logged, torn line):", killed_after)
    assert len({lines for lines, _ in killed_after}) > 1  # the kills fell at different points


def test_a_finished_runs_checkpoint_covers_its_whole_log(whole):
    """The reference run's checkpoint covers exactly its log (the digest a resume checks)."""
    from drake_curio.runner.learning_run import log_digest

    reference, _ = whole
    meta = contents(reference)[2]
    logged = [json.loads(line) for line in (reference / "episodes.jsonl").read_text().splitlines()]
    assert meta["episodes_done"] == EPISODES and meta["log_sha256"] == log_digest(logged).hexdigest()
