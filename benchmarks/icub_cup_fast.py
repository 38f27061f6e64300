"""The icub-cup world's fast mode against its dynamic mode, printed: the
same random action sequences acted in both (the plant at 10 ms instead of
2 ms steps, the same contact, controller, experimenter and grasp), and per
sequence the events each mode counts -- falls of the cup (toppled or
displaced or off the table, the experimenter's criterion), topples
(tilted past 45 degrees from standing), grasps, drops,
restorations -- the share of steps at which both agree on the cup being
down, on the grasp and on the hand's node, and how far apart their images
are (mean absolute grey difference, against the mean change of the
dynamic mode's image from one step to the next); then each mode's rate in
action steps per second including the render of both eyes (target for
the fast mode: >= 25).  ``--reference`` adds the dynamic mode at 1 ms
against 2 ms: how much the faithful simulation itself depends on its
step.

    python benchmarks/icub_cup_fast.py [--sequences 3] [--steps 300] [--reference]
"""

import argparse
import dataclasses as dc
import time

import numpy as np

from drake_curio.experiments.icub_cup.environment import IcubCupEnvironment
from drake_curio.experiments.icub_cup.systems import ACTIONS
from drake_curio.experiments.icub_cup.world import IcubCupConfig


def act(config: IcubCupConfig, actions) -> dict:
    """Act ``actions`` from the start; what each step leaves."""
    environment = IcubCupEnvironment(config)
    world, experimenter = environment.world, environment.world.experimenter
    down, grasped, nodes, images = [], [], [], []
    began = time.perf_counter()
    for action in actions:
        environment.act([action])
        X_WC = world.cup_pose()
        down.append(experimenter.cup_down(X_WC))
        grasped.append(world.grasped())
        nodes.append(environment.node())
        images.append(environment.sense()[2:].astype(np.float32))
    rate = len(actions) / (time.perf_counter() - began)
    restorations = experimenter.restorations(experimenter.GetMyContextFromRoot(environment.context))
    down = np.array(down)
    return {"down": down, "grasped": np.array(grasped), "nodes": nodes, "images": np.array(images), "rate": rate,
            "falls": int(np.sum(np.diff(np.r_[False, down].astype(int)) > 0)),
            "topples": environment.counts["topples"], "grasps": environment.counts["grasps"],
            "drops": environment.counts["drops"], "restorations": restorations}


def compare(label: str, faithful: IcubCupConfig, fast: IcubCupConfig, sequences: int, steps: int) -> None:
    print(f"\n{label}")
    print(f"{'seq':>3s} | {'falls':>9s} {'topples':>9s} {'grasps':>9s} {'drops':>9s} {'restored':>9s} | "
          f"{'same down':>9s} {'same grasp':>10s} {'same node':>9s} | {'image diff':>10s} {'step change':>11s}")
    rates = {"faithful": [], "fast": []}
    for k in range(sequences):
        actions = np.random.default_rng((k, 11)).integers(len(ACTIONS), size=steps)
        a, b = act(dc.replace(faithful, seed=k), actions), act(dc.replace(fast, seed=k), actions)
        rates["faithful"].append(a["rate"])
        rates["fast"].append(b["rate"])
        pair = " ".join(f"{a[key]:>4d}/{b[key]:<4d}"
                        for key in ("falls", "topples", "grasps", "drops", "restorations"))
        same = [np.mean(a["down"] == b["down"]), np.mean(a["grasped"] == b["grasped"]),
                np.mean([x == y for x, y in zip(a["nodes"], b["nodes"])])]
        difference = float(np.mean(np.abs(a["images"] - b["images"])))
        change = float(np.mean(np.abs(np.diff(a["images"], axis=0))))
        print(f"{k:3d} | {pair} | {same[0]:9.1%} {same[1]:10.1%} {same[2]:9.1%} | {difference:10.4f} {change:11.4f}")
    print(f"rates, action steps per second with both eyes rendered: {np.mean(rates['faithful']):.1f} and "
          f"{np.mean(rates['fast']):.1f} ({np.mean(rates['fast']) / np.mean(rates['faithful']):.1f} times)")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--sequences", type=int, default=3)
    parser.add_argument("--steps", type=int, default=300)
    parser.add_argument("--reference", action="store_true", help="also the dynamic mode at 1 ms against 2 ms")
    args = parser.parse_args()
    dynamic = IcubCupConfig()
    print(f"{args.sequences} random action sequences of {args.steps} steps, eyes {dynamic.eye_size} x 2; "
          f"each pair: dynamic / other")
    compare(f"fast ({IcubCupConfig(mode='fast').time_step * 1000:g} ms) against dynamic "
            f"({dynamic.time_step * 1000:g} ms)", dynamic, IcubCupConfig(mode="fast"), args.sequences, args.steps)
    if args.reference:
        compare("dynamic at 2 ms against dynamic at 1 ms", IcubCupConfig(plant_step=0.001), dynamic,
                args.sequences, args.steps)


if __name__ == "__main__":
    main()
