"""TrajectorySource with seed 003's via-point movement: the output is eq. 2's
trajectory sampled every dt, x0 at rest before an episode, the last via-point
held after the movement."""

import numpy as np
import pytest

from drake_curio.learning.viapoints import ViaPointSpace
from drake_curio.systems.trajectory_source import NO_EPISODE, SETTLE_IN_TAU, TrajectorySource, ViaPointMovement

SPACE = ViaPointSpace(lower=(-1.0, -0.5), upper=(1.0, 1.5), tau_min=0.5, tau_max=1.0)
X0 = np.array([0.2, -0.1])
DT = 0.001


def _source(theta, start=0.0):
    source = TrajectorySource(ViaPointMovement(SPACE, X0), dt=DT)
    context = source.CreateDefaultContext()
    source.GetInputPort("theta").FixValue(context, theta)
    source.GetInputPort("episode_start").FixValue(context, [start])

    def at(t):
        context.SetTime(t)
        return source.GetOutputPort("desired_state").Eval(context).copy()

    return source, context, at


def test_the_output_is_eq_2_sampled_every_dt_with_its_velocity():
    theta = np.random.default_rng(3).uniform(size=SPACE.dim)
    p = SPACE.to_parameters(theta)
    _, context, at = _source(theta, start=0.5)
    for t in (0.0, 0.1 * p.tau, p.tau / 3, 0.77 * p.tau):
        k = round(t / DT)
        np.testing.assert_allclose(at(0.5 + t)[:2], SPACE.positions(theta, [k * DT])[0], atol=1e-12)
    t = round(0.4 * p.tau / DT) * DT  # a sample's time
    numeric = (SPACE.positions(theta, [t + 1e-6]) - SPACE.positions(theta, [t - 1e-6]))[0] / 2e-6
    np.testing.assert_allclose(at(0.5 + t)[2:], numeric, rtol=1e-3, atol=1e-3)


def test_rest_before_the_episode_and_the_last_point_held_after_the_movement():
    theta = np.random.default_rng(4).uniform(size=SPACE.dim)
    p = SPACE.to_parameters(theta)
    source, context, at = _source(theta, start=1.0)
    np.testing.assert_allclose(at(0.5), np.r_[X0, 0, 0])
    end = 1.0 + SETTLE_IN_TAU * p.tau
    np.testing.assert_allclose(source.GetOutputPort("episode_end").Eval(context), [end])
    np.testing.assert_allclose(at(end + 2.0), np.r_[p.points[:, 3], 0, 0], atol=1e-5)
    source.GetInputPort("episode_start").FixValue(context, [NO_EPISODE])
    np.testing.assert_allclose(at(3.0), np.r_[X0, 0, 0])


def test_a_bad_theta_is_refused_by_name():
    _, _, at = _source(np.r_[np.full(8, 0.5), 2.0])
    with pytest.raises(ValueError, match=r"theta\[8\]=2.0"):
        at(0.1)
