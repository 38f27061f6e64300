"""Rates of the poppy-tablet world (targets: kinematic >= 1500 episodes/s,
dynamic >= 8 episodes/s, real-time factor >= 16, for 2 s movements at the
default 2 ms plant step), what bounds the dynamic mode (the plant alone,
driven by Drake's C++ TrajectorySource at the same step), and the fraction of
uniform random policies that touch the tablet (seed 001: 14 of 3000).

    python benchmarks/poppy_tablet.py [--random 3000]
"""

import argparse
import time

import numpy as np
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import TrajectorySource
from pydrake.trajectories import PiecewisePolynomial

from drake_curio.experiments.poppy_tablet.world import PoppyTablet, PoppyTabletConfig, build_learning_station
from drake_curio.learning.dmp import DmpConfig, rollout


def rate(world, thetas) -> float:
    start = time.perf_counter()
    for theta in thetas:
        world.execute(theta)
    return len(thetas) / (time.perf_counter() - start)


def plant_alone_seconds(world, theta) -> float:
    """The same 2 s movement through Drake's C++ TrajectorySource: what the
    plant itself costs, without any Python system."""
    station = build_learning_station(world.config.plant_step)
    p = world.space.to_parameters(theta)
    t, x, xdot = rollout(DmpConfig(), p, world.home, 2.0, 0.001)
    builder = DiagramBuilder()
    plant_station = builder.AddSystem(station.diagram)
    source = builder.AddSystem(TrajectorySource(PiecewisePolynomial.FirstOrderHold(t, np.hstack([x, xdot]).T)))
    builder.Connect(source.get_output_port(), plant_station.GetInputPort(f"{station.robot_name}.desired_state"))
    simulator = Simulator(builder.Build())
    simulator.Initialize()
    start = time.perf_counter()
    simulator.AdvanceTo(2.0)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--random", type=int, default=3000, help="uniform random policies for the touch fraction")
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    kinematic = PoppyTablet(PoppyTabletConfig(mode="kinematic"))
    dynamic = PoppyTablet(PoppyTabletConfig(mode="dynamic"))

    step = f"{1000 * dynamic.config.plant_step:g} ms"
    thetas = rng.uniform(size=(1000, 37))
    print(f"kinematic: {rate(kinematic, thetas):7.1f} episodes/s (uniform random theta, mean movement 1.4 s)")
    two_seconds = rng.uniform(size=(1000, 37))
    two_seconds[:, 0] = 1.0  # tau = 1 s: a 2 s movement
    print(f"kinematic: {rate(kinematic, two_seconds):7.1f} episodes/s for 2 s movements")
    dynamic_rate = rate(dynamic, two_seconds[:10])
    print(f"dynamic:   {dynamic_rate:7.2f} episodes/s for 2 s movements at a {step} plant step "
          f"(real-time factor {2.0 * dynamic_rate:.1f})")
    print(f"dynamic:   {rate(dynamic, thetas[:20]):7.2f} episodes/s (uniform random theta)")
    alone = plant_alone_seconds(dynamic, two_seconds[0])
    print(f"plant alone (C++ trajectory source, {step}): {alone:.3f} s per 2 s movement, "
          f"at most {1 / alone:.1f} episodes/s; Python systems add {1 / dynamic_rate - alone:.3f} s")

    for mode, world in (("kinematic", kinematic), ("dynamic", dynamic)):
        n = args.random if mode == "kinematic" else min(args.random, 300)
        policies = np.random.default_rng(1).uniform(size=(n, 37))
        touched = sum(world.execute(theta).touched for theta in policies)
        print(f"random policies touching the tablet ({mode}, tablet noise on): {touched} of {n} "
              f"({100 * touched / n:.1f}%; seed 001: 14 of 3000, 0.5%)")


if __name__ == "__main__":
    main()
