"""Seed 000's strategies in the simulated icub-toys world, printed: for each
of push, take-lift-drop and ask, the real-time factor of one episode (the
world's simulated seconds over the wall-clock seconds of its trials), and
where a trial's time goes: planning (one InverseKinematics problem per
waypoint), simulating (contact, the grasp constraint, settling), rendering
the overhead RGB-D view, and recognising it.  Then how often each strategy
could act (the arm reached its waypoints), held the toy (take-lift-drop)
and left it out of reach.

    python benchmarks/toy_manipulation.py [--episodes 6] [--trials 2]
"""

import argparse
import time
from collections import Counter, defaultdict

import numpy as np

from drake_curio.experiments.icub_toys.views import AREA, AREA_IN_IMAGE, TOYS
from drake_curio.experiments.icub_toys.world import IcubToysConfig, IcubToysWorld
from drake_curio.learning.recognition import Recognizer, RecognizerConfig


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--episodes", type=int, default=6, help="episodes per strategy")
    parser.add_argument("--trials", type=int, default=2, help="trials per episode")
    args = parser.parse_args()
    world = IcubToysWorld(IcubToysConfig(seed=11))
    recognizer = Recognizer(RecognizerConfig(area=AREA_IN_IMAGE))
    rng = np.random.default_rng(0)
    (x0, x1), (y0, y1) = AREA
    times, outcomes, rtf = defaultdict(Counter), defaultdict(Counter), defaultdict(list)
    plan, images = world.planner._motion, world.images

    def timed(name, function):
        def wrapped(*a, **k):
            began = time.perf_counter()
            try:
                return function(*a, **k)
            finally:
                times[strategy][name] += time.perf_counter() - began
        return wrapped

    world.planner._motion, world.images = timed("planning (IK)", plan), timed("rendering", images)
    for episode in range(args.episodes):
        for strategy in ("push", "take-lift-drop", "ask"):
            toy = TOYS[episode % len(TOYS)]
            began, simulated = time.perf_counter(), world.context.get_time()
            for _ in range(args.trials):
                theta = [rng.uniform(x0, x1), rng.uniform(y0, y1), rng.uniform()]
                trial = world.perform(strategy, toy, theta)
                t = time.perf_counter()
                recognizer.observe(trial.colour, trial.depth, toy)
                times[strategy]["recognising"] += time.perf_counter() - t
                outcomes[strategy].update(acted=trial.moved, held=trial.held, lost=trial.lost, trials=1)
            wall = time.perf_counter() - began
            times[strategy]["total"] += wall
            rtf[strategy].append((world.context.get_time() - simulated) / wall)
    print(f"{args.episodes} episodes of {args.trials} trials per strategy (the toys in turn)")
    for strategy, parts in times.items():
        total = parts.pop("total")
        simulating = total - sum(parts.values())
        shares = {**parts, "simulating": simulating}
        values = np.array(rtf[strategy])
        print(f"{strategy:15s} real-time factor per episode {np.median(values):.2f} "
              f"(min {values.min():.2f}, max {values.max():.2f}); {total / (args.episodes * args.trials):.2f} s per trial")
        for name, seconds in sorted(shares.items(), key=lambda kv: -kv[1]):
            print(f"    {name:16s} {100 * seconds / total:5.1f} %")
        o = outcomes[strategy]
        print(f"    acted in {o['acted']} of {o['trials']} trials, held {o['held']}, toy left out of reach {o['lost']}")


if __name__ == "__main__":
    main()
