"""The shared learner on a discrete task space with a task model that judges
competence (seed 000's objects and recogniser), and Alg. IV.3's argmax
choice, on fixtures that tell the rule from a near miss: a non-zero minimum
interest, a cost that reverses the order, an untried option."""

import dataclasses as dc
from typing import ClassVar

import numpy as np
import pytest

from drake_curio.learning.choice import CHOICE_RULES
from drake_curio.learning.interest import RegionTree
from drake_curio.learning.sgim import Learner, LearnerConfig
from drake_curio.learning.spaces import Discrete
from drake_curio.learning.strategies import STRATEGIES, Preset, RandomPolicy, register_strategy

LABELS = ("a", "b", "c")
for _name in ("look", "touch"):
    if _name not in STRATEGIES:
        register_strategy(type(_name, (RandomPolicy,), {"name": _name}))

PRESETS = {"argmax": Preset("argmax", ("look", "touch"), "greatest-interest"),
           "random": Preset("random", ("look", "touch"), "random-goal")}


@dc.dataclass(frozen=True)
class Config(LearnerConfig):
    presets: ClassVar[dict] = PRESETS
    algorithm: str = "argmax"
    executions_per_goal: int = 2
    window: int = 4
    p_random: float = 0.0
    costs: tuple = (("look", 1.0), ("touch", 1.0))


class Tally:
    """A task model whose competence is given per label, and which counts
    what it observed (and under which goal)."""

    def __init__(self, competences):
        self.competences, self.seen = dict(competences), []

    def observe(self, goal, outcome):
        self.seen.append((goal, outcome))
        return self.competences[goal], goal

    def state(self):
        return {"seen": [list(s) for s in self.seen]}, {"counts": np.arange(len(self.seen))}

    def restore(self, values, arrays):
        self.seen = [tuple(s) for s in values["seen"]]
        assert list(arrays["counts"]) == list(range(len(self.seen)))


def _learner(config=Config(), competences=None, seed=0):
    model = Tally(competences or {label: -0.5 for label in LABELS})
    return Learner(config, 2, {"object": Discrete(LABELS)}, seed=seed, models={"object": model}), model


def test_a_per_label_tree_has_one_region_per_label_and_never_splits():
    tree = RegionTree.per_label(4, window=4)
    corners = np.eye(4)
    leaves = tree.leaves()
    assert len(leaves) == 4
    assert sorted(sum(leaf.contains(c) for c in corners) for leaf in leaves) == [1, 1, 1, 1]
    for k in range(500):
        tree.add(corners[k % 4], "look", -1.0 + k / 500)
    assert len(tree.leaves()) == 4
    assert all(len(leaf.entries) == 125 for leaf in tree.leaves())
    with pytest.raises(ValueError, match="need at least 2"):
        RegionTree.per_label(1)


def _fill(learner, history):
    """Add competences per (label, strategy) to the object tree."""
    for (label, strategy), values in history.items():
        for value in values:
            learner.trees["object"].add(np.eye(len(LABELS))[LABELS.index(label)], strategy, value)


def test_untried_label_strategy_pairs_come_first():
    learner, _ = _learner()
    _fill(learner, {(label, strategy): [-0.9, -0.1] for label in LABELS for strategy in ("look", "touch")
                    if (label, strategy) != ("c", "touch")})
    for _ in range(5):
        space, region, strategy = CHOICE_RULES["greatest-interest"].triple(learner, ["object"], ("look", "touch"))
        assert strategy == "touch" and learner._goal_in(region, space).tolist() == [0, 0, 1]


def test_the_choice_is_the_argmax_of_interest_over_cost():
    """Interests (window 4, |older half - newer half| / 4): (a, look) 0.2,
    (b, touch) 0.15, the rest 0.05 (a non-zero minimum): argmax takes (a,
    look) every time; a draw proportional to interest - min would take
    (b, touch) two times in five; with look costing 2, (b, touch) wins."""
    history = {(label, strategy): [-0.6, -0.6, -0.5, -0.5] for label in LABELS for strategy in ("look", "touch")}
    history[("a", "look")] = [-0.8, -0.8, -0.4, -0.4]
    history[("b", "touch")] = [-0.7, -0.7, -0.4, -0.4]
    learner, _ = _learner()
    _fill(learner, history)
    picks = {(tuple(learner._goal_in(r, s)), strategy) for s, r, strategy in
             (CHOICE_RULES["greatest-interest"].triple(learner, ["object"], ("look", "touch")) for _ in range(50))}
    assert picks == {((1.0, 0.0, 0.0), "look")}
    costly, _ = _learner(dc.replace(Config(), costs=(("look", 2.0), ("touch", 1.0))))
    _fill(costly, history)
    space, region, strategy = CHOICE_RULES["greatest-interest"].triple(costly, ["object"], ("look", "touch"))
    assert (costly._goal_in(region, space).tolist(), strategy) == ([0, 1, 0], "touch")


def test_goals_are_labels_and_the_task_model_judges_them():
    """The model's competences differ per label: the learner's absorb returns
    and records them (not a distance), the model observes each outcome under
    the episode's goal label, and the memory stores that label."""
    learner, model = _learner(competences={"a": -0.9, "b": -0.2, "c": -0.5}, seed=4)
    goals = []
    for _ in range(40):
        decision = learner.choose()
        assert decision.goal in LABELS and decision.space == "object"
        value = learner.absorb(decision, {"object": "the view"})
        assert value == model.competences[decision.goal]
        goals.append(decision.goal)
    assert model.seen == [(goal, "the view") for goal in goals]
    recorded = {c for leaf in learner.trees["object"].leaves() for c in leaf.competences()}
    assert recorded == {-0.9, -0.2, -0.5}
    assert np.all(learner.memory.outcomes["object"].points.sum(axis=1) == 1)  # one-hot labels stored


def test_the_random_learner_draws_labels_and_strategies_uniformly():
    learner, _ = _learner(dc.replace(Config(), algorithm="random", executions_per_goal=1), seed=2)
    picks = []
    for _ in range(600):
        decision = learner.choose()
        learner.absorb(decision, {"object": None})
        picks.append((decision.goal, decision.strategy))
    counts = np.array([picks.count((label, s)) for label in LABELS for s in ("look", "touch")])
    assert counts.min() > 70 and counts.max() < 130


def test_the_task_model_goes_into_the_learner_state_and_back():
    learner, model = _learner(seed=7)
    for _ in range(9):
        decision = learner.choose()
        learner.absorb(decision, {"object": "view"})
    values, arrays = learner.state()
    assert values["models"]["object"]["seen"] and "model.object.counts" in arrays
    twin, twin_model = _learner(seed=99)
    twin.restore(values, arrays)
    assert twin_model.seen == model.seen
    assert [twin.choose().goal for _ in range(6)] == [learner.choose().goal for _ in range(6)]
    bare = Learner(Config(), 2, {"object": Discrete(LABELS)}, seed=0)
    with pytest.raises(ValueError, match=r"task models of \['object'\], this learner has \[\]"):
        bare.restore(values, arrays)


def test_a_task_model_for_an_unknown_space_is_refused():
    with pytest.raises(ValueError, match=r"task models for unknown task spaces \['objects'\]"):
        Learner(Config(), 2, {"object": Discrete(LABELS)}, models={"objects": Tally({})})


def test_an_algorithm_outside_the_configuration_presets_is_named_with_them():
    with pytest.raises(ValueError, match=r"Config.algorithm='saggriac'; allowed: argmax, random"):
        Config(algorithm="saggriac")


def test_an_opening_takes_every_label_once_in_order_with_its_strategy_then_interest_chooses():
    """``opening="touch"``: goal episodes 1-3 are (a, touch), (b, touch), (c, touch), whatever the interests;
    they are logged as the opening, and the next is chosen (and logged) by interest.  With ``min_tries`` 0 the
    choice after the opening is the argmax at once: the competences make (c, look) the only option with progress,
    which a sweep of the untried (the default min_tries) would not take first."""
    config = dc.replace(Config(), opening="touch", min_tries=0, executions_per_goal=1)
    learner, _ = _learner(config, competences={"a": -0.5, "b": -0.5, "c": -0.5}, seed=3)
    opened = []
    for _ in range(3):
        decision = learner.choose()
        learner.absorb(decision, {"object": "view"})
        opened.append((decision.goal, decision.strategy, decision.chosen, decision.log_fields()["chosen"]))
    assert opened == [(label, "touch", "opening", "opening") for label in LABELS]
    _fill(learner, {("c", "look"): [-0.9, -0.9, -0.1, -0.1]})
    after = learner.choose()
    assert (after.goal, after.strategy, after.chosen) == ("c", "look", "interest")
    swept, _ = _learner(dc.replace(config, min_tries=2), seed=3)
    for _ in range(3):
        swept.absorb(swept.choose(), {"object": "view"})
    _fill(swept, {("c", "look"): [-0.9, -0.9, -0.1, -0.1]})
    first = swept.choose()
    assert (first.goal, first.strategy) != ("c", "look")


def test_the_random_mode_is_logged_as_random_and_a_rule_by_its_name():
    learner, _ = _learner(dc.replace(Config(), p_random=1.0, executions_per_goal=1))
    assert learner.choose().chosen == "random"
    plain, _ = _learner(dc.replace(Config(), algorithm="random", executions_per_goal=1))
    assert plain.choose().chosen == "random-goal"


def test_an_opening_of_a_strategy_outside_the_preset_is_refused_by_name():
    with pytest.raises(ValueError, match=r"LearnerConfig.opening='ask' is not a strategy of 'argmax': look, touch"):
        Config(opening="ask")
