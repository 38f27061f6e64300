"""TabletTouchSensor: the tactile tablet of seed 001 (Sec. III-C.2) as a LeafSystem.

Ports
  input  ``body_poses``    the plant's body poses (``std::vector<RigidTransform>``)
  input  ``episode_start`` the time the current episode began (1-vector, as for
                           :class:`~drake_curio.systems.dmp_source.DmpTrajectorySource`);
                           when it changes the list of touched points is cleared;
                           negative: no episode, nothing is recorded
  input  ``episode_end``   optional: the time the movement ends (the DMP
                           source's output); samples at or after it are not
                           recorded (seed 001: "the list of all points touched
                           ... at the end of the movement")
  output ``observables``   [touched, M_start (2), M_end (2), l] (6): M in [0,1]^2,
                           l normalised (:mod:`drake_curio.experiments.poppy_tablet.tablet`);
                           zeros after ``touched`` = 0 when nothing was touched
  output ``outcome``       the :class:`~drake_curio.experiments.poppy_tablet.tablet.Outcome` so far

The tablet samples the stylus tip every ``period`` seconds (a periodic
discrete update; 100 Hz by default, ours: the seed gives no rate).  The tip is
a ball of ``tip_radius`` whose centre is the point ``p_BT`` of the body
``body_index``; a sample touches when the ball reaches the surface above the
active area (:func:`~drake_curio.experiments.poppy_tablet.tablet.touching`).  In a simulation
with contact the tablet holds the ball at its surface, so the same test reads
the contact; in a kinematic replay the ball may pass below the surface, which
is a touch as well.

Parameter ``tip_offset`` (3, metres, world frame, default 0) shifts the
sensed tip: the per-episode execution noise of
:class:`~drake_curio.experiments.poppy_tablet.tablet.TabletNoise`, set in the Context.

State (discrete): ``touches`` = capacity x [x, y, stroke] (metres in the
active-area frame), ``count`` = [points stored, last sample touched, strokes
begun], ``episode_start`` (the latched input).  Touches beyond ``capacity`` are not stored.
"""

from __future__ import annotations

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.math import RigidTransform
from pydrake.systems.framework import BasicVector, LeafSystem

from drake_curio.experiments.poppy_tablet.tablet import NO_TOUCH, ActiveArea, Outcome, outcome_of, touching
from drake_curio.systems.dmp_source import NO_EPISODE


class TabletTouchSensor(LeafSystem):
    def __init__(
        self,
        X_WA: RigidTransform,
        body_index: int,
        p_BT=(0.0, 0.0, 0.0),
        tip_radius: float = 0.004,
        area: ActiveArea = ActiveArea(),
        period: float = 0.01,
        capacity: int = 1024,
    ):
        super().__init__()
        if not period > 0:
            raise ValueError(f"TabletTouchSensor: period={period}; must be > 0")
        if not tip_radius >= 0:
            raise ValueError(f"TabletTouchSensor: tip_radius={tip_radius}; must be >= 0")
        if capacity < 1:
            raise ValueError(f"TabletTouchSensor: capacity={capacity}; must be >= 1")
        self._X_AW = X_WA.inverse()
        self._body_index = int(body_index)
        self._p_BT = np.asarray(p_BT, dtype=float)
        self._tip_radius, self._area, self._capacity = tip_radius, area, capacity
        self._poses_in = self.DeclareAbstractInputPort("body_poses", AbstractValue.Make([RigidTransform()]))
        self._start_in = self.DeclareVectorInputPort("episode_start", 1)
        self._end_in = self.DeclareVectorInputPort("episode_end", 1)
        self._offset = self.DeclareNumericParameter(BasicVector(np.zeros(3)))
        self._offset_in = self.DeclareVectorInputPort("tip_offset", 3)
        self._touches = self.DeclareDiscreteState(np.zeros(3 * capacity))
        self._count = self.DeclareDiscreteState(np.zeros(3))
        self._start = self.DeclareDiscreteState([NO_EPISODE])
        state_only = {self.xd_ticket()}
        self.DeclareVectorOutputPort("observables", 6, self._calc_observables, prerequisites_of_calc=state_only)
        self.DeclareAbstractOutputPort(
            "outcome", lambda: AbstractValue.Make(NO_TOUCH), self._calc_outcome, prerequisites_of_calc=state_only
        )
        self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._update)

    @property
    def area(self) -> ActiveArea:
        return self._area

    def set_tip_offset(self, context, offset) -> None:
        """Set the execution-noise offset of the tip in ``context`` (this system's)."""
        context.get_mutable_numeric_parameter(self._offset).SetFromVector(np.asarray(offset, dtype=float))

    def tip_offset(self, context) -> np.ndarray:
        """The execution-noise offset: the ``tip_offset`` input where it is
        connected (the in-simulator loop's EpisodeNoise), else the parameter."""
        if self._offset_in.HasValue(context):
            return self._offset_in.Eval(context)
        return context.get_numeric_parameter(self._offset).value()

    def tip_in_area_frame(self, context) -> np.ndarray:
        """The sensed tip centre in the active-area frame (metres)."""
        X_WB = self._poses_in.Eval(context)[self._body_index]
        p_W = X_WB.multiply(self._p_BT) + self.tip_offset(context)
        return self._X_AW.multiply(p_W)

    def _update(self, context, state) -> None:
        start = float(self._start_in.Eval(context)[0])
        if start != context.get_discrete_state(self._start).GetAtIndex(0):
            state.get_mutable_vector(self._count).SetFromVector(np.zeros(3))
            state.get_mutable_vector(self._start).SetFromVector([start])
            return
        if start < 0 or context.get_time() < start:
            return
        if self._end_in.HasValue(context) and context.get_time() >= self._end_in.Eval(context)[0] >= start:
            return  # the movement is over: what the arm does while it holds is not part of the attempt
        stored, was_touching, strokes = context.get_discrete_state(self._count).value()
        tip = self.tip_in_area_frame(context)
        if not touching(tip, self._area, self._tip_radius):
            state.get_mutable_vector(self._count).SetAtIndex(1, 0.0)
            return
        if not was_touching:
            strokes += 1
        if stored < self._capacity:
            touches = state.get_mutable_vector(self._touches)
            i = 3 * int(stored)
            for k, value in enumerate((tip[0], tip[1], strokes - 1)):
                touches.SetAtIndex(i + k, value)
            stored += 1
        state.get_mutable_vector(self._count).SetFromVector([stored, 1.0, strokes])

    def outcome(self, context) -> Outcome:
        """The outcome of the episode so far, from this system's context."""
        stored = int(context.get_discrete_state(self._count).GetAtIndex(0))
        touches = context.get_discrete_state(self._touches).value()[: 3 * stored].reshape(-1, 3)
        return outcome_of(touches[:, :2], touches[:, 2], self._area)

    def _calc_outcome(self, context, output) -> None:
        output.set_value(self.outcome(context))

    def _calc_observables(self, context, output: BasicVector) -> None:
        outcome = self.outcome(context)
        if not outcome.touched:
            output.SetFromVector(np.zeros(6))
            return
        output.SetFromVector(np.concatenate([[1.0], outcome.task("omega3")]))
