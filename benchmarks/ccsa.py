"""The CCSA agent's cost per action step (act + observe, Curious Dr.
MISFA's iteration and the LSPI solves amortised), printed, on the grid
world of tests/learning/test_ccsa.py with observations of the iCub's size
(2 x 75 x 100 values): before and after its first abstraction is frozen,
at the step counts reached.  Target: under 5 ms at 10 000 steps.

Then the whole loop on the iCub-cup world (``--world`` steps, full-size
eyes): the runner's path (IcubCupEnvironment: the action's simulation and
world events, the render, the agent) with the share of each, and the same
agent inside the world's Diagram (run_closed_loop), whose StepwiseController
Drake copies at every event.  Target: >= 5 action steps per second.

    python benchmarks/ccsa.py [--steps 10000] [--world 300]
"""

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "learning"))
from test_options import MOVES, SIZE, CupGrid  # noqa: E402

from drake_curio.learning.abstraction import ModuleFactory  # noqa: E402
from drake_curio.learning.ccsa import CcsaAgent, CcsaConfig  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--steps", type=int, default=10_000)
    parser.add_argument("--world", type=int, default=300)
    args = parser.parse_args()
    agent_alone(args.steps)
    if args.world:
        whole_loop(args.world)


def agent_alone(steps: int) -> None:
    rng = np.random.default_rng(0)
    A, B = rng.uniform(size=15_000), rng.uniform(size=15_000)
    world = CupGrid(0)
    agent = CcsaAgent(SIZE * SIZE, len(MOVES), ModuleFactory(SIZE * SIZE, dtype="float32"), CcsaConfig())
    noise = 0.01 * rng.normal(size=(64, 15_000))
    x = (B if world.toppled else A) + noise[0]
    spent, marks = 0.0, {}
    for k in range(1, steps + 1):
        s = world.node
        began = time.perf_counter()
        a = agent.act(s, x)
        spent += time.perf_counter() - began
        world.act(a)
        x_next = (B if world.toppled else A) + noise[k % 64]
        began = time.perf_counter()
        agent.observe(s, x, a, world.node, x_next)
        spent += time.perf_counter() - began
        x = x_next
        if k in (1000, 2000, 5000, 10_000):
            marks[k] = (1000 * spent / k, len(agent.misfa.frozen), len(agent.options))
    print("ms per action step (mean up to the step), frozen modules, options")
    for k, (ms, frozen, options) in marks.items():
        print(f"  {k:6d} steps: {ms:6.2f} ms   {frozen} frozen   {options} options")


def whole_loop(steps: int) -> None:
    from drake_curio.experiments import get
    from drake_curio.experiments.icub_cup.environment import IcubCupEnvironment
    from drake_curio.experiments.icub_cup.experiment import CcsaLearnerConfig
    from drake_curio.experiments.icub_cup.world import (IcubCupConfig, build_icub_cup, experimenter_event,
                                                        grasp_event, run_closed_loop)

    config, experiment = IcubCupConfig(), get("icub-cup")
    environment = IcubCupEnvironment(config)
    agent = experiment.make_learner(config, CcsaLearnerConfig(), seed=0)
    spent = dict.fromkeys(("simulate the action + world events", "render + grey observation", "agent act + observe"),
                          0.0)
    names = list(spent)
    s = environment.sense()
    began = time.perf_counter()
    for _ in range(steps):
        t0 = time.perf_counter()
        m, predicted = agent.act(s)
        t1 = time.perf_counter()
        environment.act(m)
        t2 = time.perf_counter()
        s_next = environment.sense()
        t3 = time.perf_counter()
        agent.observe(s, m, predicted, s_next)
        t4 = time.perf_counter()
        spent[names[0]] += t2 - t1
        spent[names[1]] += t3 - t2
        spent[names[2]] += (t1 - t0) + (t4 - t3)
        s = s_next
    seconds = time.perf_counter() - began
    print(f"the whole loop, the runner's path: {steps / seconds:.2f} action steps/s over {steps} steps "
          f"({len(agent.agent.misfa.history)} Curious Dr. MISFA iterations)")
    for name, value in spent.items():
        print(f"  {name:36s} {1000 * value / steps:7.1f} ms/step  {100 * value / seconds:5.1f} %")
    world = build_icub_cup(config, agent=experiment.make_learner(config, CcsaLearnerConfig(), seed=0))
    events = [grasp_event(world), experimenter_event(world)]
    run_closed_loop(world, 1, events)
    began = time.perf_counter()
    run_closed_loop(world, steps, events)
    seconds = time.perf_counter() - began
    print(f"the whole loop, the agent inside the Diagram: {steps / seconds:.2f} action steps/s")


if __name__ == "__main__":
    main()
