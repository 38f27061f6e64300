"""StepwiseController: a stepwise agent (act / observe, seed 004 Sec. 3.3)
acting from inside the Simulator.

Ports
  input  ``sensation``   S(t), what the robot senses now (vector)
  output ``motor``       M(t), the command chosen at the last step (vector)
  output ``prediction``  S^(t+1), the agent's prediction for its command
                         (``p_len`` values, by default the sensation's
                         size; an agent may predict a part of it)

Every ``period`` seconds from ``offset`` (default 0) a periodic unrestricted update is one step of the
loop of seed 004 Fig. 3.7: the agent observes the step that just ended
(``observe(s, m, s_predicted, s_observed)`` with s_observed the sensation
now) and acts on the sensation now (``act(s) -> m, s_predicted``).  The first
event, at t = ``offset``, only acts.  A system that reads ``motor`` in a discrete
update at the same instant (the iCub-cup RoadmapController) reads the new
command: Drake's Simulator applies a time's unrestricted updates before it
computes its discrete ones.  The agent lives in abstract state (Drake copies
it at every event: keep its copy cheap, as the episodic learner does), the
command and the prediction in discrete state.
"""

from __future__ import annotations

import numpy as np
from pydrake.common.value import Value
from pydrake.systems.framework import LeafSystem

from drake_curio.learning.agents import StepwiseAgent


class _Held:
    """The agent and the step under way (s, m, s_predicted), None before the first."""

    def __init__(self, agent: StepwiseAgent):
        self.agent, self.step = agent, None


class StepwiseController(LeafSystem):
    def __init__(self, agent: StepwiseAgent, s_len: int, m_len: int, period: float, p_len: int | None = None,
                 offset: float = 0.0):
        super().__init__()
        if not period > 0:
            raise ValueError(f"StepwiseController: period={period}; must be > 0")
        p_len = s_len if p_len is None else p_len
        self.period, self._s_len, self._m_len, self._p_len = period, s_len, m_len, p_len
        self._sensation = self.DeclareVectorInputPort("sensation", s_len)
        self._held = self.DeclareAbstractState(Value[object](_Held(agent)))
        self._command = self.DeclareDiscreteState(np.zeros(m_len + p_len))
        state_only = {self.xd_ticket()}
        self.DeclareVectorOutputPort("motor", m_len, self._calc_motor, prerequisites_of_calc=state_only)
        self.DeclareVectorOutputPort("prediction", p_len, self._calc_prediction, prerequisites_of_calc=state_only)
        if not offset >= 0:
            raise ValueError(f"StepwiseController: offset={offset}; must be >= 0")
        self.DeclarePeriodicUnrestrictedUpdateEvent(period, offset, self._update)
        self.DeclareForcedUnrestrictedUpdateEvent(self._update)

    def agent(self, context) -> StepwiseAgent:
        return context.get_abstract_state(self._held).get_value().agent

    def _update(self, context, state) -> None:
        held: _Held = state.get_mutable_abstract_state(self._held).get_mutable_value()
        s_now = np.array(self._sensation.Eval(context), dtype=float)
        if held.step is not None:
            held.agent.observe(*held.step, s_now)
        m, s_predicted = held.agent.act(s_now)
        m, s_predicted = np.asarray(m, dtype=float), np.asarray(s_predicted, dtype=float)
        if m.shape != (self._m_len,) or s_predicted.shape != (self._p_len,):
            raise ValueError(f"StepwiseController: act returned shapes {m.shape} and {s_predicted.shape}; "
                             f"expected ({self._m_len},) and ({self._p_len},)")
        held.step = (s_now, m, s_predicted)
        state.get_mutable_discrete_state(self._command).SetFromVector(np.r_[m, s_predicted])

    def _calc_motor(self, context, output) -> None:
        output.SetFromVector(context.get_discrete_state(self._command).value()[: self._m_len])

    def _calc_prediction(self, context, output) -> None:
        output.SetFromVector(context.get_discrete_state(self._command).value()[self._m_len:])
