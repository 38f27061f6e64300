"""DmpTrajectorySource alone: FixValue on its inputs, set the time, read its output."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from drake_curio.learning.dmp import MOVEMENT_DURATION_IN_TAU, DmpConfig, PolicySpace, derivatives, rollout
from drake_curio.systems.dmp_source import NO_EPISODE, DmpTrajectorySource

SPACE = PolicySpace(lower=(-1.0,) * 6, upper=(1.0,) * 6)
X0 = np.array([0.1, -0.2, -0.3, 0.6, -0.6, 0.8])
DT = 0.001


def _source(theta, start=0.0):
    source = DmpTrajectorySource(SPACE, X0, dt=DT)
    context = source.CreateDefaultContext()
    source.GetInputPort("theta").FixValue(context, theta)
    source.GetInputPort("episode_start").FixValue(context, [start])
    port = source.GetOutputPort("desired_state")

    def at(t):
        context.SetTime(t)
        return port.Eval(context).copy()

    return source, context, at


def test_samples_are_the_learning_rollout():
    theta = np.random.default_rng(0).uniform(size=SPACE.dim)
    p = SPACE.to_parameters(theta)
    _, x, xdot = rollout(DmpConfig(), p, X0, 1.0, DT)
    _, _, at = _source(theta, start=0.25)
    for k in (0, 1, 17, 500, 1000):
        np.testing.assert_allclose(at(0.25 + k * DT), np.r_[x[k], xdot[k]], atol=1e-12)
    for k in (0, 17, 500):  # between samples: the nearest one, round() not floor()
        np.testing.assert_allclose(at(0.25 + (k + 0.3) * DT), np.r_[x[k], xdot[k]], atol=1e-12)
        np.testing.assert_allclose(at(0.25 + (k + 0.7) * DT), np.r_[x[k + 1], xdot[k + 1]], atol=1e-12)


def test_zero_weights_give_the_critically_damped_approach_to_the_goal():
    theta = np.full(SPACE.dim, 0.5)  # weights 0
    theta[1::6] = [0.1, 0.3, 0.75, 0.2, 0.95, 0.05]  # goals, none equal to X0
    p = SPACE.to_parameters(theta)
    _, _, at = _source(theta)
    t = np.arange(0.0, MOVEMENT_DURATION_IN_TAU * p.tau, 0.01)
    x = np.array([at(tk)[:6] for tk in t])
    progress = (x - X0) / (p.goal - X0)  # 0 -> 1 for every joint
    assert np.all(np.diff(progress, axis=0) >= -1e-12) and progress.max() <= 1.0 + 1e-9  # no overshoot
    np.testing.assert_allclose(progress, progress[:, :1].repeat(6, axis=1), atol=1e-9)  # one shared profile
    np.testing.assert_allclose(x[-1], p.goal, atol=5e-3)


def test_any_policy_ends_at_its_goal_and_outputs_stay_finite():
    for theta in np.random.default_rng(1).uniform(size=(30, SPACE.dim)):
        p = SPACE.to_parameters(theta)
        _, _, at = _source(theta)
        samples = np.array([at(tk) for tk in np.arange(0.0, 2.5, 0.05)])
        assert np.all(np.isfinite(samples))
        np.testing.assert_allclose(at(MOVEMENT_DURATION_IN_TAU * p.tau)[:6], p.goal, atol=5e-3)


def test_doubling_tau_gives_the_same_path_at_half_speed():
    space = PolicySpace(lower=(-1.0,) * 6, upper=(1.0,) * 6, tau_min=0.4, tau_max=0.8)
    theta = np.random.default_rng(2).uniform(size=space.dim)
    fast, slow = theta.copy(), theta.copy()
    fast[0], slow[0] = 0.0, 1.0  # tau 0.4 and 0.8
    sources = [DmpTrajectorySource(space, X0, dt=DT / 2), DmpTrajectorySource(space, X0, dt=DT)]
    outputs = []
    for source, th, times in zip(sources, (fast, slow), (np.arange(0, 0.8, 0.01), np.arange(0, 1.6, 0.02))):
        context = source.CreateDefaultContext()
        source.GetInputPort("theta").FixValue(context, th)
        source.GetInputPort("episode_start").FixValue(context, [0.0])
        rows = []
        for t in times:
            context.SetTime(t)
            rows.append(source.GetOutputPort("desired_state").Eval(context).copy())
        outputs.append(np.array(rows))
    np.testing.assert_allclose(outputs[1][:, :6], outputs[0][:, :6], atol=1e-9)
    np.testing.assert_allclose(outputs[1][:, 6:], outputs[0][:, 6:] / 2, atol=1e-6)


def test_agrees_with_the_continuous_dmp():
    theta = np.random.default_rng(4).uniform(size=SPACE.dim)
    p = SPACE.to_parameters(theta)
    n = X0.size

    def ode(t, y):
        dx, dv, ds = derivatives(DmpConfig(), p, X0, y[:n], y[n:2 * n], y[-1])
        return np.concatenate([dx, dv, [ds]])

    t = np.linspace(0.0, MOVEMENT_DURATION_IN_TAU * p.tau, 41)
    exact = solve_ivp(ode, (0, t[-1]), np.r_[X0, np.zeros(n), 1.0], t_eval=t, rtol=1e-9, atol=1e-10).y[:n].T
    _, _, at = _source(theta)
    discrete = np.array([at(tk)[:6] for tk in t])
    assert np.abs(discrete - exact).max() < 1e-2  # first-order steps of 1 ms (tests/learning/test_dmp.py)


def test_holds_home_before_the_first_episode_and_before_its_start():
    _, _, at = _source(np.full(SPACE.dim, 0.9), start=NO_EPISODE)
    np.testing.assert_allclose(at(0.5), np.r_[X0, np.zeros(6)])
    _, _, at = _source(np.full(SPACE.dim, 0.9), start=1.0)
    np.testing.assert_allclose(at(0.5), np.r_[X0, np.zeros(6)])
    assert not np.allclose(at(1.3), np.r_[X0, np.zeros(6)])


def test_a_new_theta_is_a_new_movement():
    rng = np.random.default_rng(5)
    a, b = rng.uniform(size=(2, SPACE.dim))
    source, context, at = _source(a)
    first = at(0.3)
    source.GetInputPort("theta").FixValue(context, b)
    assert not np.allclose(at(0.3), first)
    source.GetInputPort("theta").FixValue(context, a)
    np.testing.assert_array_equal(at(0.3), first)


def test_bad_theta_is_refused_by_name():
    theta = np.full(SPACE.dim, 0.5)
    theta[3] = 1.5
    _, _, at = _source(theta)
    with pytest.raises(ValueError, match=r"theta\[3\]=1.5"):
        at(0.01)


def test_bad_construction_is_refused():
    with pytest.raises(ValueError, match="x0 has shape"):
        DmpTrajectorySource(SPACE, np.zeros(5))
    with pytest.raises(ValueError, match="dt"):
        DmpTrajectorySource(SPACE, X0, dt=0.0)
