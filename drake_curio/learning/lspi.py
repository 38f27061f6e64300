"""Least-Squares Policy Iteration (Lagoudakis and Parr, 2003), model-based
and sample-based.

Seed 002 Secs. 5.2-5.3 learns every policy -- Curious Dr. MISFA's internal
policy, the exploratory options' LSPI-Exploration and the target options --
by *model-based* LSPI over an estimated transition model P(s' | s, a) and
reward R(s, a).  Policy iteration alternates

* evaluation, LSTD-Q: the weights w of Q(s, a) = phi(s, a) . w solve
  A w = b with A = sum phi(s, a) (phi(s, a) - gamma phi'(s, a))^T and
  b = sum phi(s, a) r, where phi'(s, a) is the next state's feature under
  the current policy -- its expectation sum_s' P(s' | s, a) phi(s', pi(s'))
  over the model for every (s, a) (model-based), or the one observed
  next state of each sample (s, a, r, s') (sample-based);
* improvement: pi(s) = argmax_a Q(s, a).  The current action is kept
  wherever it is within a rounding tolerance of the best, otherwise the
  lowest best action is taken, so that rounding in the evaluation cannot
  make the iteration cycle between policies of equal value (one did, to
  ``max_iterations``, on a 200-state model of seed 002's cup world);

until the policy repeats.  With tabular features (one per (s, a), the
default) model-based LSPI is exact policy iteration, and its evaluation
is done over states rather than state-action features: V solves
(I - gamma P_pi) V = R_pi and Q = R + gamma P V, the same weights as
LSTD-Q's (S A) x (S A) system at an S x S solve.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

Features = Callable[[int, int], np.ndarray]
"""phi(s, a) -> feature vector."""


def tabular(n_states: int, n_actions: int) -> Features:
    """One feature per (state, action)."""
    def phi(s: int, a: int) -> np.ndarray:
        out = np.zeros(n_states * n_actions)
        out[s * n_actions + a] = 1.0
        return out

    return phi


def _greedy(Q: np.ndarray) -> np.ndarray:
    return np.argmax(Q, axis=1)


def _improved(Q: np.ndarray, policy: np.ndarray) -> np.ndarray:
    """The greedy policy of Q, keeping ``policy``'s action wherever it is
    within a rounding tolerance of the best (module docstring)."""
    tolerance = 1e-9 * max(1.0, float(np.abs(Q).max()))
    best = Q.max(axis=1)
    kept = Q[np.arange(len(policy)), policy] >= best - tolerance
    return np.where(kept, policy, np.argmax(Q >= best[:, None] - tolerance, axis=1))


def q_tabular(P: np.ndarray, R: np.ndarray, policy: np.ndarray, gamma: float) -> np.ndarray:
    """Q (S, A) of ``policy`` under the model P (S, A, S) and R (S, A),
    exactly: V = (I - gamma P_pi)^-1 R_pi, Q = R + gamma P V."""
    S = R.shape[0]
    rows = np.arange(S)
    V = np.linalg.solve(np.eye(S) - gamma * P[rows, policy], R[rows, policy])
    return R + gamma * P @ V


def _table(phi: Features, n_states: int, n_actions: int) -> np.ndarray:
    """phi for every (s, a): (S, A, k)."""
    return np.array([[phi(s, a) for a in range(n_actions)] for s in range(n_states)])


def lstdq_model(P: np.ndarray, R: np.ndarray, policy: np.ndarray, gamma: float, Phi: np.ndarray,
                ridge: float = 1e-9) -> np.ndarray:
    """LSTD-Q weights of ``policy`` under the model P (S, A, S) and R (S, A),
    every (state, action) weighted alike; Phi (S, A, k)."""
    S, A, k = Phi.shape
    next_features = Phi[np.arange(S), policy]  # phi(s', pi(s')) (S, k)
    expected = P.reshape(S * A, S) @ next_features  # sum_s' P phi(s', pi(s')) (S*A, k)
    X = Phi.reshape(S * A, k)
    M = X.T @ (X - gamma * expected) + ridge * np.eye(k)
    return np.linalg.solve(M, X.T @ R.reshape(S * A))


def lspi_model(P, R, gamma: float, phi: Features | None = None, policy=None, max_iterations: int = 100):
    """Model-based LSPI (module docstring).  Returns (policy (S,), Q (S, A),
    iterations)."""
    P, R = np.asarray(P, dtype=float), np.asarray(R, dtype=float)
    S, A = R.shape
    if P.shape != (S, A, S):
        raise ValueError(f"lspi_model: P has shape {P.shape}, expected ({S}, {A}, {S}) for R {R.shape}")
    if not 0 <= gamma < 1:
        raise ValueError(f"lspi_model: gamma={gamma}; must be in [0, 1)")
    if phi is None:
        def evaluate(policy):
            return q_tabular(P, R, policy, gamma)
    else:
        Phi = _table(phi, S, A)

        def evaluate(policy):
            return Phi @ lstdq_model(P, R, policy, gamma, Phi)
    policy = np.zeros(S, dtype=int) if policy is None else np.asarray(policy, dtype=int)
    for iteration in range(1, max_iterations + 1):
        Q = evaluate(policy)
        improved = _improved(Q, policy)
        if np.array_equal(improved, policy):
            return policy, Q, iteration
        policy = improved
    return policy, evaluate(policy), max_iterations


def lspi_samples(samples, n_states: int, n_actions: int, gamma: float, phi: Features | None = None,
                 max_iterations: int = 100, ridge: float = 1e-6):
    """Sample-based LSPI on (s, a, r, s') tuples.  Returns (policy, Q, iterations)."""
    samples = list(samples)
    if not samples:
        raise ValueError("lspi_samples: no samples")
    Phi = _table(phi or tabular(n_states, n_actions), n_states, n_actions)
    s, a, r, s_next = (np.array([x[i] for x in samples]) for i in range(4))
    X = Phi[s.astype(int), a.astype(int)]
    policy = np.zeros(n_states, dtype=int)
    k = Phi.shape[2]
    for iteration in range(1, max_iterations + 1):
        nxt = Phi[s_next.astype(int), policy[s_next.astype(int)]]
        w = np.linalg.solve(X.T @ (X - gamma * nxt) + ridge * np.eye(k), X.T @ r.astype(float))
        Q = Phi @ w
        improved = _improved(Q, policy)
        if np.array_equal(improved, policy):
            return policy, Q, iteration
        policy = improved
    return policy, Q, max_iterations


def value_iteration(P, R, gamma: float, tolerance: float = 1e-12, max_iterations: int = 100_000):
    """The optimal (policy, Q) of the model, for checking LSPI."""
    P, R = np.asarray(P, dtype=float), np.asarray(R, dtype=float)
    V = np.zeros(R.shape[0])
    for _ in range(max_iterations):
        Q = R + gamma * P @ V
        V_new = Q.max(axis=1)
        if np.max(np.abs(V_new - V)) < tolerance:
            break
        V = V_new
    return _greedy(Q), Q


def chain_walk(n: int, rewarded, slip: float = 0.1):
    """The chain walk of Lagoudakis and Parr (2003, Sec. 9.1): states 0..n-1,
    actions 0 = left, 1 = right, which move one state that way with
    probability 1 - slip and the other way with probability slip (the ends
    hold); reward 1 for arriving in a ``rewarded`` state.  Returns (P, R)
    with R(s, a) the expected reward of the step."""
    P = np.zeros((n, 2, n))
    for s in range(n):
        left, right = max(s - 1, 0), min(s + 1, n - 1)
        P[s, 0, left] += 1 - slip
        P[s, 0, right] += slip
        P[s, 1, right] += 1 - slip
        P[s, 1, left] += slip
    reward = np.zeros(n)
    reward[list(rewarded)] = 1.0
    return P, P @ reward
