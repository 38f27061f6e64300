"""The two ways to run a learner on the dynamic poppy-tablet world, as rates:

* the environment loop (what ``drake-curio run --mode dynamic`` does): Python
  calls ``learner.choose``, ``PoppyTablet.execute`` (the Diagram simulated
  from a reset Context), ``learner.absorb``;
* the in-simulator loop (``build_curious_poppy``): the CuriosityController's
  periodic event does choose/absorb inside one Simulator; each period adds
  SETTLE seconds for the arm to return home and lasts the longest movement
  (2 tau_max), whatever the episode's tau.

    python benchmarks/curious_loop.py [--episodes 30]
"""

import argparse
import time

from pydrake.systems.analysis import Simulator

from drake_curio.experiments.poppy_tablet.world import PoppyTablet, PoppyTabletConfig, build_curious_poppy
from drake_curio.learning.sgim import Learner, LearnerConfig
from drake_curio.experiments.poppy_tablet.tablet import TASK_SPACES
from drake_curio.experiments.poppy_tablet.experiment import load_teacher


def learner() -> Learner:
    return Learner(LearnerConfig(algorithm="sgim-actscl"), 37, TASK_SPACES, load_teacher(), seed=0)


def environment_loop(episodes: int) -> tuple[float, float]:
    """(episodes/s, simulated seconds per episode)."""
    world, agent = PoppyTablet(PoppyTabletConfig(mode="dynamic")), learner()
    simulated = 0.0
    start = time.perf_counter()
    for _ in range(episodes):
        decision = agent.choose()
        simulated += world.episode_duration(decision.theta)
        outcome = world.execute(decision.theta)
        agent.absorb(decision, {space: outcome.task(space) for space in TASK_SPACES})
    return episodes / (time.perf_counter() - start), simulated / episodes


def simulator_loop(episodes: int) -> tuple[float, float]:
    diagram, controller, _ = build_curious_poppy(learner(), PoppyTabletConfig(mode="dynamic"))
    simulator = Simulator(diagram)
    simulator.Initialize()
    start = time.perf_counter()
    simulator.AdvanceTo(episodes * controller.period + 1e-3)
    return episodes / (time.perf_counter() - start), controller.period


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--episodes", type=int, default=30)
    args = parser.parse_args()
    for name, loop in (("environment loop", environment_loop), ("in-simulator loop", simulator_loop)):
        per_second, simulated = loop(args.episodes)
        print(f"{name:18s} {per_second:5.2f} episodes/s  ({simulated:.2f} simulated s per episode, "
              f"real-time factor {per_second * simulated:.1f})")


if __name__ == "__main__":
    main()
