"""DmpTrajectorySource alone: FixValue on its inputs, simulate, read its output."""

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from drake_curio.learning.dmp import DmpConfig, PolicySpace, rollout
from drake_curio.systems.dmp_source import DmpTrajectorySource

SPACE = PolicySpace(lower=(-1.0,) * 6, upper=(1.0,) * 6)
X0 = np.array([0.1, -0.2, -0.3, 0.6, -0.6, 0.8])


def _run(theta, seconds, episode=0.0):
    source = DmpTrajectorySource(SPACE, X0)
    simulator = Simulator(source)
    context = simulator.get_mutable_context()
    source.get_input_port(0).FixValue(context, theta)
    source.GetInputPort("episode").FixValue(context, [episode])
    simulator.AdvanceTo(seconds)
    return source, simulator, context


def test_matches_the_learning_rollout_sample_for_sample():
    theta = np.random.default_rng(0).uniform(size=SPACE.dim)
    p = SPACE.to_parameters(theta)
    source, _, context = _run(theta, 1.0)
    _, x, xdot = rollout(DmpConfig(), p, X0, 1.0, 0.001)
    out = source.GetOutputPort("desired_state").Eval(context)
    # The first update latches theta at t = 0 and the k-th later update takes step k.
    np.testing.assert_allclose(out[:6], x[-2], atol=1e-12)
    np.testing.assert_allclose(out[6:], xdot[-2], atol=1e-12)


def test_reaches_the_goal_and_a_new_episode_restarts_from_home():
    theta = np.random.default_rng(1).uniform(size=SPACE.dim)
    p = SPACE.to_parameters(theta)
    source, simulator, context = _run(theta, 2 * p.tau + 0.01)
    out = source.GetOutputPort("desired_state").Eval(context)
    np.testing.assert_allclose(out[:6], p.goal, atol=5e-3)
    source.GetInputPort("episode").FixValue(context, [1.0])
    simulator.AdvanceTo(simulator.get_context().get_time() + 0.0015)
    out = source.GetOutputPort("desired_state").Eval(context)
    assert np.abs(out[:6] - X0).max() < 1e-3


def test_holds_home_before_the_first_episode():
    source, _, context = _run(np.full(SPACE.dim, 0.9), 0.5, episode=-1.0)
    np.testing.assert_allclose(source.GetOutputPort("desired_state").Eval(context), np.r_[X0, np.zeros(6)])


def test_bad_theta_at_episode_start_is_refused():
    with pytest.raises(ValueError, match=r"theta\[3\]=1.5"):
        theta = np.full(SPACE.dim, 0.5)
        theta[3] = 1.5
        _run(theta, 0.01)


def test_bad_construction_is_refused():
    with pytest.raises(ValueError, match="x0 has shape"):
        DmpTrajectorySource(SPACE, np.zeros(5))
