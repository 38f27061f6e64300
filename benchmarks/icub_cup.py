"""Rates of the iCub-cup world, printed (targets: both eye images at >= 20
frames per second headless; a roadmap action step -- the move, the render,
IncSFA and ROC -- at >= 5 steps per second), what an action step spends its
time on, and what the SlowFeatureSystem's abstract state costs to copy
(Drake copies it before every unrestricted update).

    python benchmarks/icub_cup.py [--steps 40]
"""

import argparse
import copy
import time

import numpy as np

from drake_curio.experiments.icub_cup.perception import perception_module
from drake_curio.experiments.icub_cup.roadmap import load_roadmap
from drake_curio.experiments.icub_cup.world import IcubCupConfig, build_icub_cup, experimenter_event, grasp_event, step


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--steps", type=int, default=40)
    args = parser.parse_args()
    config = IcubCupConfig()
    spec = load_roadmap().spec
    rows, columns = config.eye_size
    print(f"eyes rendered at {columns * config.block} x {rows * config.block}, observed at {columns} x {rows} each; "
          f"plant step {1000 * config.plant_step:g} ms, {config.action_period} s per action")

    # Rendering alone: the observation evaluated after each plant step of a held pose.
    world = build_icub_cup(config)
    events = [grasp_event(world), experimenter_event(world)]
    step(world, "Hand-open", events)
    context = world.simulator.get_mutable_context()
    observation = world.diagram.GetOutputPort("observation")
    began = time.perf_counter()
    frames = 60
    for _ in range(frames):
        world.simulator.AdvanceTo(context.get_time() + config.plant_step)
        observation.Eval(context)
    render = (time.perf_counter() - began) / frames
    world.simulator.AdvanceTo(context.get_time() + config.plant_step)
    began = time.perf_counter()
    for _ in range(frames):
        world.simulator.AdvanceTo(context.get_time() + config.plant_step)
    plant_step = (time.perf_counter() - began) / frames
    render -= plant_step
    print(f"both eyes: {1 / render:6.1f} frames/s ({1000 * render:.1f} ms a pair, plant steps excluded)")

    # Action steps without perception, then with it.
    rng = np.random.default_rng(0)
    actions = rng.integers(6, size=args.steps)
    began = time.perf_counter()
    for action in actions:
        step(world, int(action), events)
    move = (time.perf_counter() - began) / args.steps
    perception = perception_module(config, spec.columns * spec.rows)
    world = build_icub_cup(config, perception)
    events = [grasp_event(world), experimenter_event(world)]
    for action in actions[:25]:  # past IncSFA's first samples
        step(world, int(action), events)
    began = time.perf_counter()
    for action in actions:
        step(world, int(action), events)
    full = (time.perf_counter() - began) / args.steps
    module = perception.module(perception.GetMyContextFromRoot(world.simulator.get_context()))
    x = module.last_observation
    began = time.perf_counter()
    for k in range(50):
        module.sfa.partial_fit(x[None] + 1e-3 * k)
    sfa = (time.perf_counter() - began) / 50
    began = time.perf_counter()
    for _ in range(20):
        copy.deepcopy(module)
    copied = (time.perf_counter() - began) / 20
    plant_steps = config.action_period / config.plant_step
    print(f"action step, move only: {1 / move:6.2f} steps/s ({1000 * move:.0f} ms: {plant_steps:.0f} "
          f"plant steps of {1000 * plant_step:.2f} ms)")
    print(f"action step with perception: {1 / full:6.2f} steps/s ({1000 * full:.0f} ms)")
    print(f"  of which: render {1000 * render:.1f} ms, IncSFA update {1000 * sfa:.2f} ms "
          f"({module.sfa.whitening_dimension_} of {len(module.sfa.eigenvalues_)} whitened components in use), "
          f"copy of the module {1000 * copied:.2f} ms (Drake copies it once per update)")


if __name__ == "__main__":
    main()
