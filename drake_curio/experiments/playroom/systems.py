"""The playroom's systems (rules in :mod:`.toy`).

``MoveCommand``    input ``motor`` (delta x, delta y), input ``robot_state``
                   [x, y, vx, vy]; output ``desired_state`` for the station's
                   PD actuation: at every step's start (a periodic discrete
                   update) the robot's position then plus the move, clipped
                   to the largest step.  The walls stop it by contact.
``LivingToy``      input ``whistle`` (f), input ``robot_state``; output
                   ``desired_state`` of the toy's joints: at every step's
                   start it reacts to the band of f (:func:`.toy.react`); while
                   it follows the robot its desired position is the robot's.
``InfraredSensor`` inputs ``robot_state`` and ``toy_state``; output
                   ``distance`` d (:func:`.toy.distance`).

The step's start is a periodic event at k * period; a controller that
sets ``motor`` or ``whistle`` at the same instant in an unrestricted update
(the StepwiseController) is read here: Drake applies unrestricted updates
before discrete ones.
"""

from __future__ import annotations

import numpy as np
from pydrake.systems.framework import BasicVector, LeafSystem

from drake_curio.experiments.playroom import toy


class MoveCommand(LeafSystem):
    def __init__(self, period: float, start):
        super().__init__()
        self._motor = self.DeclareVectorInputPort("motor", 2)
        self._robot = self.DeclareVectorInputPort("robot_state", 4)
        self._desired = self.DeclareDiscreteState(np.asarray(start, dtype=float))
        self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._update)
        self.DeclareVectorOutputPort("desired_state", 4, self._calc, prerequisites_of_calc={self.xd_ticket()})

    def _update(self, context, discrete) -> None:
        here = self._robot.Eval(context)[:2]
        delta = np.clip(self._motor.Eval(context), -toy.MAX_STEP, toy.MAX_STEP)
        discrete.get_mutable_vector(self._desired).SetFromVector(here + delta)

    def _calc(self, context, output: BasicVector) -> None:
        output.SetFromVector(np.r_[context.get_discrete_state(self._desired).value(), 0.0, 0.0])


class LivingToy(LeafSystem):
    """Discrete state [target x, target y, follows]; ``seed`` draws the random positions."""

    def __init__(self, period: float, start, seed: int, behaviours=toy.BEHAVIOURS, band_edges=toy.BAND_EDGES):
        super().__init__()
        toy.check_bands(behaviours, band_edges)
        self.period, self.seed = period, int(seed)
        self.behaviours, self.band_edges = tuple(behaviours), tuple(band_edges)
        self._whistle = self.DeclareVectorInputPort("whistle", 1)
        self._robot = self.DeclareVectorInputPort("robot_state", 4)
        self._toy = self.DeclareDiscreteState(np.r_[np.asarray(start, dtype=float), 0.0])
        self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._update)
        self.DeclareVectorOutputPort("desired_state", 4, self._calc)

    def _update(self, context, discrete) -> None:
        target_x, target_y, follows = context.get_discrete_state(self._toy).value()
        behaviour = toy.answer(self._whistle.Eval(context)[0], self.behaviours, self.band_edges)
        step = int(round(context.get_time() / self.period))
        target, follows = toy.react(behaviour, (target_x, target_y), follows > 0.5, self._robot.Eval(context), self.seed,
                                    step)
        discrete.get_mutable_vector(self._toy).SetFromVector(np.r_[target, float(follows)])

    def _calc(self, context, output: BasicVector) -> None:
        target_x, target_y, follows = context.get_discrete_state(self._toy).value()
        where = self._robot.Eval(context)[:2] if follows > 0.5 else (target_x, target_y)
        output.SetFromVector(np.r_[where, 0.0, 0.0])


class InfraredSensor(LeafSystem):
    def __init__(self):
        super().__init__()
        self._robot = self.DeclareVectorInputPort("robot_state", 4)
        self._toy = self.DeclareVectorInputPort("toy_state", 4)
        self.DeclareVectorOutputPort("distance", 1, self._calc)

    def _calc(self, context, output: BasicVector) -> None:
        output.SetAtIndex(0, toy.distance(self._robot.Eval(context), self._toy.Eval(context)))
