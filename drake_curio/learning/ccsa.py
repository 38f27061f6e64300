"""Continual Curiosity-driven Skill Acquisition (CCSA, seed 002 Sec. 5,
Figs. 2 and 6): Curious Dr. MISFA choosing among exploratory options, a
target option for every abstraction it freezes, and the two reuse options
each target option adds.

One action step at a time (:meth:`CcsaAgent.act`, :meth:`CcsaAgent.observe`):

* the exploratory option Curious Dr. MISFA chose runs for ``tau`` steps
  (its termination, Sec. 5.1); its observations x(t), with the abstracted
  state s^Phi of each, then go to Curious Dr. MISFA as one iteration
  (gating, training of the adaptive module, curiosity reward, freezing);
* options act on the augmented state: s^Phi and the discretised output
  (-1 / +1) of every frozen abstraction (Sec. 5.3: the initiation set is
  the product state space), so each freeze doubles the state space and
  options made before it keep their own (smaller) state space;
* the first exploratory option O^e_1 is, with ``first_option=
  "lspi-exploration"``, LSPI-Exploration over s^Phi (Sec. 5.1: a random
  walk until an abstraction predicts the observations, then an LSPI
  policy seeking estimation error), or, with ``"random-walk"``, a random
  walk throughout, as Sec. 6 defines the experiment's one input option
  ("O^e = {O^e_1}, which is a random-walk in the [robot]'s abstracted-state
  space"; Sec. 6.2: executing it after the topple abstraction is frozen,
  "the cup gets toppled in the process");
* a new frozen abstraction gets a :class:`~.options.TargetOption`, whose
  models every later step feeds (y from the abstraction before and after
  the step) and which is solved at the end of each option execution.  Its
  transition model starts from every move seen so far between abstracted
  states (counted from the first step, "continually estimated", Sec. 5.3),
  the feature states held.  Alg. 2 (l. 10-20) learns it before anything
  else: from the freeze, Curious Dr. MISFA's internal policy is held and
  its iterations (gating, training, curiosity reward) wait while the
  exploratory options run and feed the target option's models; once they
  are stable the target option is made, with a policy-chunk-and-explore
  and a biased-initialisation-and-explore option (new streams for Curious
  Dr. MISFA, Sec. 5.4), and Curious Dr. MISFA goes on.  Stable, here: at
  the end of an option execution, the reward and the transition models
  (Frobenius norm) each changed by less than ``stability`` since the end
  of the previous one, and the reward model holds a reward (its largest
  value above 0: the termination state of a target option is where it
  observed the largest reward, and the biased option starts from that
  option's value).  The source tests the change at every step (Alg. 2
  l. 14); one step changes one entry of each model by at most alpha times
  its error, under any delta but the smallest, so a test per step would
  pass at once, before anything is learnt; per option execution is our
  reading.  ``target_option="after-bottleneck"`` also waits until the
  target option has seen its abstraction's feature state change (the
  bottleneck, Sec. 3: a reward model stable before any change knows only
  the drift of the feature with the rest of the scene; measured in seed
  002's world, its results page).  ``target_option="at-freeze"``
  makes the options at the freeze from the models so far, as before.

An external reward (Sec. 6.3: dropping the cup at a target node), given to
:meth:`CcsaAgent.observe`, is added to the exploratory options' reward, so
an option that reaches it learns to reach it again.  ``curiosity=False`` is
the agent without intrinsic motivation the source compares with: no
Curious Dr. MISFA (no abstraction is learnt, so no target or reuse option
is made), one exploratory option over s^Phi whose reward is the external
reward alone, without novelty bonus.  Each option execution it exploits
with probability 1 - epsilon (epsilon from 1.0, x 0.995 per execution:
Curious Dr. MISFA's schedule, Sec. 6), and then acts by its LSPI policy
where its model leads to a reward (the value there is positive), at random
elsewhere; otherwise it walks at random.

:class:`CcsaStepwise` is the agent on the stepwise interface of
:mod:`~drake_curio.learning.agents`.
"""

from __future__ import annotations

import dataclasses as dc
from typing import TYPE_CHECKING, Callable

import numpy as np

from drake_curio.bounds import bounded, check
from drake_curio.learning.misfa import CuriousDrMisfa, MisfaConfig
from drake_curio.learning.options import (LspiExploration, PolicyChunkAndExplore, RandomWalk, TargetOption,
                                         biased_initial_reward)
from drake_curio.learning.snapshot import rebuild, snapshot

if TYPE_CHECKING:  # the modules are made by the caller; importing IncSFA here would cost scikit-learn's import
    from drake_curio.learning.abstraction import AbstractionModule

TARGET_OPTIONS = ("when-stable", "after-bottleneck", "at-freeze")
"""When a frozen abstraction's target option is made (:attr:`CcsaConfig.target_option`)."""

FIRST_OPTIONS = ("lspi-exploration", "random-walk")
"""The first exploratory option's policy (:attr:`CcsaConfig.first_option`)."""


@dc.dataclass(frozen=True)
class CcsaConfig:
    misfa: MisfaConfig = MisfaConfig()
    """Curious Dr. MISFA's parameters; its ``tau`` is each option's duration in steps."""
    alpha: float = 0.1
    """Smoothing of the options' reward estimates (eq. 13)."""
    gamma: float = 0.95
    """Discount of the options' policies (eq. 14)."""
    curiosity: bool = True
    """False: the agent without intrinsic motivation (module docstring)."""
    target_option: str = bounded("when-stable", choices=TARGET_OPTIONS)
    """When a frozen abstraction's target option (and its two reuse options)
    is made: ``when-stable``, seed 002 Alg. 2 l. 10-20 (module docstring),
    ``after-bottleneck``, the same once the option has also seen its
    feature state change, or ``at-freeze``, at once from the models so far
    (the former behaviour, kept so that earlier runs stay reproducible)."""
    first_option: str = bounded("lspi-exploration", choices=FIRST_OPTIONS)
    """The curious agent's first exploratory option (module docstring):
    ``lspi-exploration`` (Sec. 5.1) or ``random-walk`` (Sec. 6).  The agent
    without curiosity keeps its own (LSPI on the external reward)."""
    stability: float | None = None
    """The threshold under which the target option's reward and transition
    models count as stable (Alg. 2 l. 14's delta); None: Curious Dr.
    MISFA's ``delta``, the one delta the source names."""

    def __post_init__(self):
        check(self)
        if self.stability is not None and not self.stability > 0:
            raise ValueError(f"CcsaConfig.stability={self.stability}; must be > 0")


@dc.dataclass
class _Option:
    """An exploratory option and the number of frozen abstractions its state space has."""

    policy: object
    depth: int

    @property
    def exploration(self) -> LspiExploration | None:
        """The option's LSPI-Exploration (a policy-chunk option's exploring
        part); None for a random walk, which learns nothing."""
        if isinstance(self.policy, RandomWalk):
            return None
        return self.policy.exploration if isinstance(self.policy, PolicyChunkAndExplore) else self.policy


def augmented_state(s: int, features, depth: int) -> int:
    """The state index over s^Phi and the first ``depth`` discretised
    features (0 / 1; Sec. 5.3's product state space): s 2^depth + the bits."""
    index = s
    for bit in features[:depth]:
        index = index * 2 + bit
    return index


class CcsaAgent:
    """CCSA over ``n_states`` abstracted states and ``n_actions`` actions;
    ``make_module()`` makes Curious Dr. MISFA's adaptive IncSFA-ROC modules."""

    def __init__(self, n_states: int, n_actions: int, make_module: Callable[[], AbstractionModule],
                 config: CcsaConfig = CcsaConfig(), seed=0):
        self.n_states, self.n_actions, self.config = n_states, n_actions, config
        self.misfa = CuriousDrMisfa(1, make_module, config.misfa, seed=seed)
        bonus = 0.1 if config.curiosity else 0.0
        if config.curiosity and config.first_option == "random-walk":
            first = RandomWalk(n_actions, seed)
        else:
            first = LspiExploration(n_states, n_actions, config.alpha, config.gamma, bonus=bonus, seed=seed)
        self.options = [_Option(first, 0)]
        self.external = 0.0
        """The external reward received so far."""
        self.targets: list[TargetOption] = []
        self.pending: TargetOption | None = None
        """The target option being learnt (Alg. 2 l. 10-20), None when none is."""
        self._models_before: tuple[np.ndarray, np.ndarray] | None = None
        self.moves = np.zeros((n_states, n_actions, n_states))
        """Counts of (s^Phi, a, s^Phi') over every step."""
        self._rng_seed = seed
        self._rng = np.random.default_rng(np.random.SeedSequence(seed).spawn(1)[0])
        self._epsilon, self._exploit = config.misfa.epsilon, False
        self._begin_option()

    # -- the augmented state ----------------------------------------------------
    def features(self, x, s: int) -> list[int]:
        """The discretised output (0 for -1, 1 for +1) of each frozen abstraction for x at s."""
        out = []
        for module, _ in self.misfa.frozen:
            module.step(np.asarray(x, dtype=float), s, False)
            out.append(int(module.output[0] >= 0.0))
        return out

    def novelty(self, x, s: int) -> float:
        """The smallest estimation error of the frozen abstractions for x at s
        (as Curious Dr. MISFA reads a sample's, ``MisfaConfig.sample_error``;
        0 before any is frozen)."""
        return min((self.misfa.sample_error(module, np.asarray(x, dtype=float), s, False)
                    for module, _ in self.misfa.frozen), default=0.0)

    def predictable(self, x, s: int) -> bool:
        """Whether a frozen abstraction predicts x (its estimation error under
        delta); without curiosity, whether this option execution exploits
        and the exploration option's value at s is positive (its model leads
        from s to an external reward)."""
        if not self.config.curiosity:  # exploiting, where its model knows a way to the reward
            return self._exploit and bool(self.options[0].policy.Q[s].max() > 0)
        return bool(self.misfa.frozen) and self.novelty(x, s) < self.config.misfa.delta

    # -- acting and learning ----------------------------------------------------
    def _begin_option(self) -> None:
        if self.config.curiosity:
            self.action, self.stream = self.misfa.choose()
        else:  # epsilon-greedy per option execution, epsilon on Curious Dr. MISFA's schedule (Sec. 6)
            self.action, self.stream = 0, 0
            self._exploit = self._rng.random() >= self._epsilon
            self._epsilon *= self.config.misfa.decay
        self._xs, self._states, self._steps = [], [], 0
        option = self.options[self.stream].policy
        if isinstance(option, PolicyChunkAndExplore):
            option.begin()

    def act(self, s: int, x) -> int:
        """The action for abstracted state s and observation x."""
        option = self.options[self.stream]
        features = self.features(x, s)
        return option.policy.act(augmented_state(s, features, option.depth), self.predictable(x, s))

    def observe(self, s: int, x, a: int, s_next: int, x_next, external: float = 0.0) -> dict | None:
        """The step (s, x) --a--> (s_next, x_next) with its ``external``
        reward; at the end of an option execution, Curious Dr. MISFA's
        iteration record (without curiosity, the options' update only)."""
        before, after = self.features(x, s), self.features(x_next, s_next)
        self.external += float(external)
        reward = float(external) + (self.novelty(x_next, s_next) if self.config.curiosity else 0.0)
        self.moves[s, a, s_next] += 1
        for option in self.options:
            exploration = option.exploration
            if exploration is not None and exploration.n_states == self.n_states * 2 ** option.depth:
                exploration.observe(augmented_state(s, before, option.depth), a,
                                    augmented_state(s_next, after, option.depth), reward)
        for k, target in enumerate(self.targets + ([self.pending] if self.pending is not None else [])):
            module = self.misfa.frozen[k][0]
            module.step(np.asarray(x, dtype=float), s, False)
            y_before = module.output.copy()
            module.step(np.asarray(x_next, dtype=float), s_next, False)
            target.observe(augmented_state(s, before, k + 1), a, augmented_state(s_next, after, k + 1), y_before,
                           module.output)
        if self.config.curiosity:
            self._xs.append(np.asarray(x_next, dtype=float))
            self._states.append(int(s_next))
        self._steps += 1
        if self._steps < self.config.misfa.tau:
            return None
        if self.pending is not None:  # Alg. 2 l. 10-20: the internal policy held, the target option learnt
            record = {"stream": self.stream, "action": self.action, "reward": 0.0, "gated": None, "frozen": False,
                      "target_learning": True}
        elif self.config.curiosity:
            record = self.misfa.observe(self.action, self.stream, np.array(self._xs), np.array(self._states))
        else:
            record = {"stream": self.stream, "action": self.action, "reward": 0.0, "gated": None, "frozen": False}
        for option in self.options:
            if option.exploration is not None:
                option.exploration.solve()
        for target in self.targets:
            target.solve()
        if record["frozen"]:
            self.pending = self._new_target()
            if self.config.target_option == "at-freeze":
                self._add_target()
        elif self.pending is not None and self._stable():
            self._add_target()
            record["target_made"] = True
        self._begin_option()
        return record

    def _new_target(self) -> TargetOption:
        """The target option of the abstraction just frozen, its transition
        model started from the moves seen so far."""
        depth = len(self.misfa.frozen)
        target = TargetOption(self.n_states * 2 ** (depth - 1), 2, self.n_actions, self.config.alpha, self.config.gamma)
        for bits in np.ndindex(*(2,) * depth):  # the moves seen so far, every feature state held
            rows = [augmented_state(s, list(bits), depth) for s in range(self.n_states)]
            target.counts[np.ix_(rows, range(self.n_actions), rows)] += self.moves
        return target

    def _stable(self) -> bool:
        """Whether the pending target option's models are stable (module
        docstring), comparing them with those at the previous option end."""
        target = self.pending
        now = (target.R.copy(), target.transition_model())
        before, self._models_before = self._models_before, now
        if before is None:
            return False
        if self.config.target_option == "after-bottleneck" and not target.feature_changes:
            return False
        delta = self.config.stability if self.config.stability is not None else self.config.misfa.delta
        return (float(np.linalg.norm(now[0] - before[0])) < delta and float(np.linalg.norm(now[1] - before[1])) < delta
                and float(target.R.max()) > 0.0)

    def _add_target(self) -> None:
        """The pending target option made (solved), and its two reuse options."""
        target, self.pending, self._models_before = self.pending, None, None
        depth = len(self.misfa.frozen)
        target.solve()
        self.targets.append(target)
        S = self.n_states * 2 ** depth
        seed = self._rng_seed + 10 * depth
        chunk = PolicyChunkAndExplore(target, LspiExploration(S, self.n_actions, self.config.alpha, self.config.gamma,
                                                              seed=seed))
        biased = LspiExploration(S, self.n_actions, self.config.alpha, self.config.gamma,
                                 initial_reward=biased_initial_reward(target), seed=seed + 1)
        for policy in (chunk, biased):
            self.options.append(_Option(policy, depth))
            self.misfa.add_stream()


class CcsaStepwise:
    """A :class:`CcsaAgent` on the stepwise interface (act / observe,
    :mod:`~drake_curio.learning.agents`).  The sensation is [s^Phi, external
    reward, x]: the abstracted state, the reward the last step earned and
    the observation; the command is [action]; the prediction is [the
    abstracted state the agent's move counts expect next] (the state itself
    for a move never tried).  ``option`` is the option that chose the last
    action; ``last`` Curious Dr. MISFA's record of the last step, None when
    no option ended there.

    ``state()`` is the whole agent as a :func:`~.snapshot.snapshot` (JSON
    values and arrays, no pickle): its IncSFA and ROC modules, options,
    models and generators hold more parts than a hand-written layout would
    be worth keeping in step with, and a checkpoint must restore every one
    of them exactly."""

    def __init__(self, agent: CcsaAgent):
        self.agent, self.last, self.option = agent, None, agent.stream

    def act(self, s):
        state, x = int(s[0]), np.asarray(s[2:])
        self.option = self.agent.stream
        a = self.agent.act(state, x)
        seen = self.agent.moves[state, a]
        expected = int(np.argmax(seen)) if seen.sum() > 0 else state
        return np.array([float(a)]), np.array([float(expected)])

    def observe(self, s, m, s_predicted, s_observed) -> None:
        self.last = self.agent.observe(int(s[0]), np.asarray(s[2:]), int(m[0]), int(s_observed[0]),
                                       np.asarray(s_observed[2:]), external=float(s_observed[1]))

    def state(self) -> tuple[dict, dict[str, np.ndarray]]:
        return snapshot((self.agent, self.last, self.option))

    def restore(self, values: dict, arrays) -> None:
        restored = rebuild(values, arrays)
        if not (isinstance(restored, tuple) and len(restored) == 3 and isinstance(restored[0], CcsaAgent)):
            raise ValueError("the checkpoint's agent is not a CcsaAgent with its last record and option")
        self.agent, self.last, self.option = restored
