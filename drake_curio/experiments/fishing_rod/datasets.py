"""The reachable space, the evaluation goals and the five demonstration sets of
seed 003 Sec. IV-C, as data files.  Regenerate them all with

    python -m drake_curio.experiments.fishing_rod.datasets [--jobs 2] [--out DIR]

(about 16 000 casts: ten minutes on two cores).  Every step is seeded.

Pool (Sec. IV-C.1: "after several runs of Random explorations, SAGG-RIAC
...  the set of all the reached points", some 300 000 there): ``POOL_RUNS``
runs of Random and of SAGG-RIAC of ``POOL_ACTIONS`` actions each, every
(a, y) kept (``pool.npz``).  SGIM-D runs are not in it: they need the
demonstrations this pool makes.

Tiles: Y cut into ``TILES`` x ``TILES`` squares (0.1 wide).  The reachable
space is the tiles that hold a pool outcome; the evaluation goals are one
uniform point in each (``evaluation.json``).

Demonstrators (Sec. IV-C.2), one demonstration per reachable tile where the
demonstrator has one, each (theta_d, y_d) with y_d its cast's outcome:

1. an exemplar drawn among the SAGG-RIAC pool's in the tile;
2. among up to ``CANDIDATES`` of them, the one whose outcome varies least
   (mean squared distance to their mean) over ``REEXECUTIONS``
   re-executions with the world's noise;
3. a structured demonstrator in place of the source's human teleoperator:
   every joint trajectory is monotone and of one shape scaled to its final
   value g_j, u_{j,i} = c_org_j + (g_j - c_org_j) s(t_i / tau) with
   s(r) = 3 r^2 - 2 r^3 (smoothstep) at the via-point times (u_1 = c_org_j,
   so the movement starts where the arm is); its family is (g, tau),
   7-D.  ``STRUCTURED_CANDIDATES`` (g, tau) uniform in the joint ranges are
   cast once, and in each tile the candidate landing closest to the tile's
   centre is kept: targets spread evenly over the reachable space;
4. demonstrator 3's demonstrations with y1 < 0;
5. demonstrator 3's demonstrations with y1 > 0.
"""

from __future__ import annotations

import argparse
import json
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from drake_curio.experiments.base import load_data
from drake_curio.experiments.fishing_rod.world import C_ORG, HOOK, JOINT_RANGES, POLICY, VIA_POINTS, FishingRodConfig
from drake_curio.learning.spaces import tile_index
from drake_curio.learning.viapoints import ViaPointParameters, via_point_times

DATA_DIR = Path(__file__).resolve().parent / "data"
SCHEMA = 1
POOL_RUNS, POOL_ACTIONS = 2, 2500
TILES = 20
CANDIDATES, REEXECUTIONS = 3, 3
STRUCTURED_CANDIDATES = 3000
REGENERATE = "python -m drake_curio.experiments.fishing_rod.datasets"


def tile_of(y) -> np.ndarray:
    """Flat tile index of points of Y (TILES x TILES squares), the teacher's tiles."""
    return tile_index(HOOK.to_unit(np.atleast_2d(y)), TILES)


def tile_bounds(tile: int) -> tuple[np.ndarray, np.ndarray]:
    i, j = divmod(int(tile), TILES)
    lower = -1.0 + 2.0 * np.array([i, j]) / TILES
    return lower, lower + 2.0 / TILES


def structured_theta(final, tau: float) -> np.ndarray:
    """Demonstrator 3's action (module docstring) for final joint values ``final``."""
    r = via_point_times(tau) / tau
    shape = 3 * r**2 - 2 * r**3
    c_org = np.asarray(C_ORG)
    points = c_org[:, None] + (np.asarray(final, dtype=float) - c_org)[:, None] * shape[None, :]
    return VIA_POINTS.to_theta(ViaPointParameters(points, tau))


# -- casting in worker processes ------------------------------------------------
_WORLD = None


def _world(seed: int):
    global _WORLD
    from drake_curio.experiments.fishing_rod.world import FishingRodWorld

    if _WORLD is None:
        _WORLD = FishingRodWorld(FishingRodConfig())
    _WORLD.noise_state = np.random.default_rng(seed).bit_generator.state
    return _WORLD


def _cast_all(job) -> list[list[float] | None]:
    seed, thetas = job
    world = _world(seed)
    return [None if (c := world.execute(theta)).hook is None else c.hook.tolist() for theta in thetas]


def _learning_run(job) -> tuple[np.ndarray, np.ndarray]:
    """(actions, outcomes; NaN where a cast failed) of one pool run."""
    algorithm, seed, actions = job
    from drake_curio.experiments.fishing_rod.learner import FishingLearnerConfig
    from drake_curio.learning.sgim import Learner

    world = _world(seed)
    learner = Learner(FishingLearnerConfig(algorithm=algorithm), POLICY, {"hook": HOOK}, seed=(seed, 1))
    thetas, hooks = [], []
    for _ in range(actions):
        decision = learner.choose()
        cast = world.execute(decision.theta)
        learner.absorb(decision, {"hook": cast.hook})
        thetas.append(decision.theta)
        hooks.append([np.nan, np.nan] if cast.hook is None else cast.hook)
    return np.array(thetas), np.array(hooks)


def _map(function, jobs, workers: int) -> list:
    if workers <= 1:
        return [function(job) for job in jobs]
    with ProcessPoolExecutor(workers) as pool:
        return list(pool.map(function, jobs))


CHUNKS = 2
"""Casts are made in this many chunks, chunk k with noise seeded seed + k,
whatever the number of workers: the files do not depend on --jobs."""


def _cast_many(thetas, seed: int, workers: int) -> list:
    chunks = [(seed + k, chunk) for k, chunk in enumerate(np.array_split(np.asarray(thetas), CHUNKS))]
    return [hook for chunk in _map(_cast_all, chunks, workers) for hook in chunk]


# -- the data -------------------------------------------------------------------
def make_pool(workers: int) -> dict[str, np.ndarray]:
    jobs = [(algorithm, 100 + 10 * run + k, POOL_ACTIONS) for k, algorithm in enumerate(("random", "saggriac"))
            for run in range(POOL_RUNS)]
    results = _map(_learning_run, jobs, workers)
    return {"theta": np.concatenate([r[0] for r in results]), "hook": np.concatenate([r[1] for r in results]),
            "saggriac": np.concatenate([np.full(len(r[0]), job[0] == "saggriac") for job, r in zip(jobs, results)])}


def make_evaluation(pool: dict) -> np.ndarray:
    reached = pool["hook"][~np.isnan(pool["hook"][:, 0])]
    rng = np.random.default_rng(0)
    goals = [rng.uniform(*tile_bounds(tile)) for tile in np.unique(tile_of(reached))]
    return np.array(goals)


def _demo(theta, hook) -> dict:
    return {"theta": np.round(np.asarray(theta, dtype=float), 9).tolist(), "hook": np.round(hook, 9).tolist()}


def make_demonstrators(pool: dict, workers: int) -> dict[int, list[dict]]:
    rng = np.random.default_rng(1)
    landed = ~np.isnan(pool["hook"][:, 0]) & pool["saggriac"]
    thetas, hooks = pool["theta"][landed], pool["hook"][landed]
    tiles = tile_of(hooks)
    first, candidates = [], []
    for tile in np.unique(tiles):
        inside = np.flatnonzero(tiles == tile)
        first.append(_demo(thetas[k := rng.choice(inside)], hooks[k]))
        candidates.append(rng.choice(inside, size=min(CANDIDATES, len(inside)), replace=False))
    repeated = np.concatenate([np.repeat(c, REEXECUTIONS) for c in candidates])
    again = _cast_many(thetas[repeated], 1000, workers)
    second, at = [], 0
    for chosen in candidates:
        spreads = []
        for _ in chosen:
            outcomes = again[at:at + REEXECUTIONS]
            at += REEXECUTIONS
            spreads.append(np.inf if any(o is None for o in outcomes) else
                           float(np.mean(np.sum((np.array(outcomes) - np.mean(outcomes, axis=0)) ** 2, axis=1))))
        best = chosen[int(np.argmin(spreads))]
        if np.isfinite(min(spreads)):
            second.append(_demo(thetas[best], hooks[best]))
    low, high = np.array([lo for lo, _ in JOINT_RANGES]), np.array([hi for _, hi in JOINT_RANGES])
    finals = rng.uniform(low, high, size=(STRUCTURED_CANDIDATES, len(JOINT_RANGES)))
    taus = rng.uniform(VIA_POINTS.tau_min, VIA_POINTS.tau_max, size=STRUCTURED_CANDIDATES)
    structured = np.array([structured_theta(g, tau) for g, tau in zip(finals, taus)])
    outcomes = _cast_many(structured, 2000, workers)
    third: dict[int, tuple[float, dict]] = {}
    for theta, hook in zip(structured, outcomes):
        if hook is None:
            continue
        tile = int(tile_of(hook)[0])
        lower, upper = tile_bounds(tile)
        distance = float(np.linalg.norm(np.asarray(hook) - (lower + upper) / 2))
        if tile not in third or distance < third[tile][0]:
            third[tile] = (distance, _demo(theta, hook))
    third_list = [third[tile][1] for tile in sorted(third)]
    return {1: first, 2: second, 3: third_list, 4: [d for d in third_list if d["hook"][0] < 0],
            5: [d for d in third_list if d["hook"][0] > 0]}


def demonstrator_file(n: int) -> str:
    return f"demonstrator_{n}.json"


def load(name: str) -> dict:
    return load_data(DATA_DIR / name, SCHEMA)


def main(argv=None) -> int:
    from drake_curio.atomic import write_atomic

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--jobs", type=int, default=2, help="worker processes")
    parser.add_argument("--out", type=Path, default=DATA_DIR, help="directory to write the files into")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    pool = make_pool(args.jobs)
    np.savez_compressed(args.out / "pool.npz", **pool)
    goals = make_evaluation(pool)
    meta = {"schema": SCHEMA, "regenerate": REGENERATE, "tiles": TILES}
    write_atomic(args.out / "evaluation.json", json.dumps(
        {**meta, "pool_size": int(len(pool["hook"])), "reached": int(np.sum(~np.isnan(pool["hook"][:, 0]))),
         "goals": np.round(goals, 9).tolist()}) + "\n")
    for n, demos in make_demonstrators(pool, args.jobs).items():
        write_atomic(args.out / demonstrator_file(n), json.dumps({**meta, "demonstrator": n, "demonstrations": demos}) + "\n")
    print(f"pool {len(pool['hook'])} casts, {len(goals)} evaluation goals; demonstrators written to {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
