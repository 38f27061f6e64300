"""The poppy-tablet kinematic mode against the dynamic one, printed (this
machine): the same policies executed in the dynamic mode (the plant, PD
tracking, contact at 1 ms) and in the kinematic mode with the stylus held
where it met the surface (``surface="stop"``), held on it following the arm
(``"slide"``) or passing through it (``"pass"``), no noise.  Also the random-policy touch rate of each mode from the home pose.

The policies: ``--random`` uniform ones (most never touch), the uniform ones
among the first 20 000 that touch in either kinematic variant, and
perturbations of those (theta + N(0, 0.05), as goal-directed exploration
makes them) kept when a kinematic variant draws a line longer than 0.2, so
that long drawings, where the variants differ, are well represented.

For each kinematic variant against the dynamic mode: the share of policies
whose touch/no-touch agrees, and where both touch the distance between the
M_start and between the M_end points (metres) and the difference of l,
median and 90th percentile, for all and for the long drawings.

    python benchmarks/poppy_tablet_modes.py [--random 1000] [--touching 150] [--long 100]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from drake_curio.experiments.poppy_tablet.tablet import agreement
from drake_curio.experiments.poppy_tablet.world import PoppyTablet, PoppyTabletConfig

VARIANTS = ("stop", "slide", "pass")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--random", type=int, default=1000, help="uniform policies for the touch rates")
    parser.add_argument("--touching", type=int, default=150)
    parser.add_argument("--long", type=int, default=100)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    kinematic = {v: PoppyTablet(PoppyTabletConfig(mode="kinematic", noise=None, surface=v)) for v in VARIANTS}
    dynamic = PoppyTablet(PoppyTabletConfig(mode="dynamic", noise=None))

    uniform = rng.uniform(size=(args.random, 37))
    rates = {}
    for name, world in [*kinematic.items(), ("dynamic", dynamic)]:
        began = time.perf_counter()
        touched = sum(world.execute(theta).touched for theta in uniform)
        rates[name] = (touched, len(uniform) / (time.perf_counter() - began))
    print(f"random-policy touch rate from the home pose ({args.random} uniform policies; seed 001: 14 of 3000 = 0.47 %)")
    for name, (touched, rate) in rates.items():
        print(f"  {name:16s} {touched:5d} touched = {100 * touched / args.random:5.2f} %   {rate:7.1f} episodes/s")

    touching = []
    while len(touching) < args.touching:
        theta = rng.uniform(size=37)
        if any(world.execute(theta).touched for world in kinematic.values()):
            touching.append(theta)
    long = []
    while len(long) < args.long:
        theta = np.clip(touching[rng.integers(len(touching))] + rng.normal(0, 0.05, size=37), 0, 1)
        if max(world.execute(theta).length for world in kinematic.values()) > 0.2:
            long.append(theta)
    policies = [("uniform", t) for t in uniform[:200]] + [("touching", t) for t in touching] + [("long", t) for t in long]

    outcomes = {name: [world.execute(t) for _, t in policies] for name, world in [*kinematic.items(), ("dynamic", dynamic)]}
    kinds = np.array([kind for kind, _ in policies])
    print(f"\n{len(policies)} policies ({min(200, args.random)} uniform, {args.touching} touching, {args.long} long), "
          f"kinematic variant "
          f"against the dynamic mode")
    print(f"{'variant':8s} {'set':9s} {'touch agree':>12s} {'both touch':>10s} "
          f"{'M_start m (median/p90)':>24s} {'M_end m (median/p90)':>22s} {'|dl| (median/p90)':>18s}")

    def cell(values):
        return f"{np.median(values):.4f}/{np.percentile(values, 90):.4f}" if len(values) else "-"

    for variant in VARIANTS:
        for subset in ("all", "long"):
            mask = np.ones(len(policies), bool) if subset == "all" else kinds == "long"
            found = agreement([o for o, m in zip(outcomes[variant], mask) if m],
                              [o for o, m in zip(outcomes["dynamic"], mask) if m], dynamic.area)
            print(f"{variant:8s} {subset:9s} {100 * found.touch:11.1f}% {found.both:10d} {cell(found.start):>24s} "
                  f"{cell(found.end):>22s} {cell(found.length):>18s}")

if __name__ == "__main__":
    main()
