"""Competence, competence progress (interest) and the SAGG-RIAC region tree.

* Competence of reaching goal omega_g with outcome omega: the negative
  normalised Euclidean distance (seed 001 Sec. II-A), -||omega_g - omega|| /
  sqrt(dim) in the unit hypercube of the task space, so in [-1, 0]; an
  episode that reached nothing in the space has the worst
  competence, -1.
* Interest of a region for a strategy: competence progress over a sliding
  window of the zeta most recent goals attempted in it (seed 003 eq. 1, seed
  000 eq. 2 with the strategy cost kappa):
  |sum of the older half - sum of the newer half| / (zeta kappa), divided by
  zeta also while the region holds fewer than zeta goals, as eq. 1 is
  written (a young region is not worth more for being young).  The interest
  of a whole task space for a strategy (:meth:`RegionTree.interest`) is the
  same over the space's most recent goals of that strategy.
* :class:`RegionTree`: a partition of a box into regions (the leaves of a
  k-d tree) that split when they hold more than ``max_entries`` entries,
  along the cut of best quality under a split rule (:data:`SPLIT_RULES`).
  An entry is a tuple whose first item is its point in the box: (goal,
  strategy, competence) for SAGG-RIAC, the exemplar (SM(t), S(t + 1)) for
  IAC.  Two rules:

  ``competence-progress``  SAGG-RIAC's (seed 003 Sec. III-A.1, after Baranes
                           and Oudeyer, its ref. [25]; the default): the cut
                           maximising the difference in interest between the
                           two children, weighted by their sizes, among
                           ``cuts_per_dim`` evenly spaced cuts per axis;
  ``prediction-variance``  IAC's criterion C2 (seed 004 Sec. 2.2.4): the cut
                           minimising the children's |G| sigma(S(t + 1))
                           (:func:`split_cost`), among ``cut_samples`` random
                           cuts, each between two observed values of its
                           axis so that no child is empty ("a random sample
                           of potential splits has to be generated"; the
                           source does not say how it drew them).

  Another rule is a function of the same signature added to
  :data:`SPLIT_RULES`.  No cut makes a region narrower than ``min_width``
  of the space along its axis (the sources give no minimum; without one,
  SAGG-RIAC leaves a few ten-thousandths wide appear where goals cluster;
  IAC's trees use 0).  A point equal to a cut's value goes to the upper
  child.  A region's ``errors`` (IAC's list of prediction errors, in the
  region's own time) go whole to both children at a split (seed 004 Sec.
  2.2.4: the children inherit the parent's error list).
* :meth:`RegionTree.per_label`: the tree of a discrete space (seed 000's
  objects): one region per label's one-hot corner, cut once at 0.5 along
  each of the first n - 1 axes and never split again, so the regions are
  the labels and a region's interest for a strategy is seed 000's
  interest(b, sigma) (eq. 2).
"""

from __future__ import annotations

import copy
import dataclasses as dc
from typing import Callable

import numpy as np

WORST_COMPETENCE = -1.0
NEVER_SPLITS = 2**62
"""``max_entries`` of a tree whose regions are fixed (:meth:`RegionTree.per_label`)."""


def competence(goal, reached) -> float:
    """Seed 001 Sec. II-A; None for ``reached`` means nothing was reached."""
    if reached is None:
        return WORST_COMPETENCE
    goal = np.asarray(goal, dtype=float)
    return max(-float(np.linalg.norm(goal - np.asarray(reached))) / np.sqrt(goal.size), WORST_COMPETENCE)


def progress(competences, window: int, cost: float = 1.0) -> float:
    """Competence progress of the last ``window`` competences, divided by the
    window (seed 003 eq. 1, seed 000 eq. 2); 0 with fewer than 2 values."""
    recent = np.asarray(competences[-window:], dtype=float)
    half = len(recent) // 2
    if half == 0:
        return 0.0
    older, newer = recent[-2 * half : -half], recent[-half:]
    return abs(older.sum() - newer.sum()) / (window * cost)


@dc.dataclass
class Region:
    lower: np.ndarray
    upper: np.ndarray
    entries: tuple = ()
    """The entries in the order added (module docstring).  A tuple, never
    modified in place (an entry added rebinds it), so copies of a tree share
    the entries: see ``__deepcopy__``."""
    children: tuple | None = None
    split: tuple[int, float] | None = None
    errors: tuple = ()
    """IAC's prediction errors measured in this region, oldest first (a
    tuple, rebound like ``entries``)."""
    _interests: dict = dc.field(default_factory=dict, repr=False, compare=False)
    """(strategy, window, cost) -> (the entries it was computed on, interest)."""

    def __deepcopy__(self, memo) -> "Region":
        """New nodes over the same (immutable) bounds and goal tuples: a copy
        costs O(regions), not O(entries).  Drake copies the learner, trees
        included, at every CuriosityController event."""
        children = None if self.children is None else tuple(child.__deepcopy__(memo) for child in self.children)
        return Region(self.lower, self.upper, self.entries, children, self.split, self.errors,
                      dict(self._interests))

    def competences(self, strategy: str | None = None) -> list[float]:
        return [c for _, s, c in self.entries if strategy is None or s == strategy]

    def interest(self, strategy: str | None, window: int, cost: float = 1.0) -> float:
        """Competence progress of the strategy's goals here (module
        docstring); computed once per state of the entries."""
        key = (strategy, window, cost)
        cached = self._interests.get(key)
        if cached is None or cached[0] is not self.entries:
            cached = self._interests[key] = (self.entries, progress(self.competences(strategy), window, cost))
        return cached[1]

    def halves(self, axis: int, value: float) -> tuple[tuple[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]:
        """The (lower, upper) bounds of the two children of a cut at ``value`` along ``axis``."""
        upper_left, lower_right = self.upper.copy(), self.lower.copy()
        upper_left[axis] = lower_right[axis] = value
        return (self.lower.copy(), upper_left), (lower_right, self.upper.copy())

    def contains(self, goal) -> bool:
        return bool(np.all(goal >= self.lower) and np.all(goal <= self.upper))


def _frozen(goal) -> np.ndarray:
    """A private read-only copy: entries are shared between copies of a tree."""
    goal = np.array(goal, dtype=float)
    goal.flags.writeable = False
    return goal


def competence_progress_split(left: list, right: list, window: int) -> float:
    """SAGG-RIAC's quality of a cut: card(R1) card(R2) |interest(R1) -
    interest(R2)|; the cardinalities keep a handful of goals from deciding a
    cut.  ``left``, ``right``: the (goal, strategy, competence) entries on
    either side."""
    difference = abs(progress([c for _, _, c in left], window) - progress([c for _, _, c in right], window))
    return len(left) * len(right) * difference


def split_cost(targets_left, targets_right) -> float:
    """|G1| sigma(G1) + |G2| sigma(G2) of IAC's C2 (seed 004 Sec. 2.2.4) for
    the S(t + 1) rows on either side of a cut, where sigma(S) = sum_(v in S)
    ||v - mean(S)||^2 / |S| is the variance of a set of vectors: the
    children's total squared deviation."""
    cost = 0.0
    for targets in (targets_left, targets_right):
        targets = np.atleast_2d(np.asarray(targets, dtype=float))
        if targets.size:
            cost += float(np.sum((targets - targets.mean(axis=0)) ** 2))  # |G| sigma(G)
    return cost


def prediction_variance_split(left: list, right: list, window: int) -> float:
    """IAC's quality of a cut: minus :func:`split_cost` of the exemplars'
    S(t + 1) (their second item) on either side."""
    return -split_cost([e[1] for e in left], [e[1] for e in right])


SPLIT_RULES: dict[str, Callable[[list, list, int], float]] = {"competence-progress": competence_progress_split,
                                                              "prediction-variance": prediction_variance_split}
"""Split rule name -> quality(left entries, right entries, window); the cut of
highest quality is taken, ties going to the most balanced cut."""


def random_cuts(points: np.ndarray, rng: np.random.Generator, samples: int):
    """``samples`` random (axis, value) cuts of ``points`` (module docstring):
    an axis along which the points differ, then a value drawn uniformly
    between two consecutive distinct values there, so that both sides hold a
    point.  None when every point is the same."""
    distinct = [np.unique(points[:, axis]) for axis in range(points.shape[1])]
    varying = [axis for axis, values in enumerate(distinct) if len(values) > 1]
    if not varying:
        return None
    cuts = []
    for _ in range(samples):
        axis = varying[int(rng.integers(len(varying)))]
        values = distinct[axis]
        k = int(rng.integers(len(values) - 1))
        value = float(rng.uniform(values[k], values[k + 1]))
        cuts.append((axis, value if value > values[k] else float(values[k + 1])))
    return cuts


class RegionTree:
    """Regions over the box [lower, upper] (default the unit cube), split by
    the rule ``split_rule`` (module docstring) along evenly spaced cuts
    (``cut_samples`` None) or ``cut_samples`` random ones drawn from ``rng``."""

    def __init__(self, dim: int, max_entries: int = 40, window: int = 20, cuts_per_dim: int = 9,
                 split_rule: str = "competence-progress", lower=None, upper=None, min_width: float = 0.02,
                 cut_samples: int | None = None, rng: np.random.Generator | None = None):
        if max_entries < 4 or window < 2:
            raise ValueError(f"RegionTree: need max_entries >= 4 and window >= 2, got {max_entries}, {window}")
        if not 0 <= min_width < 0.5:
            raise ValueError(f"RegionTree: min_width={min_width}; must be in [0, 0.5) (a share of the space)")
        if split_rule not in SPLIT_RULES:
            raise ValueError(f"RegionTree: split_rule {split_rule!r}; known: {', '.join(SPLIT_RULES)}")
        if cut_samples is not None and (cut_samples < 1 or rng is None):
            raise ValueError(f"RegionTree: cut_samples={cut_samples} needs to be >= 1 and an rng to draw them")
        self.dim, self.max_entries, self.window, self.cuts_per_dim = dim, max_entries, window, cuts_per_dim
        self.split_rule, self.min_width, self.cut_samples, self.rng = split_rule, min_width, cut_samples, rng
        self.history: dict[str, tuple[float, ...]] = {}
        """Per strategy, the competences of its goals in this space in the order attempted."""
        lower = np.zeros(dim) if lower is None else np.asarray(lower, dtype=float)
        upper = np.ones(dim) if upper is None else np.asarray(upper, dtype=float)
        if lower.shape != (dim,) or upper.shape != (dim,) or not np.all(upper > lower):
            raise ValueError(f"RegionTree: need lower < upper of dimension {dim}, got {lower} and {upper}")
        self.root = Region(lower, upper)
        self._drop_caches()

    @staticmethod
    def per_label(labels: int, window: int = 20) -> "RegionTree":
        """A tree over the one-hot cube of ``labels`` labels whose leaves each
        hold one label's corner and never split (module docstring)."""
        if labels < 2:
            raise ValueError(f"RegionTree.per_label: {labels} labels; need at least 2")
        tree = RegionTree(labels, NEVER_SPLITS, window, min_width=0.0)
        region = tree.root
        for axis in range(labels - 1):
            below, above = region.halves(axis, 0.5)
            region.split = (axis, 0.5)
            region.children = (Region(*below), Region(*above))
            region = region.children[0]
        tree._drop_caches()
        return tree

    def _drop_caches(self) -> None:
        self._leaves: list[Region] | None = None
        self._leaf_interests: dict[tuple, np.ndarray] = {}
        """(strategy, window, cost) -> interest of each of :meth:`leaves`,
        kept current by :meth:`add` and dropped when a region splits."""

    def __deepcopy__(self, memo) -> "RegionTree":
        """The regions copied (``Region.__deepcopy__``), the caches left
        to be rebuilt by the copy."""
        twin = copy.copy(self)
        twin.root = self.root.__deepcopy__(memo)
        twin.history = dict(self.history)
        twin.rng = copy.deepcopy(self.rng, memo)
        twin._drop_caches()
        return twin

    def leaves(self) -> list[Region]:
        """The regions that are not split, in a fixed order (a new list)."""
        if self._leaves is None:
            out, stack = [], [self.root]
            while stack:
                region = stack.pop()
                if region.children is None:
                    out.append(region)
                else:
                    stack.extend(region.children)
            self._leaves = out
        return list(self._leaves)

    def leaf_interests(self, strategy: str | None, window: int, cost: float = 1.0) -> np.ndarray:
        """:meth:`Region.interest` of each of :meth:`leaves`, in their order."""
        key = (strategy, window, cost)
        values = self._leaf_interests.get(key)
        if values is None:
            values = self._leaf_interests[key] = np.array([r.interest(*key) for r in self.leaves()])
        return values.copy()

    def leaf(self, point) -> Region:
        region = self.root
        while region.children is not None:
            axis, value = region.split
            region = region.children[0] if point[axis] < value else region.children[1]
        return region

    def path(self, point) -> str:
        """The way from the root to the region of ``point``: "0" for each
        lower child taken, "1" for each upper one ("" for the root)."""
        region, steps = self.root, []
        while region.children is not None:
            axis, value = region.split
            upper = not point[axis] < value
            steps.append("01"[upper])
            region = region.children[upper]
        return "".join(steps)

    def leaf_indices(self, points) -> np.ndarray:
        """For each row of ``points``, the position in :meth:`leaves` of the
        region it falls in (one pass down the tree for all of them)."""
        points = np.atleast_2d(np.asarray(points, dtype=float))
        position = {id(leaf): i for i, leaf in enumerate(self.leaves())}
        out = np.empty(len(points), dtype=int)
        stack = [(self.root, np.arange(len(points)))]
        while stack:
            region, rows = stack.pop()
            if region.children is None:
                out[rows] = position[id(region)]
                continue
            axis, value = region.split
            below = points[rows, axis] < value
            for child, part in zip(region.children, (rows[below], rows[~below])):
                if len(part):
                    stack.append((child, part))
        return out

    def interest(self, strategy: str, window: int, cost: float = 1.0) -> float:
        """The space's interest for ``strategy``: competence progress over its
        ``window`` most recent goals here, whatever their regions."""
        return progress(self.history.get(strategy, ())[-window:], window, cost)

    def attempts(self, strategy: str) -> int:
        """Goals of ``strategy`` attempted in this space."""
        return len(self.history.get(strategy, ()))

    def add(self, goal, strategy: str, value: float) -> None:
        """Record the competence of one attempted goal; split its region if full."""
        goal = _frozen(goal)
        self.history[strategy] = self.history.get(strategy, ()) + (float(value),)
        self.insert((goal, strategy, float(value)))

    def insert(self, entry: tuple) -> Region:
        """Add ``entry`` (its point first) to its region and split that
        region if it is full; returns the region the entry went into (split
        or not)."""
        region = self.leaf(entry[0])
        region.entries = region.entries + (entry,)
        if len(region.entries) > self.max_entries:
            self._split(region)
        if region.children is not None:
            self._drop_caches()
        elif self._leaf_interests:
            position = next(i for i, leaf in enumerate(self._leaves) if leaf is region)
            for key, values in self._leaf_interests.items():
                values[position] = region.interest(*key)
        return region

    def _cuts(self, region: Region, points: np.ndarray):
        if self.cut_samples is not None:
            return random_cuts(points, self.rng, self.cut_samples) or []
        return [(axis, value) for axis in range(self.dim)
                for value in np.linspace(region.lower[axis], region.upper[axis], self.cuts_per_dim + 2)[1:-1]]

    def _split(self, region: Region) -> None:
        points = np.array([entry[0] for entry in region.entries])
        quality = SPLIT_RULES[self.split_rule]
        best = None
        narrowest = self.min_width * (self.root.upper - self.root.lower)
        for axis, value in self._cuts(region, points):
            if min(value - region.lower[axis], region.upper[axis] - value) < narrowest[axis]:
                continue
            below = points[:, axis] < value
            left = [entry for entry, b in zip(region.entries, below) if b]
            right = [entry for entry, b in zip(region.entries, below) if not b]
            if len(left) < 2 or len(right) < 2:
                continue
            # Ties (e.g. no progress anywhere yet) go to the most balanced cut.
            key = (quality(left, right, self.window), -abs(len(left) - len(right)))
            if best is None or key > best[0]:
                best = (key, axis, value, left, right)
        if best is None:
            return
        _, axis, value, left, right = best
        below, above = region.halves(axis, value)
        region.split = (axis, float(value))
        region.children = (Region(*below, tuple(left), errors=region.errors),
                           Region(*above, tuple(right), errors=region.errors))
        region.entries, region.errors = (), ()

    def to_json(self) -> dict:
        def encode(region: Region) -> dict:
            node = {"lower": region.lower.tolist(), "upper": region.upper.tolist()}
            if region.children is None:
                node["goals"] = [[g.tolist(), s, c] for g, s, c in region.entries]
            else:
                node["split"] = list(region.split)
                node["children"] = [encode(child) for child in region.children]
            return node

        if self.cut_samples is not None:
            raise ValueError("RegionTree.to_json: a tree of random cuts is saved with its owner's state")
        return {"dim": self.dim, "max_entries": self.max_entries, "window": self.window,
                "cuts_per_dim": self.cuts_per_dim, "split_rule": self.split_rule, "min_width": self.min_width,
                "history": {strategy: list(values) for strategy, values in self.history.items()},
                "root": encode(self.root)}

    @staticmethod
    def from_json(data: dict) -> "RegionTree":
        tree = RegionTree(data["dim"], data.get("max_entries", data.get("max_goals")), data["window"], data["cuts_per_dim"],
                          data.get("split_rule", "competence-progress"), min_width=data.get("min_width", 0.0))
        tree.history = {strategy: tuple(float(v) for v in values) for strategy, values in data.get("history", {}).items()}

        def decode(node) -> Region:
            region = Region(np.asarray(node["lower"]), np.asarray(node["upper"]))
            if "children" in node:
                region.split = (int(node["split"][0]), float(node["split"][1]))
                region.children = tuple(decode(child) for child in node["children"])
            else:
                region.entries = tuple((_frozen(g), s, float(c)) for g, s, c in node["goals"])
            return region

        tree.root = decode(data["root"])
        tree._drop_caches()
        return tree
