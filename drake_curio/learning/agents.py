"""The two interfaces of a learning agent, and the stepwise loop.

Episodic agents (seeds 000, 001, 003) choose a whole policy, see its outcome
at the end of the episode and learn from it:

    decision = agent.choose()                  # policy theta (and why: strategy, task space, goal)
    competence = agent.absorb(decision, outcome)

:class:`~drake_curio.learning.sgim.Learner` is one.

Stepwise agents (seeds 002, 004) act at every step on what they sense and
learn from the next sensation -- the interface of the IAC implementation of
seed 004 (Sec. 3.3.1), where the agent holds only the learning algorithm and
the environment holds the body and the world:

    m, s_predicted = agent.act(s)
    agent.observe(s, m, s_predicted, s_observed)

``act`` never changes the agent (its model changes only in ``observe``,
which receives the prediction back: seed 004 Sec. 3.3.1).  Both kinds
expose ``state()`` -> (JSON values, arrays) and ``restore(values, arrays)``
for checkpoints.  A stepwise environment (Sec. 3.3.2) has ``sense() -> s``
and ``act(m)``; :func:`run_stepwise` is the simulation loop of Fig. 3.7.
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

import numpy as np


@runtime_checkable
class EpisodicAgent(Protocol):
    def choose(self) -> Any: ...

    def absorb(self, decision, outcome: dict) -> float | None: ...

    def state(self) -> tuple[dict, dict[str, np.ndarray]]: ...

    def restore(self, values: dict, arrays) -> None: ...


@runtime_checkable
class StepwiseAgent(Protocol):
    def act(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]: ...

    def observe(self, s: np.ndarray, m: np.ndarray, s_predicted: np.ndarray, s_observed: np.ndarray) -> None: ...

    def state(self) -> tuple[dict, dict[str, np.ndarray]]: ...

    def restore(self, values: dict, arrays) -> None: ...


@runtime_checkable
class StepwiseEnvironment(Protocol):
    def sense(self) -> np.ndarray: ...

    def act(self, m: np.ndarray) -> None: ...


def step(agent: StepwiseAgent, environment: StepwiseEnvironment, s: np.ndarray):
    """One step of seed 004 Fig. 3.7 from sensation ``s``: act, sense again,
    observe.  Returns (m, s_predicted, s_observed)."""
    m, s_predicted = agent.act(s)
    environment.act(m)
    s_observed = np.asarray(environment.sense(), dtype=float)
    agent.observe(s, m, s_predicted, s_observed)
    return m, s_predicted, s_observed


def run_stepwise(agent: StepwiseAgent, environment: StepwiseEnvironment, steps: int, record=None) -> np.ndarray:
    """Seed 004 Fig. 3.7: sense, then :func:`step` ``steps`` times;
    ``record(step, s, m, s_predicted, s_observed)`` is called after each.
    Returns the last sensation."""
    s = np.asarray(environment.sense(), dtype=float)
    for index in range(steps):
        m, s_predicted, s_observed = step(agent, environment, s)
        if record is not None:
            record(index, s, m, s_predicted, s_observed)
        s = s_observed
    return s
