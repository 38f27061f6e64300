"""Intelligent Adaptive Curiosity's measures (seed 004 chapter 2): the split
criterion C2 of a region's exemplars and the learning progress of a
region's error list.  The agent that uses them comes with the playroom
experiment.

* Exemplars are (SM(t), S(t + 1)): the sensation and the command joined,
  and the sensation that followed (Sec. 2.2.2).
* C2 (Sec. 2.2.4): a region's exemplars are cut at dimension j and value
  v_j of SM(t), those below v_j to one child and the others to the second,
  so that |G1| sigma(S'(G1)) + |G2| sigma(S'(G2)) is least, where sigma(S)
  = sum_(v in S) ||v - mean(S)||^2 / |S| is the variance of a set of
  vectors; the quantity is therefore the children's total squared
  deviation of S(t + 1) (:func:`split_cost`).  "The rule ... has no simple
  analytic solution, so a random sample of potential splits has to be
  generated": :func:`best_cut` draws ``samples`` (dimension, value) pairs,
  the value between two observed values of that dimension so that no child
  is empty (the source does not say how it drew them).
* Learning progress (Sec. 2.2.5): L(t + 1) = <e(t + 1 - tau)> - <e(t + 1)>,
  where <e(t)> is the mean of the theta + 1 errors e(t - theta) .. e(t) of
  the region's own list (its own time, not the global one).  The source
  gives neither tau nor theta; with fewer than tau + theta + 1 errors the
  progress is 0 here (it does not say).
"""

from __future__ import annotations

import numpy as np


def split_cost(targets_left: np.ndarray, targets_right: np.ndarray) -> float:
    """|G1| sigma(G1) + |G2| sigma(G2) of C2 (module docstring) for the
    S(t + 1) rows on either side of a cut."""
    cost = 0.0
    for targets in (targets_left, targets_right):
        targets = np.atleast_2d(np.asarray(targets, dtype=float))
        if len(targets):
            cost += float(np.sum((targets - targets.mean(axis=0)) ** 2))  # |G| sigma(G)
    return cost


def best_cut(sm: np.ndarray, targets: np.ndarray, rng: np.random.Generator, samples: int = 100):
    """The (dimension, value, cost) of least :func:`split_cost` among
    ``samples`` random cuts of the exemplars (SM rows ``sm``, S(t + 1) rows
    ``targets``); exemplars with SM_j < value go left.  None when no cut
    leaves both children non-empty (every SM the same)."""
    sm, targets = np.atleast_2d(np.asarray(sm, dtype=float)), np.atleast_2d(np.asarray(targets, dtype=float))
    if len(sm) != len(targets) or len(sm) < 2:
        raise ValueError(f"best_cut: need as many SM rows as targets, at least 2; got {len(sm)} and {len(targets)}")
    if samples < 1:
        raise ValueError(f"best_cut: samples={samples}; need at least 1")
    varying = [j for j in range(sm.shape[1]) if np.ptp(sm[:, j]) > 0]
    if not varying:
        return None
    best = None
    for _ in range(samples):
        j = int(varying[rng.integers(len(varying))])
        values = np.unique(sm[:, j])
        k = int(rng.integers(len(values) - 1))
        value = float(rng.uniform(values[k], values[k + 1]))  # between two observed values: no child is empty
        if not values[k] < value:
            value = float(values[k + 1])
        below = sm[:, j] < value
        cost = split_cost(targets[below], targets[~below])
        if best is None or cost < best[2]:
            best = (j, value, cost)
    return best


def learning_progress(errors, tau: int, theta: int) -> float:
    """L = <e(t + 1 - tau)> - <e(t + 1)> of a region's errors (oldest first),
    each mean over theta + 1 errors (module docstring)."""
    if tau < 1 or theta < 0:
        raise ValueError(f"learning_progress: need tau >= 1 and theta >= 0, got {tau} and {theta}")
    errors = np.asarray(errors, dtype=float)
    if len(errors) < tau + theta + 1:
        return 0.0
    recent = errors[len(errors) - theta - 1:]
    earlier = errors[len(errors) - tau - theta - 1: len(errors) - tau]
    return float(earlier.mean() - recent.mean())
