"""Episodic memory shared by all task spaces, with fast nearest-neighbour queries.

Seed 001 Sec. II-B: SGIM-ACTSCL shares the observables of an episode between
all task spaces ("an outcome reached while aiming at Omega_1 also teaches
Omega_2 and Omega_3").  One :class:`EpisodicMemory` holds every (theta,
outcome) pair; per task space it indexes the outcome vectors (for inverse
models and evaluation) and the policies that produced them (for forward
models): up to :data:`TREE_DIM_MAX` dimensions in an :class:`IncrementalIndex`
(a k-d tree), beyond in a :class:`FlatIndex` (exact brute force), which is
faster there because a k-d tree in many dimensions visits most of its
leaves anyway (measured: benchmarks/nearest_neighbours.py, 0.8 ms against
6.6 ms per 40-nearest query among 100 000 37-D policies).
"""

from __future__ import annotations

import copy

import numpy as np
from scipy.spatial import cKDTree


class _Storage:
    def __init__(self, array: np.ndarray, used: int):
        self.array, self.used = array, used


class Rows:
    """Append-only rows whose copies share storage, so ``copy.deepcopy`` costs
    O(1) instead of O(n) (the CuriosityController's abstract state is copied
    at every event).  Rows below a copy's length are never written again; a
    copy appends in place while the storage's last row is its own, and
    otherwise first moves its rows to storage of its own."""

    def __init__(self, shape: tuple[int, ...] = (), dtype=float, capacity: int = 64):
        self._storage = _Storage(np.empty((capacity, *shape), dtype=dtype), 0)
        self._n = 0

    def __len__(self) -> int:
        return self._n

    @property
    def view(self) -> np.ndarray:
        """The rows (a read-only view)."""
        rows = self._storage.array[: self._n]
        rows.flags.writeable = False
        return rows

    def append(self, row) -> None:
        storage = self._storage
        if storage.used != self._n or self._n == len(storage.array):
            capacity = 2 * len(storage.array) if self._n == len(storage.array) else len(storage.array)
            array = np.empty((capacity, *storage.array.shape[1:]), dtype=storage.array.dtype)
            array[: self._n] = storage.array[: self._n]
            storage = self._storage = _Storage(array, self._n)
        storage.array[self._n] = row
        self._n += 1
        storage.used = self._n

    def __deepcopy__(self, memo) -> "Rows":
        return copy.copy(self)


class _Points:
    """The points of an index and their ids, in the order added."""

    def __init__(self, dim: int):
        self.dim = dim
        self._points = Rows((dim,))
        self._ids = Rows((), dtype=np.int64)

    def __len__(self) -> int:
        return len(self._ids)

    @property
    def points(self) -> np.ndarray:
        return self._points.view

    @property
    def ids(self) -> np.ndarray:
        return self._ids.view


class IncrementalIndex(_Points):
    """Points added one at a time, queried for nearest neighbours.

    A :class:`scipy.spatial.cKDTree` covers the first ``n_indexed`` points;
    later points wait in a tail searched by brute force.  The tree is rebuilt
    when the tail exceeds ``max(min_tail, rebuild_fraction * n_indexed)``, so
    the cost per added point is O(log n) amortised and a query is a tree
    query plus at most a bounded fraction of brute force."""

    def __init__(self, dim: int, min_tail: int = 64, rebuild_fraction: float = 0.05):
        super().__init__(dim)
        self._tree: cKDTree | None = None
        self._n_indexed = 0
        self._min_tail, self._fraction = min_tail, rebuild_fraction

    def __deepcopy__(self, memo) -> "IncrementalIndex":
        """Copies share the stored rows and the (never modified) tree."""
        twin = copy.copy(self)
        twin._points, twin._ids = copy.copy(self._points), copy.copy(self._ids)
        return twin

    def add(self, point, ident: int) -> None:
        self._points.append(point)
        self._ids.append(ident)
        n = len(self._ids)
        if n - self._n_indexed > max(self._min_tail, self._fraction * self._n_indexed):
            self._tree = cKDTree(self._points.view)
            self._n_indexed = n

    def nearest(self, query, k: int = 1) -> tuple[np.ndarray, np.ndarray]:
        """(distances, ids) of the ``k`` nearest points to ``query`` (fewer if
        fewer are stored), nearest first."""
        query = np.asarray(query, dtype=float)
        n = len(self)
        if n == 0:
            return np.zeros(0), np.zeros(0, dtype=np.int64)
        distances, rows = [], []
        if self._tree is not None:
            d, i = self._tree.query(query, k=min(k, self._n_indexed))
            distances.append(np.atleast_1d(d))
            rows.append(np.atleast_1d(i))
        tail = self.points[self._n_indexed :]
        if len(tail):
            d = np.linalg.norm(tail - query, axis=1)
            near = np.arange(len(d)) if len(d) <= k else np.flatnonzero(d <= np.partition(d, k - 1)[k - 1])
            distances.append(d[near])  # the tail's k nearest, with their ties, in stored order
            rows.append(self._n_indexed + near)
        d, i = np.concatenate(distances), np.concatenate(rows)
        order = np.argsort(d, kind="stable")[:k]
        return d[order], self.ids[i[order]]

    def nearest_distances(self, queries) -> np.ndarray:
        """Distance from each of ``queries`` (M, dim) to its nearest point
        (inf when empty): the evaluation of seed 001 Sec. III-E.1."""
        queries = np.asarray(queries, dtype=float)
        if len(self) == 0:
            return np.full(len(queries), np.inf)
        tree = self._tree if self._n_indexed == len(self) else cKDTree(self.points)
        return tree.query(queries, k=1)[0]


class FlatIndex(_Points):
    """The interface of :class:`IncrementalIndex`, answered by brute force:
    exact nearest neighbours for high-dimensional points.

    Squared distances are first ranked in float32 from ||x||^2 - 2 x.q (one
    matrix-vector product); every point within :attr:`margin` of the k-th
    such value is then measured again exactly in float64, so the answer is
    that of an exact search whenever the float32 values are off by less
    than the margin (their rounding error is below 1e-5 for points in the
    unit cube of up to 100 dimensions)."""

    margin = 1e-3

    def __init__(self, dim: int):
        super().__init__(dim)
        self._single = Rows((dim,), dtype=np.float32)
        self._squares = Rows((), dtype=np.float32)

    def __deepcopy__(self, memo) -> "FlatIndex":
        """Copies share the stored rows (:class:`Rows`)."""
        twin = copy.copy(self)
        for name in ("_points", "_single", "_squares", "_ids"):
            setattr(twin, name, copy.copy(getattr(self, name)))
        return twin

    def add(self, point, ident: int) -> None:
        point = np.asarray(point, dtype=float)
        self._points.append(point)
        self._single.append(point)
        self._squares.append(point @ point)
        self._ids.append(ident)

    def nearest(self, query, k: int = 1) -> tuple[np.ndarray, np.ndarray]:
        """(distances, ids) of the ``k`` nearest points to ``query`` (fewer if
        fewer are stored), nearest first; ties in stored order."""
        query = np.asarray(query, dtype=float)
        n = len(self)
        if n == 0:
            return np.zeros(0), np.zeros(0, dtype=np.int64)
        k = min(k, n)
        rough = self._squares.view - 2.0 * (self._single.view @ query.astype(np.float32))
        if k < n:
            kth = np.partition(rough, k - 1)[k - 1]
            rows = np.flatnonzero(rough <= kth + self.margin)
        else:
            rows = np.arange(n)
        distances = np.linalg.norm(self.points[rows] - query, axis=1)
        order = np.argsort(distances, kind="stable")[:k]
        return distances[order], self.ids[rows[order]]

    def nearest_distances(self, queries) -> np.ndarray:
        """Distance from each of ``queries`` (M, dim) to its nearest point (inf when empty)."""
        queries = np.asarray(queries, dtype=float)
        if len(self) == 0:
            return np.full(len(queries), np.inf)
        return np.array([self.nearest(query)[0][0] for query in queries])


TREE_DIM_MAX = 10
"""Points of more dimensions than this are indexed by :class:`FlatIndex`
(crossover measured between 7 and 15 at 100 000 stored)."""


def index_for(dim: int) -> IncrementalIndex | FlatIndex:
    """The nearest-neighbour index for points of ``dim`` dimensions."""
    return IncrementalIndex(dim) if dim <= TREE_DIM_MAX else FlatIndex(dim)


class EpisodicMemory:
    """Every executed (theta, outcome) pair, indexed per task space."""

    def __init__(self, policy_dim: int, task_dims: dict[str, int]):
        self.policy_dim = policy_dim
        self.task_dims = dict(task_dims)
        self._thetas = Rows((policy_dim,))
        self.outcomes = {space: index_for(dim) for space, dim in task_dims.items()}
        self.policies = {space: index_for(policy_dim) for space in task_dims}

    def __len__(self) -> int:
        return len(self._thetas)

    def add(self, theta, vectors: dict[str, np.ndarray | None]) -> int:
        """Store one execution; ``vectors`` maps task space -> outcome vector,
        or None where the episode reached nothing in that space."""
        ident = len(self._thetas)
        self._thetas.append(theta)
        for space, vector in vectors.items():
            if vector is not None:
                self.outcomes[space].add(vector, ident)
                self.policies[space].add(theta, ident)
        return ident

    def theta(self, ident) -> np.ndarray:
        return self._thetas.view[ident]

    @property
    def thetas(self) -> np.ndarray:
        return self._thetas.view

    def to_arrays(self) -> dict[str, np.ndarray]:
        """The stored executions as arrays (for checkpoints): ``thetas`` (n,
        policy dim) and per task space ``reached.<space>`` (n,) bool and
        ``outcomes.<space>`` (n, dim), zero where nothing was reached."""
        n = len(self)
        arrays = {"thetas": self.thetas.copy()}
        for space, dim in self.task_dims.items():
            index = self.outcomes[space]
            reached = np.zeros(n, dtype=bool)
            reached[index.ids] = True
            vectors = np.zeros((n, dim))
            vectors[index.ids] = index.points
            arrays[f"reached.{space}"], arrays[f"outcomes.{space}"] = reached, vectors
        return arrays

    @staticmethod
    def from_arrays(policy_dim: int, task_dims: dict[str, int], arrays) -> "EpisodicMemory":
        """Inverse of :meth:`to_arrays`: the executions are added again in
        their order, so the indexes are rebuilt at the same points as the
        original's and answer every query identically."""
        memory = EpisodicMemory(policy_dim, task_dims)
        thetas = np.asarray(arrays["thetas"], dtype=float)
        if thetas.ndim != 2 or thetas.shape[1] != policy_dim:
            raise ValueError(f"memory arrays: thetas have shape {thetas.shape}, expected (n, {policy_dim})")
        columns = {}
        for space, dim in task_dims.items():
            reached, vectors = np.asarray(arrays[f"reached.{space}"]), np.asarray(arrays[f"outcomes.{space}"])
            if reached.shape != (len(thetas),) or vectors.shape != (len(thetas), dim):
                raise ValueError(f"memory arrays: {space} has shapes {reached.shape}, {vectors.shape}; "
                                 f"expected ({len(thetas)},), ({len(thetas)}, {dim})")
            columns[space] = (reached, vectors)
        for i, theta in enumerate(thetas):
            memory.add(theta, {s: vectors[i] if reached[i] else None for s, (reached, vectors) in columns.items()})
        return memory

    def outcome(self, space: str, ident: int) -> np.ndarray:
        """The outcome vector in ``space`` of stored execution ``ident``."""
        index = self.outcomes[space]
        row = np.searchsorted(index.ids, ident)
        return index.points[row]
