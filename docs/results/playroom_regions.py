"""The regions of IAC agents at the end of playroom-toy runs, read from each
run's final checkpoint: per band of the whistle, how many regions lie
wholly inside it (and how many lie across bands), how many of those have a learning progress L below,
at, or above zero, and their mean expected error <e>; and the band of the
region of highest L (where the agent goes when it does not explore).

    python docs/results/playroom_regions.py RUN_DIR [RUN_DIR ...]
"""

import argparse
import json
from pathlib import Path

import numpy as np

from drake_curio.experiments import get
from drake_curio.learning.iac import IacConfig, expected_error
from drake_curio.runner.checkpoint import CHECKPOINT_FILE, fingerprint, read_checkpoint
from drake_curio.runner.config import from_mapping
from drake_curio.runner.learning_run import RUN_KEYS

F = 3
"""SM's coordinate of the whistle (S = (d), M = (dx, dy, f))."""


def agent_of(directory: Path):
    config = json.loads((directory / "config.json").read_text())
    experiment = get(config["experiment"])
    world = from_mapping(experiment.config_type, config["world"], "world")
    learner = from_mapping(IacConfig, config["learner"], "learner")
    meta, arrays = read_checkpoint(directory / CHECKPOINT_FILE, fingerprint({k: config[k] for k in RUN_KEYS}))
    agent = experiment.make_learner(world, learner, seed=0)
    agent.restore(meta["learner"], arrays)
    return world, agent


def summary(directory: Path) -> dict:
    world, agent = agent_of(directory)
    edges = np.r_[0.0, world.band_edges, 1.0]
    row = {"run": directory.name}
    best, best_band = -np.inf, "across bands"
    groups = {b: [] for b in (*world.behaviours, "across bands")}
    for region in agent.tree.leaves():
        band = [k for k in range(len(world.behaviours))
                if region.lower[F] >= edges[k] - 1e-12 and region.upper[F] <= edges[k + 1] + 1e-12]
        groups[world.behaviours[band[0]] if band else "across bands"].append(region)
        if agent.progress(region) > best:
            best, best_band = agent.progress(region), world.behaviours[band[0]] if band else "across bands"
    for behaviour, inside in groups.items():
        progress = np.array([agent.progress(r) for r in inside])
        row[f"{behaviour}: regions"] = len(inside)
        row[f"{behaviour}: L<0 / =0 / >0"] = (f"{int(np.sum(progress < 0))} / {int(np.sum(progress == 0))} / "
                                             f"{int(np.sum(progress > 0))}")
        row[f"{behaviour}: <e>"] = float(np.mean([expected_error(r.errors, agent.config.theta) for r in inside])) \
            if inside else float("nan")
    row["highest L in"] = best_band
    row["highest L"] = float(best)
    return row


def main() -> None:
    from playroom_runs import table

    parser = argparse.ArgumentParser()
    parser.add_argument("runs", nargs="+", type=Path)
    args = parser.parse_args()
    print(table([summary(d) for d in sorted(args.runs)]))


if __name__ == "__main__":
    main()
