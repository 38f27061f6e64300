"""Strategic learners: Random, SAGG-RIAC, random goal babbling, Imitation and
SGIM-ACTSCL as configurations of one :class:`~drake_curio.learning.sgim.Learner` (seed 001 Sec. II-B
and III-E.2; the strategy layer of seed 000 Alg. IV.1-IV.3).

A learner works in *goal episodes*: it chooses a task space, a strategy and
a goal (Alg. IV.3, Select Label and Strategy), makes ``executions_per_goal``
executions towards it, then records its competence for the goal in the
region tree of that task space (Alg. IV.2, Goal Interest Mapping).  Every
execution goes into the one episodic memory shared by all task spaces.

Strategies are objects (:mod:`.strategies`: random, autonomous, imitation),
so are the rules that choose a goal episode (:mod:`.choice`), and
algorithms are presets of them (:data:`.strategies.PRESETS`).  Policies,
goals and outcomes are given and returned in each space's own units
(:mod:`.spaces`); the learner works in their unit cubes.

Choice (seed 000 Alg. IV.3 with SAGG-RIAC's modes): with probability
``p_random`` a random task space, strategy and goal; otherwise an *option*,
a (task space, strategy) pair, then a region of that space, then a goal:

1. an option not yet tried twice (its interest is undefined before) is
   taken first, uniformly among such options;
2. otherwise the option is drawn with probability proportional to its
   interest - the minimum over the options (interest = competence progress
   over the option's most recent goals / cost, :mod:`.interest`), uniformly
   when all are equal;
3. the region of the option's space is drawn the same way from the regions'
   interests for the option's strategy (SAGG-RIAC's region choice);
4. the goal is uniform in the region or, with probability ``p_lowest``, near
   the region's lowest-competence goal, kept inside the region.

Seed 001 does not give these mechanics; its Figs. 7-8 show the choice
moving from imitation to autonomy and from Omega_1 to Omega_3.  Drawing
option and region in one step over (space, region, strategy) triples, as a
reading of Alg. IV.3 would, lets the number of regions buy probability: a
space whose tree has split more gets more of the draw for it, and the first
option to collect two goals takes most later choices (measured in
docs/results).

With the choice ``greatest-interest`` (seed 000 Alg. IV.3 as written:
"(b, sigma) <- argmax_{n, sigma} P_n(sigma)", P_n the interests minus
their minimum over their sum, which orders the options as the interests
do), the option and the region are chosen together: the (task space,
region, strategy) triple of greatest interest / cost, ties broken
uniformly, after every triple has been tried ``min_tries`` times.

A run may open with fixed goal episodes before any choice (``opening``):
every label of the discrete task spaces once, in order, with one strategy
(seed 000 Sec. V-B: "the human first presents and labels each of the
objects one by one").  Each goal episode records how it was chosen
(``chosen``: ``opening``, ``random`` for the random mode, ``interest``,
else the choice rule's name), and so does each execution's log line.

A discrete task space (:class:`.spaces.Discrete`, seed 000's objects) has
one region per label (:meth:`.interest.RegionTree.per_label`), never
split; a goal there is a label.  A task space may come with a *task model*
(``models``): the learner's model of that space's outcomes which judges
competence itself (seed 000's recogniser: gamma of the view for the
object b_g) instead of the distance of seed 001 Sec. II-A; it observes the
outcome before the memory stores it, and its state goes into the
learner's (:class:`TaskModel`).

Configurations (presets): ``random`` (strategy random only), ``saggriac``
(autonomous only), ``random-goal`` (autonomous towards uniform goals: random
goal babbling), ``imitation`` (imitation only, always of one of the least
chosen demonstrations, seed 001 Sec. III-E.2), ``sgim-actscl`` (autonomous
and imitation, chosen by interest).  A teacher with a schedule adds its own
demonstrations to any of them (seed 003).  Values the seeds do not give
(executions_per_goal, p_random, p_lowest, p_global, window, max_goals,
imitation_std) are ours and documented on :class:`LearnerConfig`.
"""

from __future__ import annotations

import dataclasses as dc
from typing import Any, ClassVar, Protocol

import numpy as np

from drake_curio.bounds import bounded, check
from drake_curio.learning.choice import CHOICE_RULES, MIN_TRIES
from drake_curio.learning.interest import WORST_COMPETENCE, RegionTree, competence
from drake_curio.learning.memory import EpisodicMemory
from drake_curio.learning.models import inverse_nearest
from drake_curio.learning.presets import AgentConfig
from drake_curio.learning.spaces import Discrete, Space, as_space
from drake_curio.learning.strategies import PRESETS, STRATEGIES, Imitation, Preset
from drake_curio.learning.teacher import Demonstration, Schedule, Teacher, closest, demonstration_tiles  # noqa: F401 (Demonstration, Teacher: the learner's inputs)


OPTIMISERS = ("gaussian", "trust-region", "nelder-mead")
IMITATION_GOALS = ("demonstrated", "requested")


@dc.dataclass(frozen=True)
class LearnerConfig(AgentConfig):
    """``executions_per_goal`` 5; ``p_random`` 0.1 (seed 000's p1, value
    lost); ``p_lowest`` 0.1 (SAGG-RIAC's third mode); ``p_global`` 0.2;
    ``window`` 20 goals (zeta, seed 003 eq. 1); ``max_goals`` 40 per region;
    ``imitation_std`` 0.02 (epsilon per policy coordinate); ``costs`` per
    strategy kappa (seed 000 eq. 2; seed 001 gives none, so 1 and 1)."""

    algorithm: str = "sgim-actscl"
    executions_per_goal: int = bounded(5, ge=1)
    p_random: float = bounded(0.1, ge=0, le=1)
    p_lowest: float = bounded(0.1, ge=0, le=1)
    p_global: float = bounded(0.2, ge=0, le=1)
    window: int = bounded(20, ge=2)
    max_goals: int = bounded(40, ge=4)
    imitation_std: float = bounded(0.02, ge=0)
    costs: tuple[tuple[str, float], ...] = (("autonomous", 1.0), ("imitation", 1.0), ("random", 1.0))
    trust_radius: float = bounded(0.05, gt=0)
    nelder_mead_evaluations: int = bounded(150, ge=1)
    optimiser: str = bounded("gaussian", choices=OPTIMISERS)
    """How the autonomous strategy explores from the stored policy whose
    outcome is nearest the goal (:class:`.strategies.AutonomousExploration`):
    ``gaussian``, that policy perturbed by N(0, exploration_std^2) in every
    coordinate of the unit cube, reflected into it (the reference library's
    goal babbling, explauto's ``sigma_explo_ratio``); ``trust-region``, the
    local linear model's least-squares step within ``trust_radius``, in
    closed form (:mod:`.models`); ``nelder-mead``, Nelder-Mead on the local
    linear model within the trust region (seed 003 Sec. III-B.2).  The
    default is chosen on held-out runs of the planar arm (3, 7 and 15
    joints, noise 0 and 0.02, seeds 100-104, another draw of the goals;
    docs/results/planar-arm-peers.md): at 5000 executions its error on goals
    spread over the reachable area is 12-24 % below the trust-region step's
    without noise and 3-15 % below at noise 0.02, at half its cost.  Seed
    003's experiment keeps Nelder-Mead (the two are equal there within the
    spread of 3 seeds)."""
    exploration_std: float = bounded(0.15, gt=0, le=1, unit="a share of each policy coordinate's range")
    """The ``gaussian`` optimiser's standard deviation, a share of each
    policy coordinate's range.  The reference library's default is 0.1;
    0.15 is chosen on the held-out planar-arm runs (seeds 100-104, another
    draw of the goals; docs/results/planar-arm-peers.md), where it is at or
    below 0.05, 0.1 and 0.2 on 5 of the 6 arms and noise levels."""
    imitation_goal: str = bounded("requested", choices=IMITATION_GOALS)
    """What an imitation episode's competence is measured against:
    ``demonstrated``, the demonstrated outcome omega_d in the requested space
    (one reading of seed 001 Sec. II-B: "its competence at reaching the goal
    omega_d"), or ``requested``, the goal the learner asked the teacher for
    (the other).  ``requested`` is the default: a demonstration measured at
    its own outcome is reached as well in every space that outcome lies in,
    so the teacher looks as good outside its domain as inside it; against
    the requested goal, seed 001's learner chose imitation most in the
    teacher's domain in 5 of 10 runs, against 2 of 10
    (docs/results, the choice of seed 001's learner)."""
    min_region_width: float = bounded(0.02, ge=0, lt=0.5)
    """No region of a task space is cut narrower than this share of the
    space along an axis (:class:`.interest.RegionTree`)."""
    min_tries: int = bounded(MIN_TRIES, ge=0, le=100)
    """Goals each option (``interest``) or triple (``greatest-interest``) is tried with, uniformly among the
    untried, before interest chooses; 0: interest from the first choice, an option without competences at
    interest 0."""
    opening: str = ""
    """A strategy (one of the preset's, checked in ``__post_init__`` as the algorithm is): the run opens
    with one goal episode of it per label of each discrete task space, in order, before any choice (module
    docstring); empty: none."""

    presets: ClassVar[dict[str, Preset]] = PRESETS
    """The algorithm names this configuration knows (an experiment's own
    configuration may name its own presets: seed 000's ``random``)."""

    def __post_init__(self):
        self.check_algorithm()
        check(self)
        known = sorted(STRATEGIES)
        for strategy, cost in self.costs:
            if strategy not in known:
                raise ValueError(f"LearnerConfig.costs names {strategy!r}, not a strategy; strategies: {', '.join(known)}")
            if not cost > 0:
                raise ValueError(f"LearnerConfig.costs: the cost of {strategy} is {cost}; every cost must be > 0")
        if self.opening and self.opening not in self.strategies:
            raise ValueError(f"LearnerConfig.opening={self.opening!r} is not a strategy of {self.algorithm!r}: "
                             f"{', '.join(self.strategies)}")

    @property
    def strategies(self) -> tuple[str, ...]:
        return self.preset.strategies

    def cost(self, strategy: str) -> float:
        return dict(self.costs).get(strategy, 1.0)


@dc.dataclass
class Decision:
    """What to execute next and why: ``theta`` in the policy space's units,
    ``goal`` in its task space's (None for goal-less strategies)."""

    theta: np.ndarray
    strategy: str
    space: str | None
    goal: np.ndarray | None
    goal_episode: int
    execution: int
    demonstration: int | None = None
    chosen: str = ""
    """How the goal episode was chosen (:attr:`GoalEpisode.chosen`)."""

    def log_fields(self) -> dict:
        """The decision as its run's log line records it (theta exact: a
        replay executes it again, docs/results/fishing-rod.md: sensitivity)."""
        goal = self.goal if self.goal is None or isinstance(self.goal, str) else np.round(self.goal, 6).tolist()
        return {"goal_episode": self.goal_episode, "execution": self.execution, "strategy": self.strategy,
                "task_space": self.space, "goal": goal, "demonstration": self.demonstration, "chosen": self.chosen,
                "theta": np.asarray(self.theta, dtype=float).tolist()}

    @classmethod
    def from_log(cls, record: dict) -> "Decision":
        """The decision a log line records (:meth:`log_fields`; a random
        run's line, which has theta only: a random policy)."""
        goal = record.get("goal")
        return cls(theta=np.asarray(record["theta"], dtype=float), strategy=record.get("strategy", "random"),
                   space=record.get("task_space"),
                   goal=goal if goal is None or isinstance(goal, str) else np.asarray(goal),
                   goal_episode=record.get("goal_episode", record["episode"]), execution=record.get("execution", 0),
                   demonstration=record.get("demonstration"), chosen=record.get("chosen", ""))


@dc.dataclass
class GoalEpisode:
    """A goal episode under way (seed 000 Alg. IV.1's inner loop): its
    strategy, task space and goal (unit cube; None without a goal), the
    demonstration it takes, the executions done and the best competence
    reached so far (what the region tree records at its end)."""

    strategy: str
    space: str | None
    goal: np.ndarray | None
    demonstration: int | None = None
    done: int = 0
    best_competence: float = WORST_COMPETENCE
    shown: bool | None = None
    """True: the teacher shows its demonstration now (an observer stores it);
    False: the learner recalls the latest one; None: not a scheduled
    demonstration (an imitation asked for repeats the demonstration first)."""
    chosen: str = ""
    """How it was chosen: ``opening``, ``random`` (the random mode), ``interest``, else the choice rule's name."""

    def to_json(self) -> dict:
        values = {"strategy": self.strategy, "space": self.space,
                  "goal": None if self.goal is None else self.goal.tolist(), "demonstration": self.demonstration,
                  "done": self.done, "best_competence": self.best_competence, "chosen": self.chosen}
        return values if self.shown is None else {**values, "shown": self.shown}

    @staticmethod
    def from_json(values: dict) -> "GoalEpisode":
        goal = values["goal"]
        return GoalEpisode(values["strategy"], values["space"], None if goal is None else np.asarray(goal, dtype=float),
                           values["demonstration"], int(values["done"]), float(values["best_competence"]),
                           values.get("shown"), values.get("chosen", ""))


class TaskModel(Protocol):
    """A learner's model of one task space's outcomes that judges competence
    (module docstring).  ``observe(goal, outcome)``: the competence of the
    outcome for ``goal`` (the space's units; None when the execution had no
    goal there), learning from it, and the outcome as the memory stores it
    (the space's units, None for nothing reached); ``state`` / ``restore``
    as the learner's."""

    def observe(self, goal, outcome) -> tuple[float, Any]: ...

    def state(self) -> tuple[dict, dict[str, np.ndarray]]: ...

    def restore(self, values: dict, arrays) -> None: ...


def _above_minimum(interests: np.ndarray) -> np.ndarray:
    """Probabilities proportional to ``interests`` minus their minimum;
    uniform when all are equal (seed 000 Alg. IV.3)."""
    weights = interests - interests.min()
    total = weights.sum()
    return weights / total if total > 0 else np.full(len(interests), 1.0 / len(interests))


class _Constant(tuple):
    """Never changed after construction, so shared by deep copies of the
    learner (Drake copies it at every controller event)."""

    def __deepcopy__(self, memo):
        return self


def _read_only(array) -> np.ndarray:
    array = np.array(array, dtype=float)
    array.flags.writeable = False
    return array


class Learner:
    """The episodic interface: :meth:`choose`, :meth:`absorb`,
    :meth:`best_policy`, :meth:`interest_map`, :meth:`evaluate`,
    :meth:`state` / :meth:`restore`.

    ``policy_space`` and each of ``task_spaces`` are :mod:`.spaces` (an
    integer n stands for [0, 1]^n); every outcome passed to :meth:`absorb` is
    a dict over the task spaces of a value in that space or None (nothing
    reached there)."""

    def __init__(self, config: LearnerConfig, policy_space: Space | int, task_spaces: dict[str, Space | int],
                 teacher: Teacher | None = None, seed: int | tuple[int, ...] = 0,
                 models: dict[str, TaskModel] | None = None):
        if "imitation" in config.strategies and teacher is None:
            raise ValueError(f"algorithm {config.algorithm!r} needs a teacher")
        self.config, self.teacher = config, teacher
        self.policy_space = as_space(policy_space)
        self.task_spaces = {name: as_space(space) for name, space in task_spaces.items()}
        if teacher is not None and (unknown := sorted(set(teacher.domain) - set(self.task_spaces))):
            raise ValueError(f"teacher {teacher.name!r}: domain names unknown task spaces {unknown}")
        self.policy_dim = self.policy_space.dim
        self.task_dims = {name: space.dim for name, space in self.task_spaces.items()}
        scheduled = teacher is not None and teacher.schedule is not None
        social = config.preset.social
        names = config.strategies + ((social,) if scheduled and social not in config.strategies else ())
        if CHOICE_RULES[config.preset.choice].needs_schedule and not (scheduled and teacher.start == 0):
            raise ValueError(f"algorithm {config.algorithm!r} needs a teacher that demonstrates on a schedule "
                             f"from the first execution (start=0): it repeats the latest demonstration")
        self.strategies = {name: STRATEGIES[name].from_config(config) for name in names}
        self.rng = np.random.default_rng(seed)
        self.memory = EpisodicMemory(self.policy_dim, self.task_dims)
        self.models = dict(models or {})
        if unknown := sorted(set(self.models) - set(self.task_spaces)):
            raise ValueError(f"task models for unknown task spaces {unknown}; task spaces: {', '.join(self.task_spaces)}")
        self.trees = {space: self._new_tree(space) for space in self.task_dims}
        self._demonstrations = _Constant(self._to_unit_demonstration(d) for d in (teacher.demonstrations if teacher else ()))
        self.demonstration_counts = np.zeros(len(self._demonstrations), dtype=int)
        self.goal_episodes = 0
        self.executions = 0
        self._current: GoalEpisode | None = None
        self.schedule = Schedule(teacher, self._demonstrations) if scheduled else None
        """The teacher's own demonstrations, when it has a schedule (:class:`.teacher.Schedule`)."""

    def _new_tree(self, space: str) -> RegionTree:
        if isinstance(self.task_spaces[space], Discrete):
            return RegionTree.per_label(self.task_dims[space], self.config.window)
        return RegionTree(self.task_dims[space], self.config.max_goals, self.config.window,
                          min_width=self.config.min_region_width)

    # -- units -------------------------------------------------------------------
    def _to_unit_demonstration(self, demo: Demonstration):
        outcome = self._unit_outcome(demo.outcome)
        outcome = {space: None if value is None else _read_only(value) for space, value in outcome.items()}
        return _read_only(self.policy_space.to_unit(demo.theta)), outcome

    def _unit_outcome(self, outcome: dict) -> dict:
        """Every task space's outcome in its unit cube (None where nothing was reached)."""
        return {space: None if outcome.get(space) is None else self.task_spaces[space].to_unit(outcome[space])
                for space in self.task_spaces}

    def demonstration_theta(self, demo: int) -> np.ndarray:
        """Demonstration ``demo``'s policy, unit cube."""
        return self._demonstrations[demo][0]

    def demonstration_outcome(self, demo: int, space: str) -> np.ndarray | None:
        """Demonstration ``demo``'s outcome in ``space``, unit cube."""
        outcome = self._demonstrations[demo][1][space]
        return None if outcome is None else np.asarray(outcome, dtype=float)

    def closest_demonstration(self, space: str, goal) -> int:
        """The teacher's answer to a request for ``goal`` in ``space`` (unit
        cube): :func:`.teacher.closest`."""
        return closest(self._demonstrations, space, goal)

    # -- choose ------------------------------------------------------------------
    def choose(self) -> Decision:
        if self._current is None or self._current.done >= self.config.executions_per_goal:
            self._current = self._new_goal_episode()
        c = self._current
        theta = self.strategies[c.strategy].propose(self, c, self.rng)
        goal = None if c.goal is None else self.task_spaces[c.space].from_unit(c.goal)
        return Decision(self.policy_space.from_unit(theta), c.strategy, c.space, goal, self.goal_episodes,
                        c.done, c.demonstration, c.chosen)

    def _new_goal_episode(self) -> GoalEpisode:
        self.goal_episodes += 1
        opening = self.opening()
        if self.goal_episodes <= len(opening):
            space, label = opening[self.goal_episodes - 1]
            episode = self._begun(self.config.opening, space, np.eye(self.task_dims[space])[label])
            episode.chosen = "opening"
            return episode
        if self.schedule is not None and self.schedule.due(self.executions):
            demo = self.schedule.demonstrate(self.memory.outcomes[self.teacher.domain[0]].points, self.rng)
            episode = self._imitation_of(demo, self.config.preset.social)
            episode.chosen = "schedule"
            return episode
        rule = CHOICE_RULES[self.config.preset.choice]
        episode = rule.episode(self)
        episode.chosen = episode.chosen or rule.name
        return episode

    def opening(self) -> list[tuple[str, int]]:
        """The (discrete task space, label) of each opening goal episode (``LearnerConfig.opening``)."""
        if not self.config.opening:
            return []
        return [(space, label) for space, tasks in self.task_spaces.items() if isinstance(tasks, Discrete)
                for label in range(self.task_dims[space])]

    def _begun(self, strategy: str, space: str, goal) -> GoalEpisode:
        """A goal episode of ``strategy`` towards ``goal``, begun by the strategy (:meth:`Strategy.begin`)."""
        return self._episode(strategy, space, goal, **self.strategies[strategy].begin(self, space, goal))

    def _window_cost(self, strategy: str) -> tuple[int, float]:
        return self.config.window, self.config.cost(strategy)

    def demonstration_tiles(self) -> np.ndarray:
        """Each demonstration's tile in the teacher's first space (:func:`.teacher.demonstration_tiles`)."""
        return demonstration_tiles(self.teacher, self._demonstrations)

    def _imitation_of(self, demo: int, strategy: str = "imitation", shown: bool = True) -> GoalEpisode:
        """A goal episode taking demonstration ``demo`` with ``strategy``
        (imitation or observation), measured in the teacher's domain (no goal
        where the demonstration reached nothing there); ``shown``: the teacher
        shows it now (an observer stores it), not the learner recalling it."""
        space = self.teacher.domain[0]
        episode = self._episode(strategy, space, None, **Imitation.demonstrate(self, space, demo))
        if episode.goal is None or not self.strategies[strategy].acts:
            episode.space, episode.goal = None, None  # an observer has no competence to measure
        episode.shown = shown
        return episode

    def _episode(self, strategy, space, requested, **begun) -> GoalEpisode:
        """A goal episode; ``begun`` is what the strategy's ``begin`` said (a
        demonstration, counted here, and a goal replacing the requested one):
        a strategy reports what it did, the learner keeps the counts."""
        if begun.get("demonstration") is not None:
            self.demonstration_counts[begun["demonstration"]] += 1
        return GoalEpisode(strategy, space, begun.get("goal", requested), begun.get("demonstration"))

    def choice_probabilities(self, spaces=None, strategies=None) -> tuple[list[tuple[str, str]], np.ndarray]:
        """The (task space, strategy) options of the interest-driven choice
        and their probabilities (module docstring, steps 1-2): the options
        tried fewer than ``min_tries`` times share all of it while there are
        any; then interest / cost minus the minimum over the options (seed
        000 Alg. IV.3, eq. 2), uniform when every option is at the minimum."""
        spaces = list(self.task_dims) if spaces is None else spaces
        strategies = self.config.strategies if strategies is None else strategies
        options = [(space, strategy) for space in spaces for strategy in strategies]
        untried = np.array([self.trees[space].attempts(strategy) < self.config.min_tries for space, strategy in options])
        if untried.any():
            return options, untried / untried.sum()
        interests = np.array([self.trees[space].interest(strategy, *self._window_cost(strategy))
                              for space, strategy in options])
        return options, _above_minimum(interests)

    def region_probabilities(self, space: str, strategy: str) -> tuple[list, np.ndarray]:
        """The regions of ``space`` and their probabilities for ``strategy``
        (step 3): interest / cost minus the minimum, uniform when equal; a
        ``pooled`` preset's regions count every strategy's goals."""
        tree = self.trees[space]
        counted = None if self.config.preset.pooled else strategy
        return tree.leaves(), _above_minimum(tree.leaf_interests(counted, *self._window_cost(strategy)))

    def _goal_in(self, region, space: str | None = None) -> np.ndarray:
        """A goal in ``region`` (step 4), never on its upper bounds: a goal on
        a cut belongs to the region above it (:meth:`RegionTree.leaf`).  In a
        discrete space, the region's label."""
        if space is not None and isinstance(self.task_spaces[space], Discrete):
            corners = np.eye(self.task_dims[space])
            return next(corner for corner in corners if region.contains(corner))
        inside = np.nextafter(region.upper, region.lower)
        if region.entries and self.rng.random() < self.config.p_lowest:
            lowest = min(region.entries, key=lambda entry: entry[2])[0]
            return np.clip(lowest + self.rng.normal(0, 0.05, size=lowest.size), region.lower, inside)
        return np.minimum(self.rng.uniform(region.lower, region.upper), inside)

    def best_policy(self, space: str, goal) -> np.ndarray | None:
        """Exploit mode: the policy (policy-space units) this learner would
        execute to reach ``goal`` (task-space units) without exploring — the
        nearest-neighbour inverse model's, the stored policy whose outcome in
        ``space`` is closest to the goal; None before anything reached
        ``space``.  Never changes the learner."""
        found = inverse_nearest(self.memory, space, self.task_spaces[space].to_unit(goal))
        return None if found is None else self.policy_space.from_unit(found[0])

    # -- absorb ------------------------------------------------------------------
    def absorb(self, decision: Decision, outcome: dict[str, np.ndarray | None]) -> float | None:
        """Store the execution; returns its competence for the goal (None for
        goal-less random executions).  Ends the goal episode after its last
        execution and records the goal's competence in the region tree."""
        outcome, judged = dict(outcome), {}
        for space, model in self.models.items():
            goal = decision.goal if decision.space == space else None
            judged[space], outcome[space] = model.observe(goal, outcome.get(space))
        outcome = self._unit_outcome(outcome)
        c = self._current
        self.executions += 1
        if self.strategies[decision.strategy].acts:
            self.memory.add(self.policy_space.to_unit(decision.theta), outcome)
        elif c.shown and c.done == 0:  # an observer stores what the teacher showed, whatever it was told
            theta_d, shown = self._demonstrations[c.demonstration]
            self.memory.add(theta_d, {space: None if value is None else np.asarray(value) for space, value in shown.items()})
        c.done += 1
        value = None
        if decision.space is not None:
            value = judged[decision.space] if decision.space in judged else competence(c.goal, outcome[decision.space])
            c.best_competence = max(c.best_competence, value)
            if c.done >= self.config.executions_per_goal:
                self.trees[decision.space].add(c.goal, decision.strategy, c.best_competence)
        return value

    # -- state -------------------------------------------------------------------
    def state(self) -> tuple[dict, dict[str, np.ndarray]]:
        """Everything that changes while learning, as JSON values and numpy
        arrays (a checkpoint writes both; no pickle): the random generator,
        the goal episode under way, the demonstration counts, the region
        trees, and the episodic memory's arrays."""
        current = None if self._current is None else self._current.to_json()
        values = {
            "algorithm": self.config.algorithm,
            "policy_dim": self.policy_dim,
            "task_dims": self.task_dims,
            "rng": self.rng.bit_generator.state,
            "goal_episodes": self.goal_episodes,
            "executions": self.executions,
            "demonstration_counts": self.demonstration_counts.tolist(),
            "current": current,
            "trees": {space: tree.to_json() for space, tree in self.trees.items()},
        }
        if self.schedule is not None:
            values["scheduled"] = self.schedule.state()
        arrays = self.memory.to_arrays()
        if self.models:
            values["models"] = {}
            for space, model in self.models.items():
                values["models"][space], model_arrays = model.state()
                arrays.update({f"model.{space}.{key}": array for key, array in model_arrays.items()})
        return values, arrays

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
        self._current = None if values["current"] is None else GoalEpisode.from_json(values["current"])
        if self.schedule is not None:
            self.schedule.restore(values["scheduled"])
        self.trees = {space: RegionTree.from_json(values["trees"][space]) for space in self.task_dims}
        self.memory = EpisodicMemory.from_arrays(self.policy_dim, self.task_dims, arrays)
        self.executions = int(values.get("executions", len(self.memory)))
        if sorted(values.get("models", {})) != sorted(self.models):
            raise ValueError(f"learner state: task models of {sorted(values.get('models', {}))}, "
                             f"this learner has {sorted(self.models)}")
        for space, model in self.models.items():
            prefix = f"model.{space}."
            model.restore(values["models"][space],
                          {key[len(prefix):]: arrays[key] for key in arrays if key.startswith(prefix)})

    # -- report ------------------------------------------------------------------
    def interest_map(self) -> dict:
        """Per task space and strategy: the regions' bounds and interest (a
        ``pooled`` preset's over every strategy's goals, as it chooses)."""
        return {
            space: [
                {"lower": r.lower.tolist(), "upper": r.upper.tolist(), "goals": len(r.entries),
                 **{s: r.interest(None if self.config.preset.pooled else s, self.config.window, self.config.cost(s))
                   for s in self.config.strategies}}
                for r in tree.leaves()
            ]
            for space, tree in self.trees.items()
        }

    def evaluate(self, sets: dict[str, np.ndarray]) -> dict[str, float]:
        """Frozen-learner evaluation (seed 001 Sec. III-E.1): per task space the
        mean distance, in the space's unit cube, from each evaluation outcome
        (task-space units) to the closest outcome reached so far (sqrt(dim),
        the cube's diagonal, where none is); never changes the learner."""
        errors = {}
        for space, points in sets.items():
            d = self.memory.outcomes[space].nearest_distances(self.task_spaces[space].to_unit(points))
            errors[space] = float(np.mean(np.minimum(d, np.sqrt(self.task_dims[space]))))
        if sets:
            errors["overall"] = float(np.mean([errors[s] for s in sets]))
        return errors
