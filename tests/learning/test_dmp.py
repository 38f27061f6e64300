import numpy as np
import pytest
from scipy.integrate import solve_ivp

from drake_curio.learning.dmp import (
    MOVEMENT_DURATION_IN_TAU,
    DmpConfig,
    DmpParameters,
    PolicySpace,
    derivatives,
    fit,
    rollout,
    step,
)

CONFIG = DmpConfig()
SPACE = PolicySpace(lower=(-1.0, -0.8, -2.7, -1.9, -1.5, 0.0), upper=(1.0, 0.4, 2.1, 1.8, 1.5, 2.5))
X0 = np.array([0.1, -0.2, -1.3, 0.6, -0.6, 1.8])
DT = 0.001


def _random_parameters(seed, n=1):
    rng = np.random.default_rng(seed)
    return [SPACE.to_parameters(rng.uniform(size=SPACE.dim)) for _ in range(n)]


def test_zero_weights_converge_to_goal_without_overshoot():
    p = DmpParameters(tau=0.7, goal=np.array([0.5, 0.1, -1.0, 1.2, 0.4, 0.2]), weights=np.zeros((6, 5)))
    t, x, _ = rollout(CONFIG, p, X0, MOVEMENT_DURATION_IN_TAU * p.tau, DT)
    progress = (x - X0) / (p.goal - X0)  # 0 at x0, 1 at g
    assert np.all(np.diff(progress, axis=0) >= -1e-9), "critically damped: monotone approach"
    assert progress.max() <= 1.0 + 1e-6, "no overshoot"
    np.testing.assert_allclose(x[-1], p.goal, atol=1e-3)
    assert progress[len(t) // 4].min() > 0.3, "a quarter of the way in time it has moved substantially"


def test_every_movement_ends_on_its_goal():
    for p in _random_parameters(1, n=30):
        _, x, xdot = rollout(CONFIG, p, X0, MOVEMENT_DURATION_IN_TAU * p.tau, DT)
        np.testing.assert_allclose(x[-1], p.goal, atol=5e-3)
        assert np.abs(xdot[-1]).max() < 0.05


def test_doubling_tau_gives_the_same_path_at_half_speed():
    p = _random_parameters(2)[0]
    slow = DmpParameters(tau=2 * p.tau, goal=p.goal, weights=p.weights)
    _, x, _ = rollout(CONFIG, p, X0, 2 * p.tau, DT / 2)
    _, x_slow, _ = rollout(CONFIG, slow, X0, 4 * p.tau, DT)
    np.testing.assert_allclose(x_slow, x, atol=1e-9)  # same steps in phase: identical paths
    _, x_fine, _ = rollout(CONFIG, slow, X0, 4 * p.tau, DT / 2)
    np.testing.assert_allclose(x_fine[::2], x, atol=2e-3)  # and the same path in continuous time


@pytest.mark.parametrize("fill", [0.0, 1.0, None])
def test_outputs_are_finite_on_the_whole_policy_space(fill):
    thetas = [np.full(SPACE.dim, fill)] if fill is not None else np.random.default_rng(3).uniform(size=(50, SPACE.dim))
    for theta in thetas:
        p = SPACE.to_parameters(theta)
        _, x, xdot = rollout(CONFIG, p, X0, 2.0, DT)
        assert np.all(np.isfinite(x)) and np.all(np.isfinite(xdot))


def test_discrete_steps_agree_with_continuous_integration():
    p = _random_parameters(4)[0]
    n = X0.size

    def ode(t, y):
        dx, dv, ds = derivatives(CONFIG, p, X0, y[:n], y[n:2 * n], y[-1])
        return np.concatenate([dx, dv, [ds]])

    errors = []
    for dt in (DT, DT / 2):
        t, x, _ = rollout(CONFIG, p, X0, 2 * p.tau, dt)
        exact = solve_ivp(ode, (0, t[-1]), np.r_[X0, np.zeros(n), 1.0], t_eval=t, rtol=1e-9, atol=1e-10)
        errors.append(np.abs(x - exact.y[:n].T).max())
    assert errors[0] < 1e-2  # 1 ms steps, the rate the station's plant runs at
    assert 1.8 < errors[0] / errors[1] < 2.2  # first-order convergence to the continuous solution


def test_rollout_is_the_sequence_of_steps():
    p = _random_parameters(6)[0]
    _, x, xdot = rollout(CONFIG, p, X0, 0.5, DT)
    xk, vk, sk = X0.copy(), np.zeros_like(X0), 1.0
    for k in range(1, x.shape[0]):
        xk, vk, sk = step(CONFIG, p, X0, xk, vk, sk, DT)
        np.testing.assert_allclose(x[k], xk, atol=1e-10)
        np.testing.assert_allclose(xdot[k], vk / p.tau, atol=1e-7)


def test_policy_map_round_trips():
    theta = np.random.default_rng(5).uniform(size=SPACE.dim)
    np.testing.assert_allclose(SPACE.to_theta(SPACE.to_parameters(theta)), theta, atol=1e-12)
    p = SPACE.to_parameters(theta)
    assert np.all(p.goal >= SPACE.lower) and np.all(p.goal <= SPACE.upper)
    assert SPACE.tau_min <= p.tau <= SPACE.tau_max and np.abs(p.weights).max() <= SPACE.weight_max


@pytest.mark.parametrize(
    "theta, message",
    [
        (np.full(36, 0.5), r"shape \(36,\); expected \(37,\)"),
        (np.r_[np.full(36, 0.5), np.nan], r"theta\[36\]=nan"),
        (np.r_[1.5, np.full(35, 0.5), -0.1], r"theta\[0\]=1.5, theta\[36\]=-0.1"),
    ],
)
def test_bad_theta_is_refused_naming_the_entries(theta, message):
    with pytest.raises(ValueError, match=message):
        SPACE.to_parameters(theta)


@pytest.mark.parametrize("method, tolerance", [("lwr", 0.03), ("least_squares", 0.01)])
def test_fit_recovers_a_dmp_trajectory(method, tolerance):
    for p in _random_parameters(6, n=5):
        t, x, _ = rollout(CONFIG, p, X0, MOVEMENT_DURATION_IN_TAU * p.tau, DT)
        q = fit(CONFIG, t, x, method=method)
        assert q.tau == pytest.approx(p.tau, abs=DT)
        _, x_refit, _ = rollout(CONFIG, q, X0, MOVEMENT_DURATION_IN_TAU * p.tau, DT)
        assert np.abs(x_refit - x).max() < tolerance


@pytest.mark.parametrize("method", ["lwr", "least_squares"])
def test_a_demonstration_recorded_later_gives_the_same_dmp(method):
    """Only elapsed time matters: the same samples with times shifted by 0.7 s
    give the same tau, goal and weights."""
    p = _random_parameters(6, n=1)[0]
    t, x, _ = rollout(CONFIG, p, X0, MOVEMENT_DURATION_IN_TAU * p.tau, DT)
    q, later = fit(CONFIG, t, x, method=method), fit(CONFIG, t + 0.7, x, method=method)
    assert later.tau == q.tau
    np.testing.assert_array_equal(later.goal, x[-1])
    np.testing.assert_allclose(later.weights, q.weights, atol=1e-9)


def test_fit_reproduces_a_hand_made_smooth_trajectory():
    t = np.linspace(0.0, 1.6, 1601)
    r = t / t[-1]
    minimum_jerk = 10 * r**3 - 15 * r**4 + 6 * r**5
    bump = np.sin(np.pi * r) ** 2
    goal = X0 + np.array([0.4, -0.3, 0.5, 0.2, -0.4, 0.3])
    x = X0 + np.outer(minimum_jerk, goal - X0) + 0.15 * np.outer(bump, [1, -1, 1, 0, 0.5, -0.5])
    q = fit(CONFIG, t, x, method="least_squares")
    _, x_refit, _ = rollout(CONFIG, q, X0, t[-1], t[1] - t[0])
    assert np.abs(x_refit - x).max() < 0.04  # stated tolerance: 0.04 rad (2.3 degrees)


def test_config_refuses_bad_values():
    with pytest.raises(ValueError, match="DmpConfig.stiffness=-1"):
        DmpConfig(stiffness=-1)
    with pytest.raises(ValueError, match="method='spline'"):
        fit(CONFIG, np.arange(5.0), np.zeros((5, 1)), method="spline")
