"""Spaces with bounds, and a learner that works in their units."""

import numpy as np
import pytest

from drake_curio.learning.sgim import Learner, LearnerConfig
from drake_curio.learning.spaces import Box, Discrete, as_space, from_json


def test_a_box_maps_its_bounds_onto_the_unit_cube_and_back():
    box = Box((-1.0, 0.0), (1.0, 4.0), ("x", "y"))
    np.testing.assert_allclose(box.to_unit([[-1, 0], [1, 4], [0, 1]]), [[0, 0], [1, 1], [0.5, 0.25]])
    np.testing.assert_allclose(box.from_unit([0.5, 0.25]), [0.0, 1.0])
    assert box.contains([0.9, 3.9]) and not box.contains([1.1, 0.0]) and not box.contains([0.0])
    assert from_json(box.to_json()) == box and as_space(3) == Box.unit(3)


@pytest.mark.parametrize("lower, upper, message", [
    ((0.0,), (0.0,), "lower < upper"), ((0.0, 1.0), (1.0,), "equal"), ((np.inf,), (1.0,), "finite"), ((), (), "non-zero"),
])
def test_bad_boxes_are_refused(lower, upper, message):
    with pytest.raises(ValueError, match=message):
        Box(lower, upper)


def test_discrete_labels_are_one_hot_and_read_back_as_the_nearest_label():
    toys = Discrete(("dog", "ball", "car"))
    np.testing.assert_array_equal(toys.to_unit("ball"), [0, 1, 0])
    assert toys.from_unit([0.2, 0.1, 0.7]) == "car" and from_json(toys.to_json()) == toys
    with pytest.raises(ValueError, match="unknown label 'cat'"):
        toys.to_unit("cat")
    with pytest.raises(ValueError, match="distinct"):
        Discrete(("a", "a"))
    with pytest.raises(ValueError, match="not a space"):
        as_space(0)


ARM = Box((-np.pi / 3,) * 3, (np.pi / 3,) * 3)
HAND = Box((-0.5, -1.0), (1.0, 1.0))


def _hand(angles):
    lengths = np.array([9.0, 3.0, 1.0]) / 13.0
    cumulative = np.cumsum(angles)
    return np.array([np.sum(lengths * np.cos(cumulative)), np.sum(lengths * np.sin(cumulative))])


def test_a_learner_in_world_units_makes_the_decisions_of_one_scaled_by_hand():
    """The same SAGG-RIAC run, once with the arm's own bounds and once on
    the unit cube with the scaling done by the caller: equal decisions."""
    world = Learner(LearnerConfig(algorithm="saggriac"), ARM, {"hand": HAND}, seed=2)
    unit = Learner(LearnerConfig(algorithm="saggriac"), 3, {"hand": 2}, seed=2)
    for _ in range(120):
        a, b = world.choose(), unit.choose()
        assert ARM.contains(a.theta) and HAND.contains(a.goal)
        np.testing.assert_allclose(ARM.to_unit(a.theta), b.theta, atol=1e-12)
        np.testing.assert_allclose(HAND.to_unit(a.goal), b.goal, atol=1e-12)
        hand = _hand(a.theta)
        world.absorb(a, {"hand": hand})
        unit.absorb(b, {"hand": HAND.to_unit(hand)})
    goal = np.array([0.6, 0.3])
    best = world.best_policy("hand", goal)
    np.testing.assert_allclose(ARM.to_unit(best), unit.best_policy("hand", HAND.to_unit(goal)), atol=1e-12)
    reached = HAND.to_unit([_hand(ARM.from_unit(t)) for t in world.memory.thetas])  # nearest in the unit cube
    assert np.linalg.norm(HAND.to_unit(_hand(best)) - HAND.to_unit(goal)) == pytest.approx(
        np.linalg.norm(reached - HAND.to_unit(goal), axis=1).min())


def test_best_policy_is_none_before_anything_was_reached_and_never_changes_the_learner():
    learner = Learner(LearnerConfig(algorithm="saggriac"), ARM, {"hand": HAND}, seed=0)
    assert learner.best_policy("hand", [0.5, 0.0]) is None
    decision = learner.choose()
    learner.absorb(decision, {"hand": _hand(decision.theta)})
    before = learner.rng.bit_generator.state
    np.testing.assert_array_equal(learner.best_policy("hand", [0.5, 0.0]), decision.theta)
    assert learner.rng.bit_generator.state == before and len(learner.memory) == 1
