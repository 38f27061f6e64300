"""The learner contract, in the spirit of scikit-learn's check_estimator:
every algorithm preset on every toy world (a linear map, the planar arm, a
discrete label with misses) must be reproducible from its seed, continue
exactly from its state, never change when evaluated, copy independently,
decide inside its declared spaces, and honour each strategy's cost."""

import copy
import dataclasses as dc
import json

import numpy as np
import pytest
from toy_worlds import WORLDS

from drake_curio.learning.sgim import Learner, LearnerConfig
from drake_curio.learning.strategies import PRESETS

CASES = [(algorithm, world) for algorithm in PRESETS for world in WORLDS]
IDS = [f"{algorithm}-{world.name}" for algorithm, world in CASES]


def make(algorithm, world_type, seed=0, **config):
    """A learner and its world, both seeded from ``seed``."""
    world = world_type(seed=seed)
    config = LearnerConfig(algorithm=algorithm, executions_per_goal=3, **config)
    return Learner(config, world.policy_dim, world.task_dims, world.teacher(), seed=seed), world


def drive(learner, world, n):
    decisions = []
    for _ in range(n):
        decision = learner.choose()
        learner.absorb(decision, world.execute(decision.theta))
        decisions.append(decision)
    return decisions


def key(decision):
    goal = None if decision.goal is None else decision.goal.tolist()
    return (decision.theta.tolist(), decision.strategy, decision.space, goal, decision.execution, decision.demonstration)


def same_state(a, b):
    (values_a, arrays_a), (values_b, arrays_b) = a.state(), b.state()
    return (json.dumps(values_a, sort_keys=True) == json.dumps(values_b, sort_keys=True)
            and arrays_a.keys() == arrays_b.keys()
            and all(np.array_equal(arrays_a[k], arrays_b[k]) for k in arrays_a))


@pytest.mark.parametrize("algorithm, world", CASES, ids=IDS)
def test_the_same_seed_gives_the_same_decisions_and_another_seed_others(algorithm, world):
    first, again, other = (drive(*make(algorithm, world, seed), 80) for seed in (3, 3, 4))
    assert [key(d) for d in first] == [key(d) for d in again]
    assert [key(d) for d in first] != [key(d) for d in other]


@pytest.mark.parametrize("algorithm, world", CASES, ids=IDS)
def test_a_restored_state_continues_exactly(algorithm, world):
    """Stopped inside a goal episode (executions_per_goal = 3, 61 executions),
    the state goes through JSON and a fresh learner continues as the original."""
    original, world = make(algorithm, world, seed=5)
    drive(original, world, 61)
    values, arrays = original.state()
    restored, _ = make(algorithm, type(world), seed=99)
    restored.restore(json.loads(json.dumps(values)), {k: v.copy() for k, v in arrays.items()})
    replay = copy.deepcopy(world)
    assert [key(d) for d in drive(restored, replay, 40)] == [key(d) for d in drive(original, world, 40)]
    assert same_state(original, restored)


@pytest.mark.parametrize("algorithm, world", CASES, ids=IDS)
def test_evaluation_never_changes_the_learner(algorithm, world):
    (evaluated, world), (plain, twin) = make(algorithm, world, seed=6), make(algorithm, world, seed=6)
    rng = np.random.default_rng(0)
    sets = {space: rng.uniform(size=(30, dim)) for space, dim in world.task_dims.items()}
    for _ in range(50):
        errors = evaluated.evaluate(sets)
        assert set(errors) == set(sets) | {"overall"} and all(np.isfinite(v) for v in errors.values())
        a, b = evaluated.choose(), plain.choose()
        assert key(a) == key(b)
        evaluated.absorb(a, world.execute(a.theta))
        plain.absorb(b, twin.execute(b.theta))
    assert same_state(evaluated, plain)


@pytest.mark.parametrize("algorithm, world", CASES, ids=IDS)
def test_a_deep_copy_learns_on_its_own(algorithm, world):
    """What Drake does to the CuriosityController's abstract state: the copy,
    fed other outcomes, must leave the original as it was."""
    original, world = make(algorithm, world, seed=7)
    drive(original, world, 45)
    reference, replay = copy.deepcopy(original), copy.deepcopy(world)
    twin = copy.deepcopy(original)
    for _ in range(30):
        decision = twin.choose()
        twin.absorb(decision, {space: None for space in world.task_dims})
    assert same_state(original, reference) and not same_state(original, twin)
    assert [key(d) for d in drive(original, world, 20)] == [key(d) for d in drive(reference, replay, 20)]


@pytest.mark.parametrize("algorithm, world", CASES, ids=IDS)
def test_decisions_lie_in_the_declared_spaces(algorithm, world):
    learner, world = make(algorithm, world, seed=8)
    demonstrations = learner.teacher.demonstrations
    for decision in drive(learner, world, 150):
        assert decision.theta.shape == (world.policy_dim,) and np.all((decision.theta >= 0) & (decision.theta <= 1))
        assert decision.strategy in learner.config.strategies
        if decision.strategy == "random":
            assert decision.space is None and decision.goal is None
            continue
        assert decision.space in world.task_dims
        assert decision.goal.shape == (world.task_dims[decision.space],)
        assert np.all((decision.goal >= 0) & (decision.goal <= 1))
        if decision.strategy == "imitation":
            assert 0 <= decision.demonstration < len(demonstrations)


@pytest.mark.parametrize("world", WORLDS, ids=[w.name for w in WORLDS])
def test_a_costly_strategy_is_chosen_less(world):
    """Seed 000 eq. 2: interest is progress / cost.  On the region trees a run
    grew (SGIM-ACTSCL, 150 executions), imitation at 10 times the cost of
    autonomous exploration gets less of the interest-driven choice, and the
    options' probabilities are interest / cost minus their minimum, normalised."""
    compared = 0
    for seed in range(8):
        learner, world_ = make("sgim-actscl", world, seed)
        drive(learner, world_, 150)
        options, cheap = learner.choice_probabilities()
        interests = np.array([learner.trees[space].interest(strategy, learner.config.window, 1.0)
                              for space, strategy in options])
        learner.config = dc.replace(learner.config, costs=(("autonomous", 1.0), ("imitation", 10.0)))
        _, costly = learner.choice_probabilities()
        imitation = np.array([strategy == "imitation" for _, strategy in options])
        weighted = interests / np.where(imitation, 10.0, 1.0)
        expected = (weighted - weighted.min()) / (weighted - weighted.min()).sum()
        np.testing.assert_allclose(costly, expected, atol=1e-12)
        if 1e-9 < cheap[imitation].sum() < 1 - 1e-9:  # both strategies above the minimum
            compared += 1
            assert costly[imitation].sum() < cheap[imitation].sum()
    # With one task space there are two options, and the lower gets nothing:
    # the comparison needs a world of several spaces.
    assert compared >= 2 or len(learner.task_dims) == 1
