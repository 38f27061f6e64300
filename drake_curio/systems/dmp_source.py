"""DmpTrajectorySource: the DMP of seed 001 (eqs. 1-5) as a Drake LeafSystem.

Ports
  input  ``theta``          policy parameters theta in [0, 1]^37 (eq. 5), held
                            constant during an episode by whoever drives it
  input  ``episode_start``  the time the current episode began (1-vector);
                            negative (:data:`NO_EPISODE`) before the first one
  output ``desired_state``  [x, xdot] of the J joints, for a station's
                            ``<robot>.desired_state`` input

Every episode starts at rest at ``x0`` (the home pose).  At time t of an
episode begun at t0 the output is sample k = round((t - t0) / dt) of the
movement: the k-th step of :func:`drake_curio.learning.dmp.step` from x0,
i.e. :func:`~drake_curio.learning.dmp.rollout`'s row k, and its last sample
(t - t0 >= 2 tau, where the movement is over) afterwards.  Before the first
episode, and before t0, the output is x0 at rest.

The system has no state: the movement of the theta on the input is computed
once, by the vectorised :func:`~drake_curio.learning.dmp.rollout`, into a
Drake cache entry whose only prerequisite is the ``theta`` port, and the
output reads one row of it.  So a new theta costs one rollout (about 0.2 ms)
and a plant step one lookup, with no event at the plant's rate; a Context
clone reproduces the output exactly.  A theta outside [0, 1]^37 is refused
with a ValueError naming the bad entries when the output is first evaluated.
"""

from __future__ import annotations

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import BasicVector, LeafSystem, ValueProducer

from drake_curio.learning.dmp import MOVEMENT_DURATION_IN_TAU, DmpConfig, PolicySpace, rollout

NO_EPISODE = -1.0
"""``episode_start`` before the first episode: the output is x0 at rest."""


class DmpTrajectorySource(LeafSystem):
    def __init__(self, space: PolicySpace, x0, config: DmpConfig = DmpConfig(), dt: float = 0.001):
        super().__init__()
        x0 = np.asarray(x0, dtype=float)
        if x0.shape != (space.n_joints,):
            raise ValueError(f"DmpTrajectorySource: x0 has shape {x0.shape}; expected ({space.n_joints},)")
        if config.n_basis != space.n_basis:
            raise ValueError(f"DmpTrajectorySource: config.n_basis={config.n_basis} but space.n_basis={space.n_basis}")
        if not dt > 0:
            raise ValueError(f"DmpTrajectorySource: dt={dt}; must be > 0")
        self._space, self._config, self._x0, self._dt = space, config, x0, dt
        self._at_rest = np.concatenate([x0, np.zeros_like(x0)])
        self._theta_in = self.DeclareVectorInputPort("theta", space.dim)
        self._start_in = self.DeclareVectorInputPort("episode_start", 1)
        self._movement = self.DeclareCacheEntry(
            "movement",
            ValueProducer(allocate=lambda: AbstractValue.Make(np.zeros((1, 2 * space.n_joints))), calc=self._calc_movement),
            prerequisites_of_calc={self.input_port_ticket(self._theta_in.get_index())},
        )
        self.DeclareVectorOutputPort(
            "episode_end", 1, self._calc_episode_end,
            prerequisites_of_calc={self.input_port_ticket(self._start_in.get_index()),
                                   self.input_port_ticket(self._theta_in.get_index())},
        )
        self.DeclareVectorOutputPort(
            "desired_state",
            2 * space.n_joints,
            self._calc_desired_state,
            prerequisites_of_calc={
                self.time_ticket(),
                self.input_port_ticket(self._start_in.get_index()),
                self._movement.ticket(),
            },
        )

    @property
    def space(self) -> PolicySpace:
        return self._space

    def movement(self, theta) -> np.ndarray:
        """Samples [x, xdot] (N + 1, 2 J) of theta's movement, one per ``dt``."""
        p = self._space.to_parameters(theta)
        _, x, xdot = rollout(self._config, p, self._x0, MOVEMENT_DURATION_IN_TAU * p.tau, self._dt)
        return np.hstack([x, xdot])

    def _calc_movement(self, context, value) -> None:
        value.set_value(self.movement(self._theta_in.Eval(context)))

    def _calc_episode_end(self, context, output: BasicVector) -> None:
        """episode_start + the movement's duration (seed 001: the tablet
        reports the points touched during the movement); NO_EPISODE before
        the first episode."""
        start = self._start_in.Eval(context)[0]
        if start < 0:
            output.SetFromVector([NO_EPISODE])
            return
        tau = self._space.to_parameters(self._theta_in.Eval(context)).tau
        output.SetFromVector([start + MOVEMENT_DURATION_IN_TAU * tau])

    def _calc_desired_state(self, context, output: BasicVector) -> None:
        start = self._start_in.Eval(context)[0]
        elapsed = context.get_time() - start
        if start < 0 or elapsed < -0.5 * self._dt:
            output.SetFromVector(self._at_rest)
            return
        samples = self._movement.Eval(context)
        output.SetFromVector(samples[min(int(round(elapsed / self._dt)), len(samples) - 1)])
