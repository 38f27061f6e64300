"""Seed 003's via-point primitive (eq. 2, read with a negative exponent and four points)."""

import numpy as np
import pytest

from drake_curio.learning.viapoints import ViaPointParameters, ViaPointSpace, trajectory, via_point_times

SPACE = ViaPointSpace(lower=(-1.0, -2.0, 0.0), upper=(1.0, 0.5, 3.0), tau_min=0.4, tau_max=1.2)


def test_a_sharp_sigma_passes_through_every_via_point_at_its_time():
    points = np.array([[0.3, -0.7, 0.9, 0.1], [1.2, 0.0, -0.4, 0.8]])
    tau = 0.9
    for sigma in (2000.0, 1e6):
        at_points = trajectory(points, tau, via_point_times(tau), sigma)
        np.testing.assert_allclose(at_points, points.T, atol=1e-6)


def test_between_the_points_the_trajectory_is_a_weighted_mean_of_the_two_nearest():
    points = np.array([[0.0, 1.0, 3.0, 2.0]])
    tau = 1.2
    t = np.linspace(0.0, tau, 241)
    u = trajectory(points, tau, t, 30.0)[:, 0]
    assert np.all(u >= 0.0) and np.all(u <= 3.0)  # inside the points' hull: weights are positive and sum to 1
    mid = trajectory(points, tau, [tau / 6], 30.0)[0, 0]  # halfway between u_1 = 0 and u_2 = 1
    assert 0.4 < mid < 0.6
    # The weight of a point falls with the distance from its time (the printed
    # positive exponent would make the farthest point dominate: u(0) ~ u_4).
    assert abs(u[0] - 0.0) < abs(u[0] - 2.0) and abs(u[-1] - 2.0) < abs(u[-1] - 0.0)


def test_one_sigma_gives_every_duration_the_same_shape():
    points = np.array([[0.2, -0.5, 0.7, 0.0]])
    fast = trajectory(points, 0.4, np.linspace(0, 0.4, 50), 30.0)
    slow = trajectory(points, 1.2, np.linspace(0, 1.2, 50), 30.0)
    np.testing.assert_allclose(fast, slow, atol=1e-12)


def test_theta_maps_affinely_onto_the_joint_ranges_and_tau_and_back():
    assert SPACE.dim == 13
    theta = np.random.default_rng(0).uniform(size=SPACE.dim)
    p = SPACE.to_parameters(theta)
    assert p.points.shape == (3, 4)
    np.testing.assert_allclose(p.points[1, 2], -2.0 + theta[4 + 2] * 2.5)
    np.testing.assert_allclose(p.tau, 0.4 + theta[-1] * 0.8)
    np.testing.assert_allclose(SPACE.to_theta(p), theta, atol=1e-12)
    corners = SPACE.to_parameters(np.zeros(SPACE.dim)), SPACE.to_parameters(np.ones(SPACE.dim))
    np.testing.assert_allclose(corners[0].points[:, 0], SPACE.lower)
    np.testing.assert_allclose(corners[1].points[:, 3], SPACE.upper)
    assert corners[1].tau == pytest.approx(1.2)


def test_bad_values_are_refused_by_name():
    with pytest.raises(ValueError, match=r"theta\[2\]=1.5"):
        SPACE.to_parameters(np.r_[0.1, 0.2, 1.5, np.zeros(10)])
    with pytest.raises(ValueError, match=r"shape \(3,\)"):
        SPACE.validate(np.zeros(3))
    with pytest.raises(ValueError, match="lower < upper"):
        ViaPointSpace(lower=(0.0,), upper=(0.0,))
    with pytest.raises(ValueError, match="sigma"):
        ViaPointSpace(lower=(0.0,), upper=(1.0,), sigma=0.0)
    with pytest.raises(ValueError, match=r"theta must lie"):
        SPACE.to_theta(ViaPointParameters(np.full((3, 4), 9.0), 0.5))
