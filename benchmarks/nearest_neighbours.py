"""The learner's two nearest-neighbour indexes side by side: milliseconds per
query for uniform points in the unit cube, by dimension and number stored,
for k = 40 (the local linear model's neighbourhood of a policy) and k = 1
(the nearest outcome to a goal), and per query of a batch of 1000 (the
evaluation's nearest distances).  EpisodicMemory indexes policies in a
FlatIndex and outcomes in an IncrementalIndex.

    python benchmarks/nearest_neighbours.py
"""

import time

import numpy as np

from drake_curio.learning.memory import FlatIndex, IncrementalIndex


def per_query_ms(index, queries, k: int) -> float:
    start = time.perf_counter()
    for query in queries:
        index.nearest(query, k=k)
    return 1000 * (time.perf_counter() - start) / len(queries)


def batch_ms(index, queries) -> float:
    start = time.perf_counter()
    index.nearest_distances(queries)
    return 1000 * (time.perf_counter() - start) / len(queries)


def main() -> None:
    rng = np.random.default_rng(0)
    print("ms per query: k-d tree (IncrementalIndex) / flat (FlatIndex)")
    print(f"{'dim':>4s} {'stored':>8s} {'k = 40':>15s} {'k = 1':>15s} {'batch of 1000':>15s}")
    for dim in (2, 3, 5, 7, 15, 37):
        for n in (1_000, 10_000, 100_000):
            tree, flat = IncrementalIndex(dim), FlatIndex(dim)
            for i, point in enumerate(rng.uniform(size=(n, dim))):
                tree.add(point, i)
                flat.add(point, i)
            queries = rng.uniform(size=(100, dim))
            batch = rng.uniform(size=(1000, dim))
            cells = [f"{per_query_ms(tree, queries, k):.3f} / {per_query_ms(flat, queries, k):.3f}" for k in (40, 1)]
            cells.append(f"{batch_ms(tree, batch):.3f} / {batch_ms(flat, batch):.3f}")
            print(f"{dim:4d} {n:8d} " + " ".join(f"{cell:>15s}" for cell in cells))


if __name__ == "__main__":
    main()
