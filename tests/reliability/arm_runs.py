"""Small planar-arm runs through the command, for the reliability tests
(the planar arm needs no simulator, so each run takes a second)."""

from __future__ import annotations

import hashlib
import json
import shutil
from pathlib import Path

from drake_curio.cli import main

EPISODES, EVAL_EVERY, CHECKPOINT_EVERY = 60, 20, 20


def run_argv(out: Path, seed: int = 0, episodes: int = EPISODES, algorithm: str = "saggriac") -> list[str]:
    return ["run", "planar-arm", "--algorithm", algorithm, "--episodes", str(episodes), "--seed", str(seed),
            "--eval-every", str(EVAL_EVERY), "--checkpoint-every", str(CHECKPOINT_EVERY), "--out", str(out)]


def finished_run(out: Path, seed: int = 0) -> Path:
    assert main(run_argv(out, seed)) == 0
    return out


def copy_run(source: Path, target: Path) -> Path:
    shutil.copytree(source, target, ignore=shutil.ignore_patterns(".lock"))
    return target


def files(out: Path) -> dict[str, str]:
    """Every file of a directory by its SHA-256 (figures included)."""
    return {str(p.relative_to(out)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(out.rglob("*")) if p.is_file() and p.name != ".lock"}


def records(out: Path) -> list[dict]:
    """episodes.jsonl without the wall-clock field."""
    return [{k: v for k, v in json.loads(line).items() if k != "wall_seconds"}
            for line in (out / "episodes.jsonl").read_text().splitlines()]


def one_line_refusal(capsys) -> str:
    """What the command printed on stderr, checked to be one refusal line."""
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("drake-curio: ") and "Traceback" not in err, err
    return err
