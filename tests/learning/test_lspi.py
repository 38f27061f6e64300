"""LSPI on the chain walk of Lagoudakis and Parr (2003) against value iteration."""

import numpy as np
import pytest

from drake_curio.learning.lspi import (chain_walk, lspi_model, lspi_samples, lstdq_model, q_tabular, tabular,
                                      value_iteration)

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
    clear = np.abs(Q_star[:, 1] - Q_star[:, 0]) > 1e-9  # states 9 and 40 of the 50-chain are exact ties
    assert clear.sum() >= n - 2
    np.testing.assert_array_equal(policy[clear], optimal[clear])
    np.testing.assert_allclose(Q, Q_star, atol=1e-6)  # tabular features: exact policy iteration
    np.testing.assert_allclose(policy_value(P, R, policy, 0.9), Q_star.max(axis=1), atol=1e-6)
    assert iterations < 20


def random_model(S: int, A: int, seed: int, tried: float = 0.5):
    """A model as the options estimate one: counts on a share ``tried`` of
    the (s, a), an untried pair staying where it is, rewards on the tried."""
    rng = np.random.default_rng(seed)
    counts = rng.poisson(0.05, (S, A, S)) * (rng.random((S, A, 1)) < tried)
    totals = counts.sum(axis=2, keepdims=True)
    P = np.divide(counts, totals, out=np.zeros((S, A, S)), where=totals > 0)
    s, a = np.nonzero(totals[..., 0] == 0)
    P[s, a, s] = 1.0
    return P, rng.random((S, A)) ** 8 * (totals[..., 0] > 0)


@pytest.mark.parametrize("seed", range(3))
def test_the_tabular_evaluation_is_lstdq_with_tabular_features(seed):
    P, R = random_model(60, 6, seed)
    policy = np.random.default_rng(seed).integers(6, size=60)
    Phi = np.array([[tabular(60, 6)(s, a) for a in range(6)] for s in range(60)])
    np.testing.assert_allclose(q_tabular(P, R, policy, 0.95), Phi @ lstdq_model(P, R, policy, 0.95, Phi),
                               atol=1e-6)
    fast, Q_fast, _ = lspi_model(P, R, 0.95)
    slow, Q_slow, _ = lspi_model(P, R, 0.95, phi=tabular(60, 6))
    np.testing.assert_allclose(Q_fast, Q_slow, atol=1e-6)
    _, Q_star = value_iteration(P, R, 0.95)
    np.testing.assert_allclose(policy_value(P, R, fast, 0.95), Q_star.max(axis=1), atol=1e-6)


def test_policy_iteration_ends_on_a_model_full_of_ties_and_keeps_the_tied_action():
    P, R = random_model(200, 6, 7, tried=0.2)  # most pairs untried: their Q values tie exactly
    start = np.full(200, 5)
    policy, Q, iterations = lspi_model(P, R, 0.95, policy=start)
    assert iterations < 20
    rows = np.arange(200)
    np.testing.assert_allclose(Q[rows, policy], Q.max(axis=1), atol=1e-9)  # greedy
    tied = np.isclose(Q[:, 5], Q.max(axis=1), atol=1e-12, rtol=0)
    assert tied.sum() > 20 and np.all(policy[tied] == 5)  # a tied start action is kept, not moved to 0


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
