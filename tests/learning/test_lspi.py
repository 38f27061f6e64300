"""LSPI on the chain walk of Lagoudakis and Parr (2003) against value iteration."""

import numpy as np
import pytest

from drake_curio.learning.lspi import chain_walk, lspi_model, lspi_samples, value_iteration

CHAINS = {4: (1, 2), 20: (0, 19), 50: (9, 40)}
"""Chain length -> rewarded states (0-based): the paper's 4-state chain
(states 2 and 3), 20-state (its ends) and 50-state (10 and 41)."""


def polynomial(n_actions: int, degree: int, n: int):
    """The paper's basis: per action, 1, s, ..., s^degree of the scaled state."""
    def phi(s: int, a: int) -> np.ndarray:
        x = s / (n - 1)
        out = np.zeros(n_actions * (degree + 1))
        out[a * (degree + 1):(a + 1) * (degree + 1)] = x ** np.arange(degree + 1)
        return out

    return phi


def policy_value(P, R, policy, gamma):
    """V of ``policy`` on the model, exactly."""
    n = len(policy)
    P_pi, R_pi = P[np.arange(n), policy], R[np.arange(n), policy]
    return np.linalg.solve(np.eye(n) - gamma * P_pi, R_pi)


@pytest.mark.parametrize("n", sorted(CHAINS))
def test_model_based_lspi_finds_the_optimal_policy_of_each_chain(n):
    P, R = chain_walk(n, CHAINS[n])
    optimal, Q_star = value_iteration(P, R, 0.9)
    policy, Q, iterations = lspi_model(P, R, 0.9)
    np.testing.assert_array_equal(policy, optimal)
    np.testing.assert_allclose(Q, Q_star, atol=1e-6)  # tabular features: exact policy iteration
    assert iterations < 20


def test_the_four_state_chains_optimum_is_right_right_left_left_with_the_papers_polynomials_too():
    P, R = chain_walk(4, CHAINS[4])
    np.testing.assert_array_equal(value_iteration(P, R, 0.9)[0], [1, 1, 0, 0])
    policy, _, _ = lspi_model(P, R, 0.9, phi=polynomial(2, 2, 4))
    np.testing.assert_array_equal(policy, [1, 1, 0, 0])


@pytest.mark.parametrize("n, steps", [(4, 2000), (20, 20000), (50, 50000)])
def test_sample_based_lspi_from_a_random_walk_finds_the_optimum(n, steps):
    P, R = chain_walk(n, CHAINS[n])
    rng = np.random.default_rng(n)
    reward = np.zeros(n)
    reward[list(CHAINS[n])] = 1.0
    samples, s = [], 0
    for _ in range(steps):
        a = int(rng.integers(2))
        s_next = int(rng.choice(n, p=P[s, a]))
        samples.append((s, a, reward[s_next], s_next))
        s = s_next if rng.random() > 0.02 else int(rng.integers(n))  # restarts: every state gets visited
    policy, _, _ = lspi_samples(samples, n, 2, 0.9)
    optimal, Q_star = value_iteration(P, R, 0.9)
    clear = np.abs(Q_star[:, 1] - Q_star[:, 0]) > 0.05  # where the two actions are not a near tie
    np.testing.assert_array_equal(policy[clear], optimal[clear])
    V_star = Q_star.max(axis=1)
    np.testing.assert_allclose(policy_value(P, R, policy, 0.9), V_star, rtol=0.01)


def test_bad_models_are_refused():
    P, R = chain_walk(4, CHAINS[4])
    with pytest.raises(ValueError, match="P has shape"):
        lspi_model(P[:, :, :3], R, 0.9)
    with pytest.raises(ValueError, match="gamma"):
        lspi_model(P, R, 1.0)
    with pytest.raises(ValueError, match="no samples"):
        lspi_samples([], 4, 2, 0.9)


def test_the_chain_walk_moves_as_the_paper_says():
    P, R = chain_walk(4, CHAINS[4], slip=0.1)
    np.testing.assert_allclose(P.sum(axis=2), 1.0)
    np.testing.assert_allclose(P[1, 0], [0.9, 0.0, 0.1, 0.0])  # left: mostly left, sometimes right
    np.testing.assert_allclose(P[1, 1], [0.1, 0.0, 0.9, 0.0])
    np.testing.assert_allclose(P[0, 0], [0.9, 0.1, 0.0, 0.0])  # the end holds
    np.testing.assert_allclose(R[0], [0.1, 0.9])  # from 0, state 1 (rewarded) is reached with 0.1 going left, 0.9 right
