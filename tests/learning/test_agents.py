"""The stepwise interface and loop of seed 004 Sec. 3.3 (Fig. 3.7) on a toy
agent and world; tests/systems/test_stepwise_controller.py uses the same toys."""

import numpy as np

from stepwise_toys import Drift, Recorder

from drake_curio.learning.agents import StepwiseAgent, StepwiseEnvironment, run_stepwise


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


