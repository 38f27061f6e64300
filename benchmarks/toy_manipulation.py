"""Seed 000's strategies in the simulated icub-toys world, printed per
plant time step: for each of push, take-lift-drop and ask, the real-time
factor of one episode (the world's simulated seconds over the wall-clock
seconds of its trials), and where a trial's time goes: planning (one
InverseKinematics problem per waypoint), simulating (contact, the grasp
constraint, settling), rendering the overhead RGB-D view, and recognising
it.  Then, the steps side by side on the same inputs (the caregiver's
draws and the policies), what the trials did to their toys: how often
each strategy could act, held the toy, left it on another side, left it
out of reach, and how far it moved it (``outcomes.outcome_shares``).  A
coarser step is validated when these agree within their spread.

    python benchmarks/toy_manipulation.py [--episodes 6] [--trials 3] [--steps 0.002,0.005] [--toys textured]
"""

import argparse
import time
from collections import Counter, defaultdict

import numpy as np

from drake_curio.experiments.icub_toys.outcomes import outcome_shares
from drake_curio.experiments.icub_toys.views import AREA, AREA_IN_IMAGE, TOYS
from drake_curio.experiments.icub_toys.world import IcubToysConfig, IcubToysWorld
from drake_curio.learning.recognition import Recognizer, RecognizerConfig

STRATEGIES = ("push", "take-lift-drop", "ask")


def measure(config: IcubToysConfig, episodes: int, trials: int):
    """(time per part per strategy, real-time factors per strategy, the trials as log records)."""
    world = IcubToysWorld(config)
    recognizer = Recognizer(RecognizerConfig(area=AREA_IN_IMAGE))
    rng = np.random.default_rng(0)
    (x0, x1), (y0, y1) = AREA
    times, rtf, records = defaultdict(Counter), defaultdict(list), []
    plan, images = world.planner._motion, world.images
    strategy = None

    def timed(name, function):
        def wrapped(*a, **k):
            began = time.perf_counter()
            try:
                return function(*a, **k)
            finally:
                times[strategy][name] += time.perf_counter() - began
        return wrapped

    world.planner._motion, world.images = timed("planning (IK)", plan), timed("rendering", images)
    for episode in range(episodes):
        for strategy in STRATEGIES:
            toy = TOYS[episode % len(TOYS)]
            began, simulated = time.perf_counter(), world.context.get_time()
            for _ in range(trials):
                theta = [rng.uniform(x0, x1), rng.uniform(y0, y1), rng.uniform()]
                trial = world.perform(strategy, toy, theta)
                t = time.perf_counter()
                recognizer.observe(trial.colour, trial.depth, toy)
                times[strategy]["recognising"] += time.perf_counter() - t
                records.append({"strategy": strategy, "outcome": {
                    "toy": toy, "moved": trial.moved, "held": trial.held, "switched": trial.switched,
                    "lost": trial.lost, "pose": trial.pose}})
            wall = time.perf_counter() - began
            times[strategy]["total"] += wall
            rtf[strategy].append((world.context.get_time() - simulated) / wall)
    return times, rtf, records


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--episodes", type=int, default=6, help="episodes per strategy")
    parser.add_argument("--trials", type=int, default=3, help="trials per episode")
    parser.add_argument("--steps", default="0.002,0.005", help="plant time steps to compare (s, comma-separated)")
    parser.add_argument("--toys", default="textured")
    parser.add_argument("--rest-speed", type=float, default=0.01)
    args = parser.parse_args()
    steps = [float(s) for s in args.steps.split(",")]
    outcomes, by_toy = {}, {}
    print(f"{args.episodes} episodes of {args.trials} trials per strategy (the toys in turn), {args.toys} toys, "
          f"rest speed {args.rest_speed} m/s")
    for step in steps:
        config = IcubToysConfig(seed=11, toys=args.toys, rest_speed=args.rest_speed, plant_step=step)
        times, rtf, records = measure(config, args.episodes, args.trials)
        print(f"\nplant step {step} s")
        for strategy, parts in times.items():
            total = parts.pop("total")
            shares = {**parts, "simulating": total - sum(parts.values())}
            values = np.array(rtf[strategy])
            print(f"{strategy:15s} real-time factor per episode {np.median(values):.2f} (min {values.min():.2f}, "
                  f"max {values.max():.2f}); {total / (args.episodes * args.trials):.2f} s per trial")
            for name, seconds in sorted(shares.items(), key=lambda kv: -kv[1]):
                print(f"    {name:16s} {100 * seconds / total:5.1f} %")
        acted = {s: [r for r in records if r["strategy"] == s] for s in STRATEGIES}
        by_toy[step] = {(s, t): outcome_shares([r for r in records if r["outcome"]["toy"] == t], s)
                        for s in STRATEGIES[:2] for t in TOYS}
        outcomes[step] = {s: {**outcome_shares(records, s),
                              "acted": np.mean([r["outcome"]["moved"] for r in acted[s]]),
                              "held": np.mean([r["outcome"]["held"] for r in acted[s]])} for s in STRATEGIES[:2]}
    print("\nwhat the trials did, per plant step (trials with a before: the same toy, not lost, not switched)")
    print("| strategy | measure | " + " | ".join(f"{s} s" for s in steps) + " |")
    print("|---|---|" + "---|" * len(steps))
    for strategy in STRATEGIES[:2]:
        for key, form in (("acted", "{:.2f}"), ("held", "{:.2f}"), ("trials", "{:.0f}"), ("side_changed", "{:.2f}"),
                          ("lost", "{:.2f}"), ("distance", "{:.3f}")):
            print(f"| {strategy} | {key} | " + " | ".join(form.format(outcomes[s][strategy][key]) for s in steps)
                  + " |")

    print("\nthe share of trials that left the toy on another side, per toy (trials)")
    print("| strategy | " + " | ".join(f"{t}, {s} s" for t in TOYS for s in steps) + " |")
    print("|---|" + "---|" * (len(TOYS) * len(steps)))
    for strategy in STRATEGIES[:2]:
        cells = [by_toy[s][strategy, t] for t in TOYS for s in steps]
        print(f"| {strategy} | " + " | ".join(f"{c['side_changed']:.2f} ({c['trials']})" for c in cells) + " |")


if __name__ == "__main__":
    main()
