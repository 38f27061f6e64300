"""How far a fishing cast moves when its policy moves a little: why run logs
hold policies exactly, so that ``drake-curio replay`` executes the same casts.

Each cast is executed twice from the same noise state, once with its theta
and once with theta moved by N(0, eps) per coordinate (clipped to [0, 1]).
Printed per set of casts: how many landing points moved by more than 1 mm
in the world, how many casts went from landing to missing the water (or
back), and the median move:

* uniformly random policies (eps 1e-6 and 1e-10);
* the casts of a short SGIM-D run (imitation and autonomous; eps 1e-10).

    python docs/results/fishing_rod_sensitivity.py [--casts 40] [--actions 60]
"""

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from drake_curio.experiments.fishing_rod.world import FishingRodConfig, FishingRodWorld


def moved(world, theta, eps, rng) -> float:
    """The landing point's move (inf: landed once, missed once; 0 for two misses)."""
    state = world.noise_state
    a = world.execute(theta).to_json()["landed"]
    after = world.noise_state
    world.noise_state = state
    b = world.execute(np.clip(theta + eps * rng.standard_normal(theta.size), 0.0, 1.0)).to_json()["landed"]
    world.noise_state = after
    if (a is None) != (b is None):
        return float("inf")
    return 0.0 if a is None else float(np.linalg.norm(np.subtract(a, b)))


def line(name: str, moves) -> str:
    d = np.array(moves)
    finite = d[np.isfinite(d)]
    return (f"{name:28s} {len(d):4d} casts  moved > 1 mm or landed <-> missed: {int((d > 1e-3).sum()):3d}, "
            f"of which landed <-> missed: {int(np.isinf(d).sum()):2d}  median move {np.median(finite):.1e} m")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--casts", type=int, default=40)
    parser.add_argument("--actions", type=int, default=60)
    args = parser.parse_args()
    world, rng = FishingRodWorld(FishingRodConfig()), np.random.default_rng(0)
    thetas = np.random.default_rng(1).uniform(size=(args.casts, 25))
    for eps in (1e-6, 1e-10):
        print(line(f"random policies, eps {eps:g}", [moved(world, t, eps, rng) for t in thetas]))
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([sys.executable, "-m", "drake_curio.cli", "run", "fishing-rod", "--algorithm", "sgim-d",
                        "--episodes", str(args.actions), "--eval-every", str(args.actions), "--out", f"{out}/run"],
                       check=True, capture_output=True)
        records = [json.loads(text) for text in (Path(out) / "run" / "episodes.jsonl").read_text().splitlines()]
    world = FishingRodWorld(FishingRodConfig())  # the run's world from its start: the same noise per cast
    moves: dict[str, list] = {}
    for record in records:
        moves.setdefault(record["strategy"], []).append(moved(world, np.array(record["theta"]), 1e-10, rng))
    for strategy, found in sorted(moves.items()):
        print(line(f"SGIM-D's {strategy}, eps 1e-10", found))


if __name__ == "__main__":
    main()
