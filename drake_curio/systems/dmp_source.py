"""DmpTrajectorySource: the DMP of seed 001 (eqs. 1-5) as a Drake LeafSystem.

Ports
  input  ``theta``         policy parameters theta in [0, 1]^37 (eq. 5)
  input  ``episode``       episode number (1-vector); when it changes, a new
                           movement starts from ``x0`` (the home pose) with the
                           theta present at that instant
  output ``desired_state`` [x, xdot] of the J joints, for a station's
                           ``<robot>.desired_state`` input

State (all in the Context; discrete): ``dmp`` = [x (J), v (J), s], the
transformation and canonical systems of eqs. 1, 2, 4; ``theta`` = the policy
latched at the episode's start and ``parameters`` = [tau, goals (J), weights
(J x n_basis)] it maps to (eq. 5, mapped once per episode, not per step);
``episode`` = its number.  A periodic discrete update of period ``dt``
advances the DMP with :func:`drake_curio.learning.dmp.step_arrays`, so the
system and :func:`drake_curio.learning.dmp.rollout` produce the same samples.
"""

from __future__ import annotations

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from drake_curio.learning.dmp import DmpConfig, PolicySpace, step_arrays

NO_EPISODE = -1.0
"""Episode number held before the first episode: the output is x0 at rest."""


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
        n = space.n_joints
        self._theta_in = self.DeclareVectorInputPort("theta", space.dim)
        self._episode_in = self.DeclareVectorInputPort("episode", 1)
        self._dmp = self.DeclareDiscreteState(np.concatenate([x0, np.zeros(n), [0.0]]))
        self._theta = self.DeclareDiscreteState(np.full(space.dim, 0.5))
        self._parameters = self.DeclareDiscreteState(self._flatten(np.full(space.dim, 0.5)))
        self._episode = self.DeclareDiscreteState([NO_EPISODE])
        self._desired = self.DeclareVectorOutputPort(
            "desired_state", 2 * n, self._calc_desired_state,
            prerequisites_of_calc={self.xd_ticket()},
        )
        self.DeclarePeriodicDiscreteUpdateEvent(dt, 0.0, self._update)

    @property
    def space(self) -> PolicySpace:
        return self._space

    def _flatten(self, theta) -> np.ndarray:
        p = self._space.to_parameters(theta)
        return np.concatenate([[p.tau], p.goal, p.weights.ravel()])

    def _update(self, context, state) -> None:
        episode = float(self._episode_in.Eval(context)[0])
        if episode != context.get_discrete_state(self._episode).GetAtIndex(0):
            theta = self._space.validate(self._theta_in.Eval(context))
            n = self._space.n_joints
            state.get_mutable_vector(self._dmp).SetFromVector(np.concatenate([self._x0, np.zeros(n), [1.0]]))
            state.get_mutable_vector(self._theta).SetFromVector(theta)
            state.get_mutable_vector(self._parameters).SetFromVector(self._flatten(theta))
            state.get_mutable_vector(self._episode).SetFromVector([episode])
            return
        if episode == NO_EPISODE:
            return
        n = self._space.n_joints
        y = context.get_discrete_state(self._dmp).value()
        p = context.get_discrete_state(self._parameters).value()
        weights = p[1 + n:].reshape(n, self._space.n_basis)
        x, v, s = step_arrays(self._config, p[0], p[1:1 + n], weights, self._x0, y[:n], y[n:2 * n], y[-1], self._dt)
        state.get_mutable_vector(self._dmp).SetFromVector(np.concatenate([x, v, [s]]))

    def _calc_desired_state(self, context, output: BasicVector) -> None:
        n = self._space.n_joints
        y = context.get_discrete_state(self._dmp).value()
        tau = context.get_discrete_state(self._parameters).GetAtIndex(0)
        output.SetFromVector(np.concatenate([y[:n], y[n:2 * n] / tau]))
