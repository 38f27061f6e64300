"""Spaces with explicit bounds: what an experiment declares for its policies
and outcomes, in its own units.  A learner works in the unit hypercube of
each space (seed 001 Sec. II-A measures competence there) and converts at
its boundary, so a user never scales by hand.

* :class:`Box`: a continuous box [lower, upper] in world units (metres,
  radians, ...), mapped affinely onto [0, 1]^dim.
* :class:`Discrete`: a finite set of labels, one-hot in [0, 1]^n (a label's
  vector is a corner of the cube; a point of the cube reads as its nearest
  label).

Both have ``dim``, ``to_unit``, ``from_unit``, ``contains`` and a JSON form.
``as_space(n)`` turns an integer into the unit box [0, 1]^n.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np


def unit_vector(theta, dim: int) -> np.ndarray:
    """``theta`` as a float array in [0, 1]^dim, or a ValueError naming its
    shape or its first bad entries: how a policy space checks a policy."""
    theta = np.asarray(theta, dtype=float)
    if theta.shape != (dim,):
        raise ValueError(f"theta has shape {theta.shape}; expected ({dim},)")
    bad = np.flatnonzero(~np.isfinite(theta) | (theta < 0.0) | (theta > 1.0))
    if bad.size:
        shown = ", ".join(f"theta[{i}]={float(theta[i])}" for i in bad[:5])
        raise ValueError(f"theta must lie in [0, 1]^{dim}: {shown}" + (" ..." if bad.size > 5 else ""))
    return theta


def tile_index(points, tiles: int) -> np.ndarray:
    """Flat (row-major) index of each point's tile in the unit cube cut into
    ``tiles`` per axis, points on the upper faces in the last tile: the
    tiles of seed 003 Sec. IV-C (the evaluation goals', the teacher's)."""
    points = np.atleast_2d(np.asarray(points, dtype=float))
    cells = np.clip((points * tiles).astype(int), 0, tiles - 1)
    return np.ravel_multi_index(tuple(cells.T), (tiles,) * points.shape[1])


@dc.dataclass(frozen=True)
class Box:
    lower: tuple[float, ...]
    upper: tuple[float, ...]
    names: tuple[str, ...] = ()
    """Optional coordinate names, for logs and figures."""

    def __post_init__(self):
        lower, upper = np.asarray(self.lower, dtype=float), np.asarray(self.upper, dtype=float)
        if lower.ndim != 1 or lower.shape != upper.shape or lower.size == 0:
            raise ValueError(f"Box: lower and upper need one equal, non-zero length, got {self.lower} and {self.upper}")
        if not np.all(np.isfinite(lower) & np.isfinite(upper) & (upper > lower)):
            raise ValueError(f"Box: need finite lower < upper in every coordinate, got {self.lower} and {self.upper}")
        if self.names and len(self.names) != lower.size:
            raise ValueError(f"Box: {len(self.names)} names for {lower.size} coordinates")
        object.__setattr__(self, "lower", tuple(map(float, lower)))
        object.__setattr__(self, "upper", tuple(map(float, upper)))
        object.__setattr__(self, "names", tuple(self.names))

    @staticmethod
    def unit(dim: int) -> "Box":
        return Box((0.0,) * dim, (1.0,) * dim)

    @property
    def dim(self) -> int:
        return len(self.lower)

    def to_unit(self, value) -> np.ndarray:
        value = np.asarray(value, dtype=float)
        return (value - np.asarray(self.lower)) / (np.asarray(self.upper) - np.asarray(self.lower))

    def from_unit(self, unit) -> np.ndarray:
        lower = np.asarray(self.lower)
        return lower + np.asarray(unit, dtype=float) * (np.asarray(self.upper) - lower)

    def contains(self, value) -> bool:
        value = np.asarray(value, dtype=float)
        return value.shape == (self.dim,) and bool(np.all((value >= self.lower) & (value <= self.upper)))

    def to_json(self) -> dict:
        return {"type": "box", "lower": list(self.lower), "upper": list(self.upper), "names": list(self.names)}


@dc.dataclass(frozen=True)
class Discrete:
    labels: tuple[str, ...]

    def __post_init__(self):
        labels = tuple(self.labels)
        if len(labels) < 2 or len(set(labels)) != len(labels):
            raise ValueError(f"Discrete: need at least two distinct labels, got {labels}")
        object.__setattr__(self, "labels", labels)

    @property
    def dim(self) -> int:
        return len(self.labels)

    def to_unit(self, label) -> np.ndarray:
        """The one-hot vector of ``label`` (a label, or its vector unchanged)."""
        if isinstance(label, str):
            if label not in self.labels:
                raise ValueError(f"Discrete: unknown label {label!r}; labels: {', '.join(self.labels)}")
            return np.eye(self.dim)[self.labels.index(label)]
        return np.asarray(label, dtype=float)

    def from_unit(self, unit) -> str:
        """The label nearest to a point of the cube."""
        return self.labels[int(np.argmax(unit))]

    def contains(self, label) -> bool:
        return label in self.labels

    def to_json(self) -> dict:
        return {"type": "discrete", "labels": list(self.labels)}


Space = Box | Discrete
"""A policy or task space: a :class:`Box` or a :class:`Discrete` set."""


def as_space(space: Space | int) -> Space:
    """A space; an integer n stands for the unit box [0, 1]^n."""
    if isinstance(space, (Box, Discrete)):
        return space
    if isinstance(space, (int, np.integer)) and not isinstance(space, bool) and space > 0:
        return Box.unit(int(space))
    raise ValueError(f"not a space: {space!r} (a Box, a Discrete or a positive dimension)")


def from_json(data: dict) -> Space:
    if data.get("type") == "box":
        return Box(tuple(data["lower"]), tuple(data["upper"]), tuple(data.get("names", ())))
    if data.get("type") == "discrete":
        return Discrete(tuple(data["labels"]))
    raise ValueError(f"not a space description: {data!r}")
