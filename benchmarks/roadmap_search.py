"""The roadmap's InverseKinematics (SNOPT) against a small evolution strategy
on the same constraints, printed: seed 002 grew its Task-Relevant Roadmap
with a natural evolution strategy (NES); here each node is an IK program.
For a few nodes, both start from the home pose and minimise the same
measure, the sum of the constraint violations of roadmap.violations
(metres and radians, by forward kinematics and distance queries; 0 when
every constraint holds).  The ES is separable NES (Wierstra et al.'s
search-gradient update of a diagonal Gaussian, fitness-shaped by rank), a
few lines written for this comparison only.

    python benchmarks/roadmap_search.py [--nodes 5] [--evaluations 4000]
"""

import argparse
import time

import numpy as np

from drake_curio.experiments.icub_cup.roadmap import TOLERANCE, RoadmapSpec, solve_node, violations
from drake_curio.scenes.icub_body import upper_body_world


def snes(f, x0, sigma0, evaluations, rng, population=20):
    """Separable NES: mean and per-coordinate step sizes moved along the
    natural gradient of expected rank-shaped fitness.  Returns the best
    point, its value and the evaluations after which the value first fell
    to TOLERANCE (None if never)."""
    n = x0.size
    mean, sigma = x0.copy(), np.full(n, sigma0)
    ranks = np.maximum(0, np.log(population / 2 + 1) - np.log(np.arange(1, population + 1)))
    utilities = ranks / ranks.sum() - 1 / population
    eta_mean, eta_sigma = 1.0, (3 + np.log(n)) / (5 * np.sqrt(n))
    best, best_x, used, feasible_at = np.inf, mean, 0, None
    while used + population <= evaluations:
        noise = rng.normal(size=(population, n))
        candidates = mean + sigma * noise
        values = np.array([f(c) for c in candidates])
        used += population
        order = np.argsort(values)
        if values[order[0]] < best:
            best, best_x = values[order[0]], candidates[order[0]]
        if feasible_at is None and best <= TOLERANCE:
            feasible_at = used
        shaped = noise[order]
        mean = mean + eta_mean * sigma * (utilities @ shaped)
        sigma = sigma * np.exp(eta_sigma / 2 * (utilities @ (shaped**2 - 1)))
    return best_x, best, feasible_at


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--nodes", type=int, default=5)
    parser.add_argument("--evaluations", type=int, default=4000)
    args = parser.parse_args()
    world, spec = upper_body_world(), RoadmapSpec()
    positions = spec.nodes()
    rng = np.random.default_rng(0)
    nodes = [tuple(int(v) for v in rng.integers((spec.columns, spec.rows))) for _ in range(args.nodes)]
    home = world.home[world.indices]
    print(f"sum of constraint violations (m + rad) from the home pose; met = at most {TOLERANCE:g}")
    print(f"{'node':>8s} {'IK (SNOPT)':>11s} {'time':>8s} {'sNES':>10s} {'time':>8s} {'evaluations to meet':>20s}")
    for node in nodes:
        target = positions[node]

        def total(q, target=target):
            return sum(violations(world, spec, q, target).values())

        began = time.perf_counter()
        q, _, _ = solve_node(world, spec, target, home, None)
        ik_time, ik_violation = time.perf_counter() - began, total(q)
        began = time.perf_counter()
        _, es_violation, met = snes(total, home, 0.2, args.evaluations, rng)
        es_time = time.perf_counter() - began
        print(f"{str(node):>8s} {ik_violation:11.1e} {ik_time:7.3f}s {es_violation:10.1e} {es_time:7.2f}s "
              f"{'never' if met is None else met:>20}")


if __name__ == "__main__":
    main()
