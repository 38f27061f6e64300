"""Small worlds without a simulator for the learner contract suite.

Each has ``policy_dim``, ``task_dims``, ``execute(theta) -> {space: vector
in [0, 1]^dim or None}`` and ``teacher()``.  They differ where a learner can
go wrong: a linear map, a nonlinear arm, a discrete label with misses.  Each
adds seeded Gaussian execution noise (0.02 by default, the planar arm's
standard value), so repeating a policy gives nearby, different outcomes;
copy a world (``copy.deepcopy``) to replay the same noise.
"""

from __future__ import annotations

import numpy as np

from drake_curio.learning.sgim import Demonstration, Teacher


class _Noisy:
    def __init__(self, seed: int = 0, noise: float = 0.02):
        self.rng, self.noise = np.random.default_rng(seed), noise

    def _jitter(self, vector) -> np.ndarray:
        return np.clip(np.asarray(vector, dtype=float) + self.rng.normal(0, self.noise, np.shape(vector)), 0, 1)


class LinearWorld(_Noisy):
    """y = A theta + b, every outcome inside [0, 1]^2."""

    name = "linear"
    policy_dim, task_dims = 4, {"y": 2}
    A = np.array([[0.5, -0.2, 0.1, 0.0], [0.1, 0.3, -0.2, 0.4]])
    b = np.array([0.3, 0.2])

    def execute(self, theta) -> dict:
        return {"y": self._jitter(self.A @ np.asarray(theta) + self.b)}

    def teacher(self) -> Teacher:
        return _teacher(self, [np.full(4, 0.2), np.full(4, 0.8)], ("y",))


class PlanarArm(_Noisy):
    """The 3-joint planar arm of the field's standard example: segment lengths
    in ratio 3:1 (9, 3, 1)/13, joints within +-60 deg (theta in [0, 1]^3 maps
    linearly onto them), the hand's (x, y) in [-1, 1]^2 normalised to [0, 1]^2."""

    name = "planar-arm"
    policy_dim, task_dims = 3, {"hand": 2}
    lengths = np.array([9.0, 3.0, 1.0]) / 13.0

    def execute(self, theta) -> dict:
        angles = np.cumsum((np.asarray(theta) * 2 - 1) * np.pi / 3)
        hand = np.array([np.sum(self.lengths * np.cos(angles)), np.sum(self.lengths * np.sin(angles))])
        return {"hand": self._jitter((hand + 1) / 2)}

    def teacher(self) -> Teacher:
        return _teacher(self, [np.array([1.0, 0.5, 0.5]), np.array([0.0, 0.9, 0.2])], ("hand",))  # at the bounds


class LabelWorld(_Noisy):
    """A discrete outcome: the sector (of 3) of theta around the centre as a
    one-hot vector in 'label'; within 0.15 of the centre nothing happens (a
    miss in every space); 'where' is theta itself, seen only in sector 2.
    The noise moves theta before it is sensed."""

    name = "label"
    policy_dim, task_dims = 2, {"label": 3, "where": 2}

    def execute(self, theta) -> dict:
        theta = self._jitter(theta)
        offset = theta - 0.5
        if np.hypot(*offset) < 0.15:
            return {"label": None, "where": None}
        sector = int((np.arctan2(offset[1], offset[0]) + np.pi) / (2 * np.pi / 3)) % 3
        return {"label": np.eye(3)[sector], "where": theta if sector == 2 else None}

    def teacher(self) -> Teacher:
        return _teacher(self, [np.array([0.1, 0.1]), np.array([0.9, 0.6]), np.array([0.2, 0.8])], ("label",))


WORLDS = (LinearWorld, PlanarArm, LabelWorld)


def _teacher(world, thetas, domain) -> Teacher:
    """Demonstrations executed on a noise-free copy of the world."""
    quiet = type(world)(noise=0.0)
    return Teacher(world.name, [Demonstration(np.asarray(t, dtype=float), quiet.execute(t)) for t in thetas], domain)
