"""What a random walk over the six actions does in the icub-cup world,
printed per seed: the cup's falls and topples, grasp attempts and grasps,
drops, placements at the target nodes and the step of the first, and the
mean length of the phases with the cup up and down -- the rates the
source's footnote 8 speaks of ("the probability of a successful trial is
low") and the time structure "cup down" needs to be a slow cause
(drake_curio.experiments.icub_cup.analysis counts the events).

    python docs/results/icub_cup_random_walk.py [--steps 5000] [--seeds 0,1,2] [--mode fast] [--former]
"""

import argparse

import numpy as np

from drake_curio.experiments.icub_cup.analysis import phase_lengths, world_events
from drake_curio.experiments.icub_cup.environment import IcubCupEnvironment
from drake_curio.experiments.icub_cup.systems import ACTIONS
from drake_curio.experiments.icub_cup.world import IcubCupConfig


def walk(config: IcubCupConfig, steps: int) -> list[dict]:
    environment = IcubCupEnvironment(config)
    world = environment.world
    rng = np.random.default_rng((config.seed, 7))
    records = []
    for _ in range(steps):
        action = int(rng.integers(len(ACTIONS)))
        environment.act([action])
        records.append({"action": ACTIONS[action], "tilt": world.cup_tilt(), "node": list(environment.node()),
                        "down": world.experimenter.cup_down(world.cup_pose()), "grasped": world.grasped(),
                        "reward": environment.reward})
    return records


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--steps", type=int, default=5000)
    parser.add_argument("--seeds", default="0,1,2")
    parser.add_argument("--mode", default="fast")
    parser.add_argument("--former", action="store_true", help="the former world (IcubCupConfig.former)")
    args = parser.parse_args()
    make = IcubCupConfig.former if args.former else IcubCupConfig
    print(f"{'former' if args.former else 'this'} world, {args.mode} mode, random walk of {args.steps} steps")
    keys = ("falls", "topples", "grasp attempts", "grasps", "drops", "placed", "first external reward")
    print("seed | " + " | ".join(keys) + " | mean phase up / down (steps)")
    for seed in (int(s) for s in args.seeds.split(",")):
        records = walk(make(seed=seed, mode=args.mode), args.steps)
        counts = world_events(records)
        up, down = phase_lengths(np.array([r["down"] for r in records]))
        cells = ["-" if counts[k] is None else str(counts[k]) for k in keys]
        print(f"{seed:4d} | " + " | ".join(cells) + f" | {up:.0f} / {down:.0f}")


if __name__ == "__main__":
    main()
