"""DmpTrajectorySource: the DMP of seed 001 (eqs. 1-5) as a Drake LeafSystem,
a :class:`~drake_curio.systems.trajectory_source.TrajectorySource` whose
movement is the DMP's (its ports, cache and timing are described there).

Every episode starts at rest at ``x0`` (the home pose).  Sample k of the
movement is the k-th step of :func:`drake_curio.learning.dmp.step` from x0,
i.e. :func:`~drake_curio.learning.dmp.rollout`'s row k; the movement lasts
``MOVEMENT_DURATION_IN_TAU`` tau.  A new theta costs one vectorised rollout
(about 0.2 ms).  A theta outside [0, 1]^37 is refused with a ValueError
naming the bad entries when the output is first evaluated.
"""

from __future__ import annotations

import numpy as np

from drake_curio.learning.dmp import MOVEMENT_DURATION_IN_TAU, DmpConfig, PolicySpace, rollout
from drake_curio.systems.trajectory_source import NO_EPISODE, TrajectorySource

__all__ = ["NO_EPISODE", "DmpMovement", "DmpTrajectorySource"]


class DmpMovement:
    """Seed 001's DMP as a trajectory source's movement."""

    def __init__(self, space: PolicySpace, x0, config: DmpConfig = DmpConfig()):
        if config.n_basis != space.n_basis:
            raise ValueError(f"DmpTrajectorySource: config.n_basis={config.n_basis} but space.n_basis={space.n_basis}")
        self.space, self.config, self.x0 = space, config, np.asarray(x0, dtype=float)
        self.dim, self.n_joints = space.dim, space.n_joints

    def validate(self, theta) -> np.ndarray:
        return self.space.validate(theta)

    def duration(self, theta) -> float:
        return MOVEMENT_DURATION_IN_TAU * self.space.to_parameters(theta).tau

    def samples(self, theta, dt: float) -> np.ndarray:
        p = self.space.to_parameters(theta)
        _, x, xdot = rollout(self.config, p, self.x0, MOVEMENT_DURATION_IN_TAU * p.tau, dt)
        return np.hstack([x, xdot])


class DmpTrajectorySource(TrajectorySource):
    def __init__(self, space: PolicySpace, x0, config: DmpConfig = DmpConfig(), dt: float = 0.001):
        super().__init__(DmpMovement(space, x0, config), dt)

    @property
    def space(self) -> PolicySpace:
        return self._movement.space
