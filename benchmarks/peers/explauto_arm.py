"""The field's reference library (explauto) on its own planar arm, with the
protocol of benchmarks/planar_arm_learners.py, printed: the peer's side of
the side-by-side table in docs/results/planar-arm-peers.md.

explauto no longer installs or imports on Python 3.11 with NumPy 2; this
script neither fetches nor patches it.  Give the path of a checkout made to
import (docs/results/planar-arm-peers.md lists the changes it needs) with
``--explauto PATH`` or EXPLAUTO_PATH; without one the script says so and
exits 0.

For each of the arm's configurations (``low_dimensional``: 3 joints, ratio 3;
``mid_dimensional``: 7 joints, ratio 1.5; ``fifteen_joints``, 15 joints of
the mid-dimensional arm's ratio and range, added here to the library's table
of configurations at run time), noise (the configuration's 0.02,
or 0), strategy (motor babbling, random goal babbling, SAGG-RIAC: explauto's
"tree" interest model) with explauto's default nearest-neighbour
sensorimotor model, ``--seeds`` runs of ``--iterations`` produce / execute /
perceive steps of explauto's own agent; after 1000 and the last, the 1000
peer goals (hand positions of joint angles drawn by default_rng(12345)) in
exploit mode: the model's inverse prediction for each goal, clipped to the
joint limits, executed without noise, mean distance to the goal.  Also the
agent's time per step (produce + perceive, the arm excluded).

    python benchmarks/peers/explauto_arm.py --explauto /path/to/explauto [--seeds 3] [--iterations 5000]
"""

from __future__ import annotations

import argparse
import itertools
import os
import random
import sys
import time

import numpy as np

STRATEGIES = {"motor babbling": ("motor", "random"), "random goal": ("goal", "random"), "saggriac": ("goal", "tree")}
CONFIGS = ("low_dimensional", "mid_dimensional", "fifteen_joints")


def add_fifteen_joints() -> None:
    """The 15-joint arm in the library's own configuration table: the
    mid-dimensional arm's joint range, box, ratio and noise, 15 joints."""
    from explauto.environment import simple_arm

    mid = simple_arm.configurations["mid_dimensional"]
    simple_arm.configurations["fifteen_joints"] = simple_arm.make_arm_config(
        15, float(mid["m_maxs"][0]), mid["s_mins"], mid["s_maxs"], mid["length_ratio"], mid["noise"])


def hand(angles, lengths) -> np.ndarray:
    """The arm's forward kinematics (explauto's simple arm: relative angles, lengths summed)."""
    absolute = np.cumsum(angles)
    return np.array([np.cos(absolute) @ lengths, np.sin(absolute) @ lengths])


def run(config: str, strategy: str, noise: float | None, seed: int, iterations: int) -> dict:
    import copy

    from explauto.experiment import Experiment, make_settings
    from explauto.interest_model import interest_models

    sampling = interest_models["tree"][1]["default"]["sampling_mode"]
    pristine = copy.deepcopy(sampling)  # explauto changes this shared dict in place on one path
    np.random.seed(seed)
    random.seed(seed)
    babbling, interest = STRATEGIES[strategy]
    experiment = Experiment.from_settings(make_settings(environment="simple_arm", environment_config=config,
                                                        babbling_mode=babbling, interest_model=interest,
                                                        sensorimotor_model="nearest_neighbor"))
    env, agent = experiment.env, experiment.ag
    if noise is not None:
        env.noise = noise
    lower, upper = np.asarray(env.conf.m_mins), np.asarray(env.conf.m_maxs)
    angles = np.random.default_rng(12345).uniform(lower, upper, size=(1000, env.conf.m_ndims))
    goals = np.array([hand(a, env.lengths) for a in angles])
    result, spent = {}, 0.0
    for step in range(1, iterations + 1):
        began = time.perf_counter()
        command = agent.produce()
        middle = time.perf_counter()
        observed = env.update(command)
        resumed = time.perf_counter()
        agent.perceive(observed)
        spent += (middle - began) + (time.perf_counter() - resumed)
        if step in (1000, iterations):
            model = agent.sensorimotor_model
            mode, model.mode = model.mode, "exploit"
            errors = [np.linalg.norm(hand(np.clip(np.ravel(model.inverse_prediction(g)), lower, upper), env.lengths) - g)
                      for g in goals]
            model.mode = mode
            result[step] = float(np.mean(errors))
    sampling.clear()
    sampling.update(pristine)
    return {**result, "ms": 1000 * spent / iterations}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--explauto", default=os.environ.get("EXPLAUTO_PATH"), help="a checkout that imports")
    parser.add_argument("--configs", nargs="+", default=list(CONFIGS), choices=list(CONFIGS))
    parser.add_argument("--noise", type=float, nargs="+", default=[0.0, 0.02])
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--iterations", type=int, default=5000)
    args = parser.parse_args()
    if args.explauto:
        sys.path.insert(0, args.explauto)
    try:
        import explauto  # noqa: F401
    except Exception as error:  # absent, or a checkout that does not import here
        print(f"explauto is not importable here ({type(error).__name__}: {error}); skipped. "
              f"Give a checkout that imports with --explauto PATH (docs/results/planar-arm-peers.md).")
        return 0
    add_fifteen_joints()
    print(f"explauto, nearest-neighbour model: exploit-mode error on the peer goals, mean ± std over {args.seeds} seeds")
    print(f"{'config':16s} {'noise':>5s} {'strategy':15s} {'@1000':>16s} {f'@{args.iterations}':>16s} {'ms/step':>8s}")
    for config, noise, strategy in itertools.product(args.configs, args.noise, STRATEGIES):
        runs = [run(config, strategy, noise, seed, args.iterations) for seed in range(args.seeds)]
        cells = [f"{np.mean([r[k] for r in runs]):.4f} ± {np.std([r[k] for r in runs], ddof=1) if len(runs) > 1 else 0:.4f}"
                 for k in (1000, args.iterations)]
        print(f"{config:16s} {noise:5.2f} {strategy:15s} {cells[0]:>16s} {cells[1]:>16s} "
              f"{np.mean([r['ms'] for r in runs]):8.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
