"""TrajectorySource: a parameterised motor primitive as a Drake LeafSystem.

Ports
  input  ``theta``          policy parameters in [0, 1]^dim, held constant
                            during an episode by whoever drives it
  input  ``episode_start``  the time the current episode began (1-vector);
                            negative (:data:`NO_EPISODE`) before the first one
  output ``desired_state``  [x, xdot] of the J joints, for a station's
                            ``<robot>.desired_state`` input
  output ``episode_end``    episode_start + the movement's duration

What differs between primitives is only the *movement*: an object with
``dim``, ``n_joints``, ``x0`` (the rest pose before any episode),
``validate(theta)``, ``duration(theta)`` and ``samples(theta, dt)``, the
movement's [x, xdot] (N + 1, 2 J) one per ``dt`` from its start.  Seed
001's DMP (:mod:`.dmp_source`) and seed 003's via-point primitive
(:class:`ViaPointMovement`) are two such objects.

At time t of an episode begun at t0 the output is sample k = round((t - t0) /
dt), and the last sample once the movement is over.  Before the first
episode, and before t0, the output is x0 at rest.  The system has no state:
the samples of the theta on the input are a Drake cache entry whose only
prerequisite is the ``theta`` port, so a new theta costs one computation of
the movement and a plant step one lookup, with no event at the plant's rate;
a Context clone reproduces the output exactly.  A theta outside its cube is
refused with a ValueError naming the bad entries when the output is first
evaluated.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import BasicVector, LeafSystem, ValueProducer

from drake_curio.learning.viapoints import ViaPointSpace

NO_EPISODE = -1.0
"""``episode_start`` before the first episode: the output is x0 at rest."""


class Movement(Protocol):
    dim: int
    n_joints: int
    x0: np.ndarray

    def validate(self, theta) -> np.ndarray: ...

    def duration(self, theta) -> float: ...

    def samples(self, theta, dt: float) -> np.ndarray: ...


class TrajectorySource(LeafSystem):
    def __init__(self, movement: Movement, dt: float = 0.001):
        super().__init__()
        if not dt > 0:
            raise ValueError(f"{type(self).__name__}: dt={dt}; must be > 0")
        x0 = np.asarray(movement.x0, dtype=float)
        if x0.shape != (movement.n_joints,):
            raise ValueError(f"{type(self).__name__}: x0 has shape {x0.shape}; expected ({movement.n_joints},)")
        self._movement, self._dt = movement, dt
        self._at_rest = np.concatenate([x0, np.zeros_like(x0)])
        self._theta_in = self.DeclareVectorInputPort("theta", movement.dim)
        self._start_in = self.DeclareVectorInputPort("episode_start", 1)
        self._samples = self.DeclareCacheEntry(
            "movement",
            ValueProducer(allocate=lambda: AbstractValue.Make(np.zeros((1, 2 * movement.n_joints))),
                          calc=self._calc_movement),
            prerequisites_of_calc={self.input_port_ticket(self._theta_in.get_index())},
        )
        self.DeclareVectorOutputPort(
            "episode_end", 1, self._calc_episode_end,
            prerequisites_of_calc={self.input_port_ticket(self._start_in.get_index()),
                                   self.input_port_ticket(self._theta_in.get_index())},
        )
        self.DeclareVectorOutputPort(
            "desired_state",
            2 * movement.n_joints,
            self._calc_desired_state,
            prerequisites_of_calc={
                self.time_ticket(),
                self.input_port_ticket(self._start_in.get_index()),
                self._samples.ticket(),
            },
        )

    @property
    def dt(self) -> float:
        return self._dt

    def movement(self, theta) -> np.ndarray:
        """Samples [x, xdot] (N + 1, 2 J) of theta's movement, one per ``dt``."""
        return self._movement.samples(theta, self._dt)

    def duration(self, theta) -> float:
        """How long theta's movement lasts (s); the last sample is held after it."""
        return self._movement.duration(theta)

    def _calc_movement(self, context, value) -> None:
        value.set_value(self.movement(self._theta_in.Eval(context)))

    def _calc_episode_end(self, context, output: BasicVector) -> None:
        """episode_start + the movement's duration; NO_EPISODE before the first episode."""
        start = self._start_in.Eval(context)[0]
        if start < 0:
            output.SetFromVector([NO_EPISODE])
            return
        output.SetFromVector([start + self.duration(self._theta_in.Eval(context))])

    def _calc_desired_state(self, context, output: BasicVector) -> None:
        start = self._start_in.Eval(context)[0]
        elapsed = context.get_time() - start
        if start < 0 or elapsed < -0.5 * self._dt:
            output.SetFromVector(self._at_rest)
            return
        samples = self._samples.Eval(context)
        output.SetFromVector(samples[min(int(round(elapsed / self._dt)), len(samples) - 1)])


SETTLE_IN_TAU = 1.5
"""A via-point movement lasts 1.5 tau: by then the weight of every point but
the last has fallen below 2e-6 of it (sigma >= 30), so holding the last
sample holds u_4."""


class ViaPointMovement:
    """Seed 003's primitive (:mod:`drake_curio.learning.viapoints`) as a
    :class:`Movement`: positions by eq. 2, velocities their central
    differences (zero at the end), from ``x0`` at rest before the episode."""

    def __init__(self, space: ViaPointSpace, x0):
        self.space, self.x0 = space, np.asarray(x0, dtype=float)
        self.dim, self.n_joints = space.dim, space.n_joints

    def validate(self, theta) -> np.ndarray:
        return self.space.validate(theta)

    def duration(self, theta) -> float:
        return SETTLE_IN_TAU * self.space.to_parameters(theta).tau

    def samples(self, theta, dt: float) -> np.ndarray:
        t = np.arange(int(round(self.duration(theta) / dt)) + 1) * dt
        x = self.space.positions(theta, t)
        xdot = np.gradient(x, dt, axis=0) if len(t) > 1 else np.zeros_like(x)
        xdot[-1] = 0.0
        return np.hstack([x, xdot])
