"""StepwiseController alone: FixValue on its input, forced events."""

import numpy as np
import pytest
from stepwise_toys import Recorder

from drake_curio.systems.stepwise_controller import StepwiseController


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
