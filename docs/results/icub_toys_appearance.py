"""The difficulty of the icub-toys recognition task per camera appearance
(drake_curio.experiments.icub_toys.appearance), from finished runs: one
row per run, its appearance settings, the views of the database
recognised (of 320) after 20, 50, 100 and 150 trials, and the f-measure
per toy at the end.  The issue's target for Random with the unbiased
teacher: about 75-80 % (240-256 of 320) after 150 trials (the source's
Random: 50 of 64).

    python docs/results/icub_toys_appearance.py RUN_DIR [RUN_DIR ...]
"""

import argparse
from pathlib import Path

import numpy as np

from drake_curio.experiments.icub_toys.views import TOYS
from drake_curio.runner.learning_run import read_finished_run

SETTINGS = ("toys", "plant_step", "lightings", "gain", "view_shift", "view_turn", "blur", "rgb_noise", "depth_noise")
AT = (20, 50, 100, 150)


def row(directory: Path) -> list[str]:
    run = read_finished_run(directory)
    world, evaluation = run.config["world"], run.evaluation
    episodes = evaluation["episode"]
    cells = [directory.name, run.config["learner"]["algorithm"], world["teacher"], str(world["seed"])]
    cells += [str(world.get(k, "-")) for k in SETTINGS]
    for n in AT:
        found = np.flatnonzero(episodes == n)
        cells.append(f"{evaluation['correct'][found[0]]:.0f}" if len(found) else "-")
    cells += [f"{evaluation[f'f_{toy}'][-1]:.2f}" for toy in TOYS]
    return cells


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("runs", nargs="+", type=Path)
    args = parser.parse_args()
    keys = ["run", "algorithm", "teacher", "seed", *SETTINGS, *(f"after {n}" for n in AT), *(f"f {t}" for t in TOYS)]
    print("| " + " | ".join(keys) + " |")
    print("|" + "---|" * len(keys))
    for directory in args.runs:
        print("| " + " | ".join(row(directory)) + " |")


if __name__ == "__main__":
    main()
