"""Strategic learners: Random, SAGG-RIAC, Imitation and SGIM-ACTSCL as four
configurations of one :class:`Learner` (seed 001 Sec. II-B and III-E.2; the
strategy layer of seed 000 Alg. IV.1-IV.3).

A learner works in *goal episodes*: it chooses a task space, a strategy and
a goal (Alg. IV.3, Select Label and Strategy), makes ``executions_per_goal``
executions towards it, then records its competence for the goal in the
region tree of that task space (Alg. IV.2, Goal Interest Mapping).  Every
execution goes into the one episodic memory shared by all task spaces.

Strategies
  ``random``      a policy drawn uniformly from [0, 1]^dim;
  ``autonomous``  SAGG-RIAC goal-directed exploration: the nearest-neighbour
                  inverse model's policy first, then Nelder-Mead on a locally
                  weighted forward model around the best policy so far, and
                  with probability ``p_global`` a uniform random policy
                  (seed 003 Sec. III-B.2);
  ``imitation``   ask a teacher for the demonstration closest to the goal in
                  the goal's task space (seed 001 Sec. III-D) and repeat it
                  with small variations theta_d + epsilon (seed 003 Sec. IV-B);
                  the goal becomes the demonstrated outcome omega_d, as seed
                  001 Sec. II-B computes competence "at reaching the goal omega_d".

Choice (seed 000 Alg. IV.3 with SAGG-RIAC's modes): with probability
``p_random`` a random task space, strategy and goal; otherwise a (task space,
region, strategy) drawn with probability proportional to interest - min
interest (interest = competence progress / cost, :mod:`.interest`), the goal
uniform in the region, or with probability ``p_lowest`` near the region's
lowest-competence goal.

Configurations: ``random`` (strategy random only), ``saggriac`` (autonomous
only), ``imitation`` (imitation only, always of one of the least chosen
demonstrations, seed 001 Sec. III-E.2), ``sgim-actscl`` (autonomous and
imitation, chosen by interest).  Values the seeds do not give
(executions_per_goal, p_random, p_lowest, p_global, window, max_goals,
imitation_std) are ours and documented on :class:`LearnerConfig`.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np

from drake_curio.learning.interest import WORST_COMPETENCE, RegionTree, competence
from drake_curio.learning.memory import EpisodicMemory
from drake_curio.learning.models import LocalLinearModel, inverse_nearest, optimise_towards

ALGORITHMS = ("random", "saggriac", "imitation", "sgim-actscl")
STRATEGIES = {
    "random": ("random",),
    "saggriac": ("autonomous",),
    "imitation": ("imitation",),
    "sgim-actscl": ("autonomous", "imitation"),
}


@dc.dataclass(frozen=True)
class LearnerConfig:
    """``executions_per_goal`` 5; ``p_random`` 0.1 (seed 000's p1, value
    lost); ``p_lowest`` 0.1 (SAGG-RIAC's third mode); ``p_global`` 0.2;
    ``window`` 20 goals (zeta, seed 003 eq. 1); ``max_goals`` 40 per region;
    ``imitation_std`` 0.02 (epsilon per policy coordinate); ``costs`` per
    strategy kappa (seed 000 eq. 2; seed 001 gives none, so 1 and 1)."""

    algorithm: str = "sgim-actscl"
    executions_per_goal: int = 5
    p_random: float = 0.1
    p_lowest: float = 0.1
    p_global: float = 0.2
    window: int = 20
    max_goals: int = 40
    imitation_std: float = 0.02
    costs: tuple[tuple[str, float], ...] = (("autonomous", 1.0), ("imitation", 1.0), ("random", 1.0))
    trust_radius: float = 0.05
    nelder_mead_evaluations: int = 150

    def __post_init__(self):
        if self.algorithm not in ALGORITHMS:
            raise ValueError(f"LearnerConfig.algorithm={self.algorithm!r}; allowed: {', '.join(ALGORITHMS)}")
        if self.executions_per_goal < 1:
            raise ValueError(f"LearnerConfig.executions_per_goal={self.executions_per_goal}; must be >= 1")
        for name in ("p_random", "p_lowest", "p_global"):
            if not 0.0 <= getattr(self, name) <= 1.0:
                raise ValueError(f"LearnerConfig.{name}={getattr(self, name)}; must be in [0, 1]")
        if self.window < 2 or self.max_goals < 4:
            raise ValueError(f"LearnerConfig: window={self.window} must be >= 2 and max_goals={self.max_goals} >= 4")
        if not self.imitation_std >= 0 or not self.trust_radius > 0 or self.nelder_mead_evaluations < 1:
            raise ValueError(f"LearnerConfig: need imitation_std >= 0 (got {self.imitation_std}), trust_radius > 0 "
                             f"(got {self.trust_radius}), nelder_mead_evaluations >= 1 (got {self.nelder_mead_evaluations})")
        known = sorted({s for group in STRATEGIES.values() for s in group})
        for strategy, cost in self.costs:
            if strategy not in known:
                raise ValueError(f"LearnerConfig.costs names {strategy!r}, not a strategy; strategies: {', '.join(known)}")
            if not cost > 0:
                raise ValueError(f"LearnerConfig.costs: the cost of {strategy} is {cost}; every cost must be > 0")

    @property
    def strategies(self) -> tuple[str, ...]:
        return STRATEGIES[self.algorithm]

    def cost(self, strategy: str) -> float:
        return dict(self.costs).get(strategy, 1.0)


@dc.dataclass(frozen=True)
class Demonstration:
    theta: np.ndarray
    outcome: dict[str, np.ndarray | None]
    """Task-space vectors of the demonstrated outcome omega_d."""


class Teacher:
    """A demonstrator with a set of (theta_d, omega_d) and a domain of
    expertise (the task spaces its demonstrations are meant for)."""

    def __init__(self, name: str, demonstrations: list[Demonstration], domain: tuple[str, ...]):
        if not demonstrations:
            raise ValueError(f"Teacher {name!r} has no demonstrations")
        self.name, self.demonstrations, self.domain = name, demonstrations, domain

    def closest(self, space: str, goal) -> int:
        """Index of the demonstration whose outcome in ``space`` is closest to ``goal``."""
        best, best_distance = 0, np.inf
        for i, demo in enumerate(self.demonstrations):
            vector = demo.outcome.get(space)
            if vector is not None and (d := np.linalg.norm(vector - goal)) < best_distance:
                best, best_distance = i, d
        return best


@dc.dataclass
class Decision:
    """What to execute next and why."""

    theta: np.ndarray
    strategy: str
    space: str | None
    goal: np.ndarray | None
    goal_episode: int
    execution: int
    demonstration: int | None = None


class Learner:
    """The common interface: :meth:`choose`, :meth:`absorb`, :meth:`interest_map`."""

    def __init__(self, config: LearnerConfig, policy_dim: int, task_dims: dict[str, int],
                 teacher: Teacher | None = None, seed: int | tuple[int, ...] = 0):
        if "imitation" in config.strategies and teacher is None:
            raise ValueError(f"algorithm {config.algorithm!r} needs a teacher")
        self.config, self.policy_dim, self.task_dims, self.teacher = config, policy_dim, dict(task_dims), teacher
        self.rng = np.random.default_rng(seed)
        self.memory = EpisodicMemory(policy_dim, task_dims)
        self.trees = {space: RegionTree(dim, config.max_goals, config.window) for space, dim in task_dims.items()}
        self.demonstration_counts = np.zeros(len(teacher.demonstrations) if teacher else 0, dtype=int)
        self.goal_episodes = 0
        self._current: dict | None = None

    # -- choose ------------------------------------------------------------------
    def choose(self) -> Decision:
        if self._current is None or self._current["done"] >= self.config.executions_per_goal:
            self._current = self._new_goal_episode()
        c = self._current
        theta = self._theta_for(c)
        return Decision(theta, c["strategy"], c["space"], c["goal"], self.goal_episodes, c["done"], c["demonstration"])

    def _new_goal_episode(self) -> dict:
        self.goal_episodes += 1
        strategies, spaces = self.config.strategies, list(self.task_dims)
        if strategies == ("random",):
            return self._episode("random", None, None)
        if strategies == ("imitation",):
            counts = self.demonstration_counts
            least = np.flatnonzero(counts == counts.min())
            demo = int(self.rng.choice(least))
            return self._imitation_episode("omega1" if "omega1" in spaces else spaces[0], demo)
        if self.rng.random() < self.config.p_random:
            space = spaces[self.rng.integers(len(spaces))]
            strategy = strategies[self.rng.integers(len(strategies))]
            goal = self.rng.uniform(size=self.task_dims[space])
        else:
            space, region, strategy = self._draw_by_interest(spaces, strategies)
            goal = self._goal_in(region)
        if strategy == "imitation":
            return self._imitation_episode(space, self.teacher.closest(space, goal))
        return self._episode(strategy, space, goal)

    def _episode(self, strategy, space, goal, demonstration=None) -> dict:
        return {"strategy": strategy, "space": space, "goal": goal, "demonstration": demonstration,
                "done": 0, "best_competence": WORST_COMPETENCE}

    def _imitation_episode(self, space, demo: int) -> dict:
        self.demonstration_counts[demo] += 1
        goal = self.teacher.demonstrations[demo].outcome[space]
        return self._episode("imitation", space, np.asarray(goal, dtype=float), demo)

    def choice_probabilities(self, spaces=None, strategies=None) -> tuple[list[tuple], np.ndarray]:
        """The (task space, region, strategy) options of the interest-driven
        choice and their probabilities: proportional to interest / cost minus
        the minimum over the options (seed 000 Alg. IV.3, eq. 2), uniform
        when every option is at the minimum."""
        spaces = list(self.task_dims) if spaces is None else spaces
        strategies = self.config.strategies if strategies is None else strategies
        options, interests = [], []
        for space in spaces:
            for region in self.trees[space].leaves():
                for strategy in strategies:
                    options.append((space, region, strategy))
                    interests.append(region.interest(strategy, self.config.window, self.config.cost(strategy)))
        interests = np.asarray(interests)
        weights = interests - interests.min()
        p = weights / weights.sum() if weights.sum() > 0 else np.full(len(options), 1.0 / len(options))
        return options, p

    def _draw_by_interest(self, spaces, strategies):
        options, p = self.choice_probabilities(spaces, strategies)
        return options[self.rng.choice(len(options), p=p)]

    def _goal_in(self, region) -> np.ndarray:
        if region.goals and self.rng.random() < self.config.p_lowest:
            lowest = min(region.goals, key=lambda entry: entry[2])[0]
            return np.clip(lowest + self.rng.normal(0, 0.05, size=lowest.size), region.lower, region.upper)
        return self.rng.uniform(region.lower, region.upper)

    def _theta_for(self, c) -> np.ndarray:
        dim = self.policy_dim
        if c["strategy"] == "random":
            return self.rng.uniform(size=dim)
        if c["strategy"] == "imitation":
            theta_d = self.teacher.demonstrations[c["demonstration"]].theta
            if c["done"] == 0:
                return theta_d.copy()
            return np.clip(theta_d + self.rng.normal(0, self.config.imitation_std, size=dim), 0.0, 1.0)
        # autonomous: inverse model first, then local optimisation or global exploration
        if c["done"] > 0 and self.rng.random() < self.config.p_global:
            return self.rng.uniform(size=dim)
        guess = inverse_nearest(self.memory, c["space"], c["goal"])
        if guess is None:
            return self.rng.uniform(size=dim)
        if c["done"] == 0:
            return guess[0]
        model = LocalLinearModel(self.memory, c["space"], guess[0])
        return optimise_towards(model, c["goal"], self.config.trust_radius, self.config.nelder_mead_evaluations)

    # -- absorb ------------------------------------------------------------------
    def absorb(self, decision: Decision, outcome: dict[str, np.ndarray | None]) -> float | None:
        """Store the execution; returns its competence for the goal (None for
        goal-less random executions).  Ends the goal episode after its last
        execution and records the goal's competence in the region tree."""
        self.memory.add(decision.theta, outcome)
        c = self._current
        c["done"] += 1
        value = None
        if decision.space is not None:
            value = competence(decision.goal, outcome.get(decision.space))
            c["best_competence"] = max(c["best_competence"], value)
            if c["done"] >= self.config.executions_per_goal:
                self.trees[decision.space].add(decision.goal, decision.strategy, c["best_competence"])
        return value

    # -- state -------------------------------------------------------------------
    def state(self) -> tuple[dict, dict[str, np.ndarray]]:
        """Everything that changes while learning, as JSON values and numpy
        arrays (a checkpoint writes both; no pickle): the random generator,
        the goal episode under way, the demonstration counts, the region
        trees, and the episodic memory's arrays."""
        current = None
        if self._current is not None:
            c = self._current
            current = {**c, "goal": None if c["goal"] is None else c["goal"].tolist()}
        values = {
            "algorithm": self.config.algorithm,
            "policy_dim": self.policy_dim,
            "task_dims": self.task_dims,
            "rng": self.rng.bit_generator.state,
            "goal_episodes": self.goal_episodes,
            "demonstration_counts": self.demonstration_counts.tolist(),
            "current": current,
            "trees": {space: tree.to_json() for space, tree in self.trees.items()},
        }
        return values, self.memory.to_arrays()

    def restore(self, values: dict, arrays) -> None:
        """Continue from :meth:`state` (of a learner built with the same
        config, dimensions and teacher); a ValueError names what does not match."""
        mine = {"algorithm": self.config.algorithm, "policy_dim": self.policy_dim, "task_dims": self.task_dims}
        for key, expected in mine.items():
            if values[key] != expected:
                raise ValueError(f"learner state: {key} is {values[key]!r}, this learner has {expected!r}")
        if len(values["demonstration_counts"]) != len(self.demonstration_counts):
            raise ValueError(f"learner state: {len(values['demonstration_counts'])} demonstration counts, "
                             f"the teacher has {len(self.demonstration_counts)} demonstrations")
        self.rng.bit_generator.state = values["rng"]
        self.goal_episodes = int(values["goal_episodes"])
        self.demonstration_counts = np.asarray(values["demonstration_counts"], dtype=int)
        current = values["current"]
        if current is not None:
            current = {**current, "goal": None if current["goal"] is None else np.asarray(current["goal"], dtype=float)}
        self._current = current
        self.trees = {space: RegionTree.from_json(values["trees"][space]) for space in self.task_dims}
        self.memory = EpisodicMemory.from_arrays(self.policy_dim, self.task_dims, arrays)

    # -- report ------------------------------------------------------------------
    def interest_map(self) -> dict:
        """Per task space and strategy: the regions' bounds and interest."""
        return {
            space: [
                {"lower": r.lower.tolist(), "upper": r.upper.tolist(), "goals": len(r.goals),
                 **{s: r.interest(s, self.config.window, self.config.cost(s)) for s in self.config.strategies}}
                for r in tree.leaves()
            ]
            for space, tree in self.trees.items()
        }

    def evaluate(self, sets: dict[str, np.ndarray]) -> dict[str, float]:
        """Frozen-learner evaluation (seed 001 Sec. III-E.1): per task space the
        mean distance from each evaluation outcome to the closest outcome
        reached so far (sqrt(dim), the unit cube's diagonal, where none is);
        never changes the learner."""
        errors = {}
        for space, points in sets.items():
            d = self.memory.outcomes[space].nearest_distances(points)
            errors[space] = float(np.mean(np.minimum(d, np.sqrt(self.task_dims[space]))))
        errors["overall"] = float(np.mean([errors[s] for s in sets]))
        return errors
