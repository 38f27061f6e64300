"""IAC's cost and the playroom's fast mode, printed.

1. The agent alone (act + observe, splits amortised and their worst step)
   at 10 000 exemplars with 100 candidate motor vectors, on the living toy's
   stream (S = (d), M = (dx, dy, f)).  Target: under 1 ms a step.
2. One expert's refit and prediction (250 exemplars, the largest region):
   the agent's KnnExpert (scikit-learn's KDTree queried directly) against
   scikit-learn's KNeighborsRegressor with a brute-force and a k-d tree
   search, each alone and with a second process running the same loop
   beside it (the two cores shared, as in a two-job comparison).
3. A 5000-step playroom-toy run in the kinematic (fast) mode: the agent and
   the world stepped by agents.run_stepwise, then through the runner (log,
   checkpoints, figures).  Target: under a minute.
4. The dynamic world against the kinematic one, step by step from the same
   position (the kinematic robot set to where the simulated one is before
   every step), on random commands, moves into the walls apart; and the
   cost of a dynamic step.

    python benchmarks/iac.py [--exemplars 10000] [--steps 1000] [--run 5000] [--agreement 400]
"""

import argparse
import multiprocessing
import tempfile
import time
from pathlib import Path

import numpy as np

from drake_curio.experiments.playroom import toy
from drake_curio.experiments.playroom.world import (DynamicPlayroom, KinematicPlayroom, PlayroomConfig,
                                                    motor_bounds, sensory_bounds)
from drake_curio.learning import agents, iac

KINEMATIC = PlayroomConfig(mode="kinematic")


def _agent(seed=0):
    return iac.IacAgent(iac.IacConfig(), *sensory_bounds(True), *motor_bounds(True), seed=seed)


def agent_cost(exemplars: int, steps: int) -> tuple[float, float, float, int]:
    """(mean ms, median ms, worst ms, regions) of act + observe after ``exemplars`` steps."""
    agent, world = _agent(), KinematicPlayroom(KINEMATIC, True)
    s = agents.run_stepwise(agent, world, exemplars)
    spent = []
    for _ in range(steps):
        began = time.perf_counter()
        m, predicted = agent.act(s)
        middle = time.perf_counter()
        world.act(m)
        observed = world.sense()
        resumed = time.perf_counter()
        agent.observe(s, m, predicted, observed)
        spent.append(middle - began + time.perf_counter() - resumed)
        s = observed
    spent = 1000 * np.array(spent)
    return float(spent.mean()), float(np.median(spent)), float(spent.max()), len(agent.tree.leaves())


EXPERTS = ("KnnExpert", "KNeighborsRegressor brute", "KNeighborsRegressor kd_tree")


def expert_cost(kind: str, repeats: int) -> float:
    """ms per refit + one prediction of a 250-exemplar expert (SM of 4, S of 1)."""
    from sklearn.neighbors import KNeighborsRegressor

    rng = np.random.default_rng(0)
    points, targets, rows = rng.uniform(size=(250, 4)), rng.uniform(size=(250, 1)), rng.uniform(size=(repeats, 1, 4))
    began = time.perf_counter()
    for row in rows:
        if kind == "KnnExpert":
            iac.KnnExpert(points, targets, 3).predict(row)
        else:
            KNeighborsRegressor(3, algorithm=kind.split()[1]).fit(points, targets).predict(row)
    return 1000 * (time.perf_counter() - began) / repeats


def _beside(kind, repeats):
    expert_cost(kind, repeats)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--exemplars", type=int, default=10_000)
    parser.add_argument("--steps", type=int, default=1000)
    parser.add_argument("--run", type=int, default=5000)
    parser.add_argument("--agreement", type=int, default=400)
    args = parser.parse_args()

    mean, median, worst, regions = agent_cost(args.exemplars, args.steps)
    print(f"1. agent at {args.exemplars} exemplars ({regions} regions), 100 candidates: "
          f"{mean:.3f} ms/step mean, {median:.3f} median, {worst:.1f} worst (a split)")

    print("2. expert (refit + predict)       alone (ms)   beside a second run (ms)")
    for kind in EXPERTS:
        alone = expert_cost(kind, 1000)
        other = multiprocessing.get_context("spawn").Process(target=_beside, args=(kind, 20_000))
        other.start()
        time.sleep(3.0)  # let it pass its imports
        shared = expert_cost(kind, 1000)
        other.terminate()
        other.join()
        print(f"   {kind:30s} {alone:8.3f}     {shared:8.3f}")

    agent, world = _agent(), KinematicPlayroom(KINEMATIC, True)
    began = time.perf_counter()
    agents.run_stepwise(agent, world, args.run)
    alone = time.perf_counter() - began
    from drake_curio.experiments import get
    from drake_curio.runner.learning_run import run_learner

    with tempfile.TemporaryDirectory() as out:
        began = time.perf_counter()
        run_learner(get("playroom-toy"), KINEMATIC, iac.IacConfig(), args.run, Path(out) / "run", eval_every=500)
        runner = time.perf_counter() - began
    print(f"3. {args.run}-step playroom-toy run, kinematic: {alone:.1f} s stepped alone, "
          f"{runner:.1f} s through the runner (log, checkpoints, figures)")

    rng = np.random.default_rng(0)
    dynamic, kinematic = DynamicPlayroom(PlayroomConfig(), True), KinematicPlayroom(KINEMATIC, True)
    rows = {"free": [], "wall": []}
    spent = [0.0, 0.0]
    for _ in range(args.agreement):
        m = rng.uniform(*motor_bounds(True))
        kinematic.state = {**kinematic.state, "robot": dynamic.robot().tolist()}
        began = time.perf_counter()
        dynamic.act(m)
        middle = time.perf_counter()
        kinematic.act(m)
        spent[0] += middle - began
        spent[1] += time.perf_counter() - middle
        at_wall = np.any(np.isclose(kinematic.robot(), toy.LOW) | np.isclose(kinematic.robot(), toy.HIGH))
        rows["wall" if at_wall else "free"].append((np.abs(dynamic.robot() - kinematic.robot()).max(),
                                                    abs(dynamic.sense()[0] - kinematic.sense()[0])))
    print(f"4. dynamic vs kinematic, one step from the same position ({args.agreement} random commands):")
    print("   moves      steps   |robot| median   |robot| max    |d| median     |d| max   (m)")
    for name, values in rows.items():
        values = np.array(values).reshape(-1, 2)
        print(f"   {name:8s}  {len(values):5d}   {np.median(values[:, 0]):.2e}      {values[:, 0].max():.2e}"
              f"      {np.median(values[:, 1]):.2e}      {values[:, 1].max():.2e}")
    print(f"   a dynamic step costs {1000 * spent[0] / args.agreement:.1f} ms, a kinematic one "
          f"{1e6 * spent[1] / args.agreement:.1f} us ({spent[0] / spent[1]:.0f} x)")


if __name__ == "__main__":
    main()
