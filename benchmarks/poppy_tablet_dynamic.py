"""The poppy-tablet dynamic mode: rate and convergence in the plant step,
printed (this machine).

Rate: episodes per second and real-time factor on ``--rate-policies``
uniform policies with tau at its maximum (2 s movements, the longest), for
plant steps of 0.5, 1 and 2 ms.

Convergence: the 24 teacher taps and ``--perturbed`` perturbations of them
(theta + N(0, 0.05): strokes and drawings, not only taps) executed with each
plant step; against the 0.5 ms plant: the share of policies whose
touch/no-touch agrees, and where both touch the distance between the M_start
and between the M_end points (metres) and the difference of l, median and
maximum.  No tablet noise.

    python benchmarks/poppy_tablet_dynamic.py [--rate-policies 20] [--perturbed 40]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from drake_curio.experiments.poppy_tablet.experiment import load_teacher
from drake_curio.experiments.poppy_tablet.tablet import agreement
from drake_curio.experiments.poppy_tablet.world import PoppyTablet, PoppyTabletConfig

STEPS = (0.0005, 0.001, 0.002)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rate-policies", type=int, default=20)
    parser.add_argument("--perturbed", type=int, default=40)
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    longest = rng.uniform(size=(args.rate_policies, 37))
    longest[:, 0] = 1.0  # tau = tau_max: 2 s movements
    demos = [d.theta for d in load_teacher().demonstrations]
    perturbed = [np.clip(demos[rng.integers(len(demos))] + rng.normal(0, 0.05, size=37), 0, 1)
                 for _ in range(args.perturbed)]
    policies = demos + perturbed
    outcomes = {}
    print(f"{'plant step':>10s} {'episodes/s (2 s movements)':>27s} {'real-time factor':>17s}")
    for step in STEPS:
        world = PoppyTablet(PoppyTabletConfig(mode="dynamic", noise=None, plant_step=step))
        began = time.perf_counter()
        for theta in longest:
            world.execute(theta)
        seconds = time.perf_counter() - began
        print(f"{1000 * step:8.1f} ms {len(longest) / seconds:27.2f} {2.0 * len(longest) / seconds:17.1f}")
        outcomes[step] = [world.execute(theta) for theta in policies]
    print(f"\nagainst the 0.5 ms plant, {len(policies)} policies ({len(demos)} taps, {len(perturbed)} perturbed)")
    print(f"{'plant step':>10s} {'touch agree':>12s} {'both touch':>10s} {'M_start m (median/max)':>24s} "
          f"{'M_end m (median/max)':>22s} {'|dl| (median/max)':>18s}")

    def cell(values):
        return f"{np.median(values):.4f}/{values.max():.4f}" if len(values) else "-"

    for step in STEPS[1:]:
        found = agreement(outcomes[step], outcomes[STEPS[0]], world.area)
        print(f"{1000 * step:8.1f} ms {100 * found.touch:11.1f}% {found.both:10d} {cell(found.start):>24s} "
              f"{cell(found.end):>22s} {cell(found.length):>18s}")


if __name__ == "__main__":
    main()
