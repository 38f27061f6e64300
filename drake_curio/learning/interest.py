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
* :class:`RegionTree`: a partition of a space into regions that split when
  they hold more than ``max_goals`` entries, along the cut of best quality
  under a split rule (:data:`SPLIT_RULES`).  SAGG-RIAC's rule (seed 003 Sec.
  III-A.1, after Baranes and Oudeyer, its ref. [25]) is the default: the cut
  maximising the difference in interest between the two children, weighted
  by their sizes.  Another rule (IAC's variance split, seed 004) is a
  function of the same signature added to :data:`SPLIT_RULES`.  No cut
  makes a region narrower than ``min_width`` of the space along its axis
  (the sources give no minimum; without one, leaves a few ten-thousandths
  wide appear where goals cluster).
"""

from __future__ import annotations

import copy
import dataclasses as dc
from typing import Callable

import numpy as np

WORST_COMPETENCE = -1.0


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
    goals: tuple = ()
    """(goal, strategy, competence) in the order attempted.  A tuple, never
    modified in place (an attempt rebinds it), so copies of a tree share the
    goals: see :meth:`__deepcopy__`."""
    children: tuple | None = None
    split: tuple[int, float] | None = None
    _interests: dict = dc.field(default_factory=dict, repr=False, compare=False)
    """(strategy, window, cost) -> (the goals it was computed on, interest)."""

    def __deepcopy__(self, memo) -> "Region":
        """New nodes over the same (immutable) bounds and goal tuples: a copy
        costs O(regions), not O(goals).  Drake copies the learner, trees
        included, at every CuriosityController event."""
        children = None if self.children is None else tuple(child.__deepcopy__(memo) for child in self.children)
        return Region(self.lower, self.upper, self.goals, children, self.split, dict(self._interests))

    def competences(self, strategy: str | None = None) -> list[float]:
        return [c for _, s, c in self.goals if strategy is None or s == strategy]

    def interest(self, strategy: str | None, window: int, cost: float = 1.0) -> float:
        """Competence progress of the strategy's goals here (module
        docstring); computed once per state of the goals."""
        key = (strategy, window, cost)
        cached = self._interests.get(key)
        if cached is None or cached[0] is not self.goals:
            cached = self._interests[key] = (self.goals, progress(self.competences(strategy), window, cost))
        return cached[1]

    def contains(self, goal) -> bool:
        return bool(np.all(goal >= self.lower) and np.all(goal <= self.upper))


def _frozen(goal) -> np.ndarray:
    """A private read-only copy: goals are shared between copies of a tree."""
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


SPLIT_RULES: dict[str, Callable[[list, list, int], float]] = {"competence-progress": competence_progress_split}
"""Split rule name -> quality(left entries, right entries, window); the cut of
highest quality is taken, ties going to the most balanced cut."""


class RegionTree:
    """Regions over the box [lower, upper] (default the unit cube), split by
    the rule ``split_rule`` (module docstring)."""

    def __init__(self, dim: int, max_goals: int = 40, window: int = 20, cuts_per_dim: int = 9,
                 split_rule: str = "competence-progress", lower=None, upper=None, min_width: float = 0.02):
        if max_goals < 4 or window < 2:
            raise ValueError(f"RegionTree: need max_goals >= 4 and window >= 2, got {max_goals}, {window}")
        if not 0 <= min_width < 0.5:
            raise ValueError(f"RegionTree: min_width={min_width}; must be in [0, 0.5) (a share of the space)")
        if split_rule not in SPLIT_RULES:
            raise ValueError(f"RegionTree: split_rule {split_rule!r}; known: {', '.join(SPLIT_RULES)}")
        self.dim, self.max_goals, self.window, self.cuts_per_dim = dim, max_goals, window, cuts_per_dim
        self.split_rule, self.min_width = split_rule, min_width
        self.history: dict[str, tuple[float, ...]] = {}
        """Per strategy, the competences of its goals in this space in the order attempted."""
        lower = np.zeros(dim) if lower is None else np.asarray(lower, dtype=float)
        upper = np.ones(dim) if upper is None else np.asarray(upper, dtype=float)
        if lower.shape != (dim,) or upper.shape != (dim,) or not np.all(upper > lower):
            raise ValueError(f"RegionTree: need lower < upper of dimension {dim}, got {lower} and {upper}")
        self.root = Region(lower, upper)
        self._drop_caches()

    def _drop_caches(self) -> None:
        self._leaves: list[Region] | None = None
        self._leaf_interests: dict[tuple, np.ndarray] = {}
        """(strategy, window, cost) -> interest of each of :meth:`leaves`,
        kept current by :meth:`add` and dropped when a region splits."""

    def __deepcopy__(self, memo) -> "RegionTree":
        """The regions copied (:meth:`Region.__deepcopy__`), the caches left
        to be rebuilt by the copy."""
        twin = copy.copy(self)
        twin.root = self.root.__deepcopy__(memo)
        twin.history = dict(self.history)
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

    def leaf(self, goal) -> Region:
        region = self.root
        while region.children is not None:
            axis, value = region.split
            region = region.children[0] if goal[axis] < value else region.children[1]
        return region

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
        region = self.leaf(goal)
        region.goals = region.goals + ((goal, strategy, float(value)),)
        self.history[strategy] = self.history.get(strategy, ()) + (float(value),)
        if len(region.goals) > self.max_goals:
            self._split(region)
        if region.children is not None:
            self._drop_caches()
        elif self._leaf_interests:
            position = next(i for i, leaf in enumerate(self._leaves) if leaf is region)
            for key, values in self._leaf_interests.items():
                values[position] = region.interest(*key)

    def _split(self, region: Region) -> None:
        goals = np.array([g for g, _, _ in region.goals])
        quality = SPLIT_RULES[self.split_rule]
        best = None
        narrowest = self.min_width * (self.root.upper - self.root.lower)
        for axis in range(self.dim):
            for value in np.linspace(region.lower[axis], region.upper[axis], self.cuts_per_dim + 2)[1:-1]:
                if min(value - region.lower[axis], region.upper[axis] - value) < narrowest[axis]:
                    continue
                left = [entry for entry, g in zip(region.goals, goals) if g[axis] < value]
                right = [entry for entry, g in zip(region.goals, goals) if g[axis] >= value]
                if len(left) < 2 or len(right) < 2:
                    continue
                # Ties (e.g. no progress anywhere yet) go to the most balanced cut.
                key = (quality(left, right, self.window), -abs(len(left) - len(right)))
                if best is None or key > best[0]:
                    best = (key, axis, value, left, right)
        if best is None:
            return
        _, axis, value, left, right = best
        upper_left, lower_right = region.upper.copy(), region.lower.copy()
        upper_left[axis] = lower_right[axis] = value
        region.split = (axis, float(value))
        region.children = (Region(region.lower.copy(), upper_left, tuple(left)),
                           Region(lower_right, region.upper.copy(), tuple(right)))
        region.goals = ()

    def to_json(self) -> dict:
        def encode(region: Region) -> dict:
            node = {"lower": region.lower.tolist(), "upper": region.upper.tolist()}
            if region.children is None:
                node["goals"] = [[g.tolist(), s, c] for g, s, c in region.goals]
            else:
                node["split"] = list(region.split)
                node["children"] = [encode(child) for child in region.children]
            return node

        return {"dim": self.dim, "max_goals": self.max_goals, "window": self.window,
                "cuts_per_dim": self.cuts_per_dim, "split_rule": self.split_rule, "min_width": self.min_width,
                "history": {strategy: list(values) for strategy, values in self.history.items()},
                "root": encode(self.root)}

    @staticmethod
    def from_json(data: dict) -> "RegionTree":
        tree = RegionTree(data["dim"], data["max_goals"], data["window"], data["cuts_per_dim"],
                          data.get("split_rule", "competence-progress"), min_width=data.get("min_width", 0.0))
        tree.history = {strategy: tuple(float(v) for v in values) for strategy, values in data.get("history", {}).items()}

        def decode(node) -> Region:
            region = Region(np.asarray(node["lower"]), np.asarray(node["upper"]))
            if "children" in node:
                region.split = (int(node["split"][0]), float(node["split"][1]))
                region.children = tuple(decode(child) for child in node["children"])
            else:
                region.goals = tuple((_frozen(g), s, float(c)) for g, s, c in node["goals"])
            return region

        tree.root = decode(data["root"])
        tree._drop_caches()
        return tree
