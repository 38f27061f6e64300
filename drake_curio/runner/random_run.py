"""``drake-curio run poppy-tablet --policy random``: uniform random policies
on the poppy-tablet world, logged episode by episode (seed 001's Random
baseline without learning)."""

from __future__ import annotations

import dataclasses as dc
import time
from pathlib import Path

import numpy as np

from drake_curio.experiments.poppy_tablet.world import PoppyTablet, PoppyTabletConfig, write_replay
from drake_curio.figures import save
from drake_curio.experiments.poppy_tablet.figures import touches_figure
from drake_curio.runner.files import EpisodeLog, RunDirectoryInUse, locked

EPISODES_FILE = "episodes.jsonl"
REPLAY_EPISODES = 5


@dc.dataclass
class RandomRunSummary:
    episodes: int
    touched: int
    seconds: float
    files: list[Path]


def run_random(config: PoppyTabletConfig, episodes: int, out: Path, html: bool = False) -> RandomRunSummary:
    """Execute ``episodes`` policies drawn uniformly from [0,1]^37 with a
    generator seeded by ``config.seed`` and write ``out/episodes.jsonl``
    (theta, outcome, wall seconds per line, appended as each ends), the
    touch figure ``out/touches.png`` and with ``html`` a replay of the first
    episodes.  A directory that already holds an episode log is refused."""
    out = Path(out)
    with locked(out):
        return _run_random(config, episodes, out, html)


def _run_random(config: PoppyTabletConfig, episodes: int, out: Path, html: bool) -> RandomRunSummary:
    log_path = out / EPISODES_FILE
    if log_path.exists() or (out / "config.json").exists():
        raise RunDirectoryInUse(f"{out} already holds a run; choose another --out")
    world = PoppyTablet(config)
    policies = np.random.default_rng([config.seed, 2])
    start = time.perf_counter()
    thetas, outcomes = [], []
    with EpisodeLog(log_path) as log:
        for episode in range(episodes):
            theta = policies.uniform(size=world.space.dim)
            began = time.perf_counter()
            outcome = world.execute(theta).to_json()
            outcomes.append(outcome)
            log.append({
                "episode": episode,
                "theta": np.round(theta, 9).tolist(),
                "outcome": outcome,
                "wall_seconds": round(time.perf_counter() - began, 6),
            })
            thetas.append(theta)
    seconds = time.perf_counter() - start
    touched = sum(o["touched"] for o in outcomes)
    files = [log_path, save(touches_figure(outcomes, world.area, f"random policies ({config.mode}): "
                                           f"{touched} of {episodes} touched the tablet"), out / "touches.png")]
    if html:
        write_replay(world, thetas[:REPLAY_EPISODES], out / "replay.html")
        files.append(out / "replay.html")
    return RandomRunSummary(episodes, touched, seconds, files)
