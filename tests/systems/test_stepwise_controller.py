"""StepwiseController alone (FixValue on its input, forced events) and the
stepwise loop of seed 004 Fig. 3.7 on a toy agent and world."""

import numpy as np
import pytest

from drake_curio.learning.agents import StepwiseAgent, StepwiseEnvironment, run_stepwise
from drake_curio.systems.stepwise_controller import StepwiseController


class Recorder:
    """A toy stepwise agent: commands the sensation's negative, predicts s + m,
    and records every observe call."""

    def __init__(self):
        self.observed = []

    def act(self, s):
        return -np.asarray(s)[:1], np.asarray(s) - np.asarray(s)[:1]

    def observe(self, s, m, s_predicted, s_observed):
        self.observed.append((np.array(s), np.array(m), np.array(s_predicted), np.array(s_observed)))

    def state(self):
        return {"observed": len(self.observed)}, {}

    def restore(self, values, arrays):
        raise NotImplementedError


class Drift:
    """A toy world: s moves by m, and drifts by +1 in its second coordinate."""

    def __init__(self):
        self.s = np.array([1.0, 0.0])

    def sense(self):
        return self.s.copy()

    def act(self, m):
        self.s = self.s + np.r_[m, 1.0]


def test_the_interfaces_are_protocols_a_plain_class_satisfies():
    assert isinstance(Recorder(), StepwiseAgent) and isinstance(Drift(), StepwiseEnvironment)


def test_the_loop_passes_each_prediction_back_with_the_observation():
    agent = Recorder()
    last = run_stepwise(agent, Drift(), 3)
    (s0, m0, p0, o0), (s1, *_) = agent.observed[0], agent.observed[1]
    np.testing.assert_array_equal(s0, [1, 0])
    np.testing.assert_array_equal(m0, [-1])
    np.testing.assert_array_equal(p0, [0, -1])
    np.testing.assert_array_equal(o0, [0, 1])  # moved by m and drifted
    np.testing.assert_array_equal(s1, o0)  # the next step starts where the last ended
    assert len(agent.observed) == 3 and np.array_equal(last, agent.observed[-1][3])


def test_each_event_observes_the_last_step_then_acts_on_the_sensation_now():
    agent = Recorder()
    controller = StepwiseController(agent, s_len=2, m_len=1, period=0.1)
    context = controller.CreateDefaultContext()
    sensation = controller.GetInputPort("sensation")
    sensation.FixValue(context, [2.0, 5.0])
    controller.ExecuteForcedEvents(context)  # the first event only acts
    held = controller.agent(context)
    assert held.observed == []
    np.testing.assert_array_equal(controller.GetOutputPort("motor").Eval(context), [-2.0])
    np.testing.assert_array_equal(controller.GetOutputPort("prediction").Eval(context), [0.0, 3.0])
    sensation.FixValue(context, [0.5, 6.0])
    controller.ExecuteForcedEvents(context)
    (s, m, predicted, observed), = controller.agent(context).observed
    np.testing.assert_array_equal(s, [2, 5])
    np.testing.assert_array_equal(m, [-2])
    np.testing.assert_array_equal(predicted, [0, 3])
    np.testing.assert_array_equal(observed, [0.5, 6])
    np.testing.assert_array_equal(controller.GetOutputPort("motor").Eval(context), [-0.5])


def test_wrong_shapes_from_the_agent_are_named():
    controller = StepwiseController(Recorder(), s_len=2, m_len=2, period=0.1)
    context = controller.CreateDefaultContext()
    controller.GetInputPort("sensation").FixValue(context, [1.0, 1.0])
    with pytest.raises(ValueError, match=r"act returned shapes \(1,\) and \(2,\); expected \(2,\) and \(2,\)"):
        controller.ExecuteForcedEvents(context)
    with pytest.raises(ValueError, match="period"):
        StepwiseController(Recorder(), 2, 1, period=0.0)
