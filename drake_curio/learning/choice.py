"""How a learner chooses its next goal episode: one class per choice rule,
registered by name (:data:`~drake_curio.learning.choice.CHOICE_RULES`) and named by a
:class:`~drake_curio.learning.strategies.Preset`'s ``choice``.

Rules here
  ``interest``            seed 000 Alg. IV.3 with SAGG-RIAC's modes: with
                          probability ``p_random`` a uniform goal episode,
                          otherwise a (task space, strategy) option and then a
                          region drawn by competence progress
                          (:meth:`~drake_curio.learning.sgim.Learner.choice_probabilities`,
                          :meth:`~drake_curio.learning.sgim.Learner.region_probabilities`);
  ``greatest-interest``   the same, the (space, region, strategy) triple of
                          greatest interest / cost (Alg. IV.3's argmax);
  ``random-goal``         a task space, a strategy and a goal drawn uniformly
                          (random goal babbling);
  ``none``                no goal: the preset's first strategy alone (motor
                          babbling);
  ``least-demonstrated``  imitation of one of the least chosen
                          demonstrations (seed 001 Sec. III-E.2);
  ``last-demonstration``  the scheduled teacher's latest demonstration
                          again, until the next (seed 003 Sec. IV-B).

A rule reads the learner and draws only from its generator, in a fixed
order, so a seeded learner is reproducible; the goal episode it returns is
built by the learner (``_begun``, ``_episode``, ``_imitation_of``).  A later
experiment adds its own with :func:`register_choice_rule`.
"""

from __future__ import annotations

import numpy as np

from drake_curio.learning.spaces import Discrete

MIN_TRIES = 2
"""Goals an option must have been tried with before its interest is judged: the default of
``LearnerConfig.min_tries``."""


class ChoiceRule:
    """The interface; subclasses set ``name`` and implement :meth:`episode`."""

    name = ""
    by_interest = False
    """True: the rule chooses by competence progress (a report shows its choices)."""
    needs_schedule = False
    """True: the rule needs a teacher that demonstrates on a schedule from the first execution."""

    def episode(self, learner):
        """The learner's next goal episode (a :class:`~drake_curio.learning.sgim.GoalEpisode`)."""
        raise NotImplementedError


def uniform_episode(learner):
    """A goal episode of a task space, a strategy and a goal (a label in a
    discrete space) drawn uniformly."""
    spaces, strategies, rng = list(learner.task_dims), learner.config.strategies, learner.rng
    space = spaces[rng.integers(len(spaces))]
    strategy = strategies[rng.integers(len(strategies))]
    dim = learner.task_dims[space]
    goal = np.eye(dim)[rng.integers(dim)] if isinstance(learner.task_spaces[space], Discrete) else rng.uniform(size=dim)
    return learner._begun(strategy, space, goal)


class NoGoal(ChoiceRule):
    name = "none"

    def episode(self, learner):
        return learner._episode(learner.config.strategies[0], None, None)


class RandomGoal(ChoiceRule):
    name = "random-goal"

    def episode(self, learner):
        return uniform_episode(learner)


class Interest(ChoiceRule):
    name, by_interest = "interest", True

    def episode(self, learner):
        if learner.rng.random() < learner.config.p_random:
            episode = uniform_episode(learner)
            episode.chosen = "random"
            return episode
        space, region, strategy = self.triple(learner, list(learner.task_dims), learner.config.strategies)
        episode = learner._begun(strategy, space, learner._goal_in(region, space))
        episode.chosen = "interest"
        return episode

    def triple(self, learner, spaces, strategies):
        """(space, region, strategy): the option by its probability, then the region by its own."""
        options, p = learner.choice_probabilities(spaces, strategies)
        space, strategy = options[learner.rng.choice(len(options), p=p)]
        leaves, q = learner.region_probabilities(space, strategy)
        return space, leaves[learner.rng.choice(len(leaves), p=q)], strategy


class GreatestInterest(Interest):
    name = "greatest-interest"

    def triple(self, learner, spaces, strategies):
        """Seed 000 Alg. IV.3's argmax: the (space, region, strategy) triples
        tried fewer than MIN_TRIES times first, uniformly; then the one of
        greatest interest / cost, ties uniformly."""
        triples = [(space, region, strategy) for space in spaces for region in learner.trees[space].leaves()
                   for strategy in strategies]
        untried = [t for t in triples if len(t[1].competences(t[2])) < learner.config.min_tries]
        if untried:
            return untried[learner.rng.integers(len(untried))]
        pooled = learner.config.preset.pooled
        interests = np.array([region.interest(None if pooled else strategy, *learner._window_cost(strategy))
                              for _, region, strategy in triples])
        best = np.flatnonzero(interests == interests.max())
        return triples[best[learner.rng.integers(len(best))]]


class LeastDemonstrated(ChoiceRule):
    name = "least-demonstrated"

    def episode(self, learner):
        counts = learner.demonstration_counts
        least = np.flatnonzero(counts == counts.min())
        return learner._imitation_of(int(learner.rng.choice(least)))


class LastDemonstration(ChoiceRule):
    name, needs_schedule = "last-demonstration", True

    def episode(self, learner):
        return learner._imitation_of(learner.schedule.last, learner.config.preset.social, shown=False)


CHOICE_RULES: dict[str, ChoiceRule] = {}
"""Rule name -> the rule (rules hold no state)."""


def register_choice_rule(rule: ChoiceRule) -> ChoiceRule:
    """Add a choice rule; its ``name`` must be new."""
    if not rule.name or rule.name in CHOICE_RULES:
        raise ValueError(f"register_choice_rule: {rule.name!r} is empty or already registered")
    CHOICE_RULES[rule.name] = rule
    return rule


for _rule in (Interest(), GreatestInterest(), RandomGoal(), NoGoal(), LeastDemonstrated(), LastDemonstration()):
    register_choice_rule(_rule)
