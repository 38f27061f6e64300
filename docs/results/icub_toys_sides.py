"""What the icub-toys world allows a recogniser to learn from few views:
the recogniser of the learners (IcubToysLearnerConfig's) is shown each
toy on each of its six sides (SIDES) at a random place and turn, one round
after another, and after each round it is evaluated on the database, as
a run is.  Also, per toy, on how many distinct sides the database's
views rest (their up directions in the toy's frame, grouped within
outcomes.SIDE_CHANGE degrees), and which views the recogniser misses at
the end, by the side they rest on.

    python docs/results/icub_toys_sides.py [--rounds 3] [--seed 10] [--config FILE.json]
"""

import argparse
import dataclasses as dc
import json

import numpy as np

from drake_curio.experiments.icub_toys.evaluation import evaluation_set, load_poses
from drake_curio.experiments.icub_toys.learner import IcubToysLearnerConfig
from drake_curio.experiments.icub_toys.outcomes import SIDE_CHANGE, degrees_between, up_in_toy
from drake_curio.experiments.icub_toys.views import AREA, TOYS
from drake_curio.experiments.icub_toys.world import SIDES, IcubToysConfig, IcubToysWorld
from drake_curio.learning.recognition import Recognizer


def sides(ups: np.ndarray) -> np.ndarray:
    """Each up direction's group: the first earlier direction within SIDE_CHANGE degrees, else its own."""
    groups, centres = [], []
    for up in ups:
        found = [k for k, c in enumerate(centres) if degrees_between(up, c) < SIDE_CHANGE]
        if not found:
            centres.append(up)
            found = [len(centres) - 1]
        groups.append(found[0])
    return np.array(groups)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--seed", type=int, default=10)
    parser.add_argument("--config", default=None, help="a run's --config JSON: its world section is used")
    args = parser.parse_args()
    world_settings = json.load(open(args.config))["world"] if args.config else {}
    config = IcubToysConfig(**{**world_settings, "seed": args.seed})
    recognizer = Recognizer(IcubToysLearnerConfig().recognizer)
    database = evaluation_set(recognizer, config)
    world = IcubToysWorld(config)
    rng = np.random.default_rng(args.seed)
    (x0, x1), (y0, y1) = AREA
    print(f"world: {dc.asdict(config)}")
    print("| views learnt per toy | correct of 320 | " + " | ".join(f"f {t}" for t in TOYS) + " |")
    print("|---|---|" + "---|" * len(TOYS))
    for round_ in range(args.rounds):
        for side in range(len(SIDES)):
            for toy in TOYS:
                colour, depth = world.show(toy, (rng.uniform(x0, x1), rng.uniform(y0, y1), rng.uniform(-np.pi, np.pi),
                                                 side))
                recognizer.observe(colour, depth, toy)
            if side == 0 or side == len(SIDES) - 1:
                scores = database.evaluate(recognizer)
                print(f"| {round_ * len(SIDES) + side + 1} | {scores['correct']:.0f} | "
                      + " | ".join(f"{scores[f'f_{t}']:.2f}" for t in TOYS) + " |", flush=True)
    # the database's resting sides, and the views missed by side
    poses = load_poses()
    predicted = [None if e is None else recognizer.recognise(recognizer.bag(e, grow=False)).b_m1
                 for e in database.elements]
    ups = {toy: [] for toy in TOYS}
    shown = IcubToysWorld(dc.replace(config, seed=0))
    for toy in TOYS:
        for x, y, yaw, side in poses[toy][: config.database]:
            shown.present(toy, (x, y, yaw, int(side)))
            ups[toy].append(up_in_toy(shown.toy_state(toy)))
    print("\n| toy | distinct resting sides in the database | views per side | missed per side |")
    print("|---|---|---|---|")
    at = 0
    for toy in TOYS:
        groups = sides(np.array(ups[toy]))
        missed = [predicted[at + i] != toy for i in range(len(groups))]
        at += len(groups)
        counts = np.bincount(groups)
        lost = np.bincount(groups, weights=missed, minlength=len(counts)).astype(int)
        print(f"| {toy} | {len(counts)} | {', '.join(map(str, counts))} | {', '.join(map(str, lost))} |")


if __name__ == "__main__":
    main()
