"""CCSA (drake_curio.learning.ccsa) on the iCub-cup world, driven directly
(the runner's stepwise log would hold 15 000 pixels a step; its integration
is the next step), printed: what Curious Dr. MISFA froze and when, what each
frozen abstraction follows (the cup's tilt, the hand's node; the learner
sees neither), what each target option does, and how often the cup fell.

    python docs/results/icub_cup_ccsa.py [--steps 3000] [--seed 0]
"""

import argparse
import time

import numpy as np

from drake_curio.experiments.icub_cup.roadmap import load_roadmap
from drake_curio.experiments.icub_cup.systems import ACTIONS
from drake_curio.experiments.icub_cup.world import IcubCupConfig, build_icub_cup, experimenter_event, grasp_event, step
from drake_curio.learning.abstraction import AbstractionModule
from drake_curio.learning.ccsa import CcsaAgent, CcsaConfig
from drake_curio.learning.roc import RocEstimator
from drake_curio.learning.sfa import IncSFA


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--steps", type=int, default=3000)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    spec = load_roadmap().spec
    n = spec.columns * spec.rows
    world = build_icub_cup(IcubCupConfig(seed=args.seed))
    events = [grasp_event(world), experimenter_event(world)]
    agent = CcsaAgent(n, len(ACTIONS), lambda: AbstractionModule(
        IncSFA(whitening_components=20, dtype="float32", random_state=args.seed), RocEstimator(n, 1)),
        CcsaConfig(), seed=args.seed)
    context = world.simulator.get_context()
    observation, node = world.diagram.GetOutputPort("observation"), world.diagram.GetOutputPort("abstracted_state")
    step(world, "Hand-open", events)
    s, x = int(node.Eval(context)[0]), observation.Eval(context).copy()
    tilts, nodes, xs, began = [], [], [], time.perf_counter()
    for k in range(args.steps):
        a = agent.act(s, x)
        step(world, a, events)
        s_next, x_next = int(node.Eval(context)[0]), observation.Eval(context).copy()
        record = agent.observe(s, x, a, s_next, x_next)
        if record and record["frozen"]:
            print(f"step {k + 1}: module {len(agent.misfa.frozen)} frozen on option {record['stream']}", flush=True)
        s, x = s_next, x_next
        tilts.append(world.cup_tilt())
        nodes.append(s)
        if k % 5 == 0:
            xs.append((k, x.copy()))
    seconds = time.perf_counter() - began
    down = np.array(tilts) > np.radians(45)
    topples = int(np.sum(np.diff(np.r_[False, down].astype(int)) == 1))
    print(f"{args.steps} steps in {seconds:.0f} s; cup toppled {topples} times; {len(agent.misfa.frozen)} modules "
          f"frozen; options {len(agent.options)}; MISFA iterations {len(agent.misfa.history)}, "
          f"streams chosen {np.bincount([h['stream'] for h in agent.misfa.history]).tolist()}")
    column = np.array(nodes) // spec.rows
    for index, (module, stream) in enumerate(agent.misfa.frozen):
        ys = np.array([module.sfa.transform(x[None])[0, 0] for _, x in xs])
        steps = [k for k, _ in xs]
        r_down = np.corrcoef(ys, down[steps])[0, 1] if down[steps].std() > 0 else float("nan")
        r_col = np.corrcoef(ys, column[steps])[0, 1]
        print(f"module {index + 1} (frozen on option {stream}): r with cup down {r_down:+.2f}, with hand column "
              f"{r_col:+.2f}; its target option ends at node {divmod(agent.targets[index].termination_state // 2, spec.rows)}")


if __name__ == "__main__":
    main()
