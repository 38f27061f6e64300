"""Options over the abstracted-state space (seed 002 Secs. 4, 5.1, 5.3, 5.4).

:class:`RandomWalk`
    the first exploratory option O^e_1: uniformly random actions.
:class:`TargetOption`
    built from a frozen abstraction phi_i (Sec. 5.3).  Its states are the
    product of the abstracted states s^Phi and the abstraction's discretised
    feature states S^Phi_phi (the sign of each output, Sec. 6: two per
    feature).  While an exploratory option runs, the target option estimates
    a transition model P(s' | s, a) from the (s, a, s') it sees (counts; an
    (s, a) never tried stays where it is) and a reward model from the
    variation of the abstraction's output, r(t) = ||y(t) - y(t - 1)||
    (eq. 12), smoothed per (s, a): R(s, a) <- (1 - alpha) R(s, a) + alpha
    r(t) (eq. 13).  Its policy maximises the discounted reward (eq. 14) by
    model-based LSPI; it terminates once it has acted in the state where
    the largest reward max_(s, a) R was observed -- the bottleneck where
    the abstraction's output changes, the subgoal of Sec. 3.

:class:`LspiExploration`
    the error-seeking exploratory option of Sec. 5.1; with a target
    option's value as its initial reward (:func:`biased_initial_reward`) it
    is the *biased initialisation and explore* option of Sec. 5.4.
:class:`PolicyChunkAndExplore`
    the other reuse of Sec. 5.4: a target option's policy, then exploration.

The source gives alpha and gamma only as bounds ("0 < alpha < 1", "a
discount factor close to 1"); the defaults (0.1 and 0.95) are parameters.
"""

from __future__ import annotations

import numpy as np

from drake_curio.learning.lspi import lspi_model


def counted_model(counts: np.ndarray) -> np.ndarray:
    """P(s' | s, a) from transition counts (S, A, S); an (s, a) never
    tried stays where it is."""
    totals = counts.sum(axis=2, keepdims=True)
    P = np.divide(counts, totals, out=np.zeros_like(counts), where=totals > 0)
    s, a = np.nonzero(totals[..., 0] == 0)
    P[s, a, s] = 1.0
    return P


class RandomWalk:
    """Uniformly random actions (the exploratory option O^e_1)."""

    def __init__(self, n_actions: int, seed=0):
        self.n_actions, self.rng = n_actions, np.random.default_rng(seed)

    def act(self, state: int, predictable: bool = False) -> int:
        """A uniformly random action, whatever the state and its predictability."""
        return int(self.rng.integers(self.n_actions))


class TargetOption:
    """The target option of a frozen abstraction (module docstring) over
    ``n_states`` abstracted states x ``feature_states`` discretised feature
    states, ``n_actions`` actions."""

    feature_changes = 0
    """Transitions seen whose discretised feature state changed: the
    bottleneck the option is for (Sec. 3).  A class-level start, so that a
    checkpoint written before it was counted resumes counting from 0."""

    def __init__(self, n_states: int, feature_states: int, n_actions: int, alpha: float = 0.1,
                 gamma: float = 0.95):
        if n_states < 1 or feature_states < 1 or n_actions < 1:
            raise ValueError(f"TargetOption: need positive sizes, got {n_states}, {feature_states}, {n_actions}")
        if not 0 < alpha <= 1 or not 0 <= gamma < 1:
            raise ValueError(f"TargetOption: need 0 < alpha <= 1 and 0 <= gamma < 1, got {alpha}, {gamma}")
        self.n_states, self.feature_states, self.n_actions = n_states, feature_states, n_actions
        self.alpha, self.gamma = alpha, gamma
        S = n_states * feature_states
        self.counts = np.zeros((S, n_actions, S))
        self.R = np.zeros((S, n_actions))
        self.policy = np.zeros(S, dtype=int)

    def state(self, abstracted: int, feature: int) -> int:
        """The product state of abstracted state and feature state."""
        return abstracted * self.feature_states + feature

    def observe(self, s: int, a: int, s_next: int, y_before, y_after) -> float:
        """One transition seen while exploring; returns r(t) of eq. 12."""
        self.counts[s, a, s_next] += 1
        self.feature_changes += s % self.feature_states != s_next % self.feature_states
        r = float(np.linalg.norm(np.asarray(y_after, dtype=float) - np.asarray(y_before, dtype=float)))
        self.R[s, a] = (1 - self.alpha) * self.R[s, a] + self.alpha * r
        return r

    def transition_model(self) -> np.ndarray:
        """P(s' | s, a) from the counts (:func:`counted_model`)."""
        return counted_model(self.counts)

    def solve(self) -> np.ndarray:
        """The policy of eq. 14 by model-based LSPI on the estimated models."""
        self.policy, _, _ = lspi_model(self.transition_model(), self.R, self.gamma, policy=self.policy)
        return self.policy

    @property
    def termination_state(self) -> int:
        """The state of the largest estimated reward."""
        return int(np.unravel_index(np.argmax(self.R), self.R.shape)[0])

    def act(self, s: int) -> int:
        return int(self.policy[s])


class LspiExploration:
    """The error-seeking exploratory option of Sec. 5.1 (Fig. 4), over
    ``n_states`` states and ``n_actions`` actions.  Where the learned
    abstractions predict the observations (some frozen module's estimation
    error under delta: the caller says so with ``predictable``), it acts by
    an LSPI policy on an estimated transition model and a reward that pays
    high estimation error, R(s, a) <- (1 - alpha) R(s, a) + alpha xi, plus
    a novelty bonus, ``bonus`` / sqrt(1 + n(s, a)) for the n(s, a) times a
    pair was tried (Fig. 4 (b): "novelty bonus + CR"; without it a world
    predictable everywhere leaves the greedy policy repeating one action);
    where they do not (the unseen world), it walks at random.

    ``initial_reward`` (S, A) starts R elsewhere than 0: the *biased
    initialisation and explore* option of Sec. 5.4 starts it at a target
    option's normalised value, so that it first explores where that option
    was rewarded."""

    def __init__(self, n_states: int, n_actions: int, alpha: float = 0.1, gamma: float = 0.95,
                 initial_reward=None, bonus: float = 0.1, seed=0):
        if not 0 < alpha <= 1 or not 0 <= gamma < 1:
            raise ValueError(f"LspiExploration: need 0 < alpha <= 1 and 0 <= gamma < 1, got {alpha}, {gamma}")
        if not bonus >= 0:
            raise ValueError(f"LspiExploration: bonus={bonus}; must be >= 0")
        self.n_states, self.n_actions, self.alpha, self.gamma, self.bonus = n_states, n_actions, alpha, gamma, bonus
        self.counts = np.zeros((n_states, n_actions, n_states))
        self.R = np.zeros((n_states, n_actions)) if initial_reward is None else np.array(initial_reward, dtype=float)
        if self.R.shape != (n_states, n_actions):
            raise ValueError(f"LspiExploration: initial_reward has shape {self.R.shape}; expected ({n_states}, {n_actions})")
        self.policy = np.zeros(n_states, dtype=int)
        self.random = RandomWalk(n_actions, seed)
        self.solve()

    def observe(self, s: int, a: int, s_next: int, error: float) -> None:
        self.counts[s, a, s_next] += 1
        self.R[s, a] = (1 - self.alpha) * self.R[s, a] + self.alpha * float(error)

    def model(self) -> tuple[np.ndarray, np.ndarray]:
        """(P, reward) that :meth:`solve` solves: the counted transition
        model (:func:`counted_model`) and R plus the novelty bonus."""
        tried = self.counts.sum(axis=2)
        return counted_model(self.counts), self.R + self.bonus / np.sqrt(1.0 + tried)

    def solve(self) -> np.ndarray:
        self.policy, self.Q, _ = lspi_model(*self.model(), self.gamma, policy=self.policy)
        return self.policy

    def act(self, s: int, predictable: bool) -> int:
        return int(self.policy[s]) if predictable else self.random.act(s)


def biased_initial_reward(option: TargetOption) -> np.ndarray:
    """A target option's Q values scaled to [0, 1]: the initial reward of
    the biased-initialisation-and-explore option (Sec. 5.4)."""
    _, Q, _ = lspi_model(option.transition_model(), option.R, option.gamma, policy=option.policy)
    span = Q.max() - Q.min()
    return (Q - Q.min()) / span if span > 0 else np.zeros_like(Q)


class PolicyChunkAndExplore:
    """The policy-chunk-and-explore option of Sec. 5.4: the target option's
    frozen policy until it terminates (it has acted in its termination
    state), then the exploration policy for the rest of the option."""

    def __init__(self, target: TargetOption, exploration: LspiExploration):
        self.target, self.exploration = target, exploration
        self.chunk_done = False

    def begin(self) -> None:
        self.chunk_done = False

    def act(self, s: int, predictable: bool) -> int:
        if not self.chunk_done:
            if s == self.target.termination_state:
                self.chunk_done = True
            return self.target.act(s)
        return self.exploration.act(s, predictable)
