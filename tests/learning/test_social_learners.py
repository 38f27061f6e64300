"""Seed 003's social mechanics on the shared learner: a teacher demonstrating
on a schedule from the first action in the tile the learner explored least,
Imitation repeating the latest demonstration, Observation storing each
demonstration once and never acting, and SGIM-D's pooled interest map."""

import json

import numpy as np
import pytest

from drake_curio.learning.sgim import Demonstration, Learner, LearnerConfig, Teacher
from drake_curio.experiments.fishing_rod.learner import FishingLearnerConfig

TILES = 4


def _demos():
    """One demonstration in the centre of each of the 4 x 4 tiles of [0, 1]^2
    but tile (0, 0), its policy the outcome's coordinates repeated."""
    centres = [((i + 0.5) / TILES, (j + 0.5) / TILES) for i in range(TILES) for j in range(TILES) if (i, j) != (0, 0)]
    return [Demonstration(np.array([x, y, x, y]), {"y": np.array([x, y])}) for x, y in centres]


def _teacher(**kwargs):
    return Teacher("t", _demos(), ("y",), **{"schedule": 30, "start": 0, "choice": "least-explored", "tiles": TILES,
                                            **kwargs})


def _world(theta):
    """Outcome = the policy's first two coordinates, squashed towards the
    corner (0, 0) (a nonlinear world): most actions land in the low tiles."""
    return {"y": np.asarray(theta[:2]) ** 2}


def _run(config, teacher, n, seed=0):
    learner = Learner(config, 4, {"y": 2}, teacher, seed=seed)
    decisions = []
    for _ in range(n):
        decision = learner.choose()
        # An observer is told a wrong outcome: it must store the demonstration's own.
        learner.absorb(decision, {"y": np.array([0.99, 0.99])} if decision.strategy == "observation"
                       else _world(decision.theta))
        decisions.append(decision)
    return learner, decisions


def test_the_teacher_demonstrates_from_the_first_action_in_a_least_explored_tile():
    config = FishingLearnerConfig(algorithm="sgim-d")
    learner = Learner(config, 4, {"y": 2}, _teacher(), seed=1)
    shown = []
    for n in range(150):
        if n % 30 == 0:
            tiles = learner.demonstration_tiles()
            reached = learner.memory.outcomes["y"].points
            counts = np.bincount(np.clip((reached * TILES).astype(int), 0, TILES - 1) @ [TILES, 1],
                                 minlength=TILES * TILES) if len(reached) else np.zeros(TILES * TILES, int)
            least = counts[tiles].min()
        decision = learner.choose()
        if n % 30 == 0:
            assert decision.strategy == "imitation" and decision.execution == 0
            assert counts[tiles[decision.demonstration]] == least  # a tile among the least explored
            shown.append(decision.demonstration)
        learner.absorb(decision, _world(decision.theta))
    assert len(set(shown)) == len(shown)  # the squashing world fills the low tiles: never the same one twice
    with pytest.raises(ValueError, match="choice='best'"):
        Teacher("t", _demos(), ("y",), schedule=30, choice="best")
    with pytest.raises(ValueError, match="start=-1"):
        Teacher("t", _demos(), ("y",), schedule=30, start=-1)


def test_in_turn_is_still_the_default_and_the_first_demonstration_waits_a_schedule():
    learner, decisions = _run(LearnerConfig(algorithm="saggriac"), Teacher("t", _demos(), ("y",), schedule=30), 65)
    assert [n for n, d in enumerate(decisions) if d.strategy == "imitation"] == [*range(30, 35), *range(60, 65)]
    assert [decisions[n].demonstration for n in (30, 60)] == [0, 1]


def test_imitation_repeats_the_latest_demonstration_with_small_variations_until_the_next():
    config = FishingLearnerConfig(algorithm="imitation", imitation_std=0.01)
    learner, decisions = _run(config, _teacher(), 90)
    assert {d.strategy for d in decisions} == {"imitation"}
    for block in (decisions[:30], decisions[30:60], decisions[60:]):
        assert len({d.demonstration for d in block}) == 1
        theta_d = learner.demonstration_theta(block[0].demonstration)
        deviations = np.array([np.abs(d.theta - theta_d).max() for d in block])
        assert deviations.max() < 0.06 and deviations[0] == 0 and np.count_nonzero(deviations) == 29  # a_d once
    assert len({decisions[n].demonstration for n in (0, 30, 60)}) == 3
    assert len(learner.memory) == 90


def test_observation_never_acts_and_stores_each_demonstration_once():
    config = FishingLearnerConfig(algorithm="observation")
    learner, decisions = _run(config, _teacher(), 95)
    assert {d.strategy for d in decisions} == {"observation"}
    assert all(d.space is None and d.goal is None for d in decisions)
    shown = [d.demonstration for n, d in enumerate(decisions) if n % 30 == 0]
    assert len(learner.memory) == len(shown) == 4 and learner.executions == 95
    stored = learner.memory.outcomes["y"].points
    np.testing.assert_allclose(stored, [learner.demonstration_outcome(d, "y") for d in shown])
    values, arrays = learner.state()  # the executions count survives a checkpoint
    restored = Learner(config, 4, {"y": 2}, _teacher(), seed=5)
    restored.restore(json.loads(json.dumps(values)), arrays)
    assert restored.executions == 95 and restored.choose().demonstration == decisions[-1].demonstration


def test_a_learner_of_the_latest_demonstration_needs_a_teacher_on_a_schedule_from_the_first_action():
    for teacher in (Teacher("t", _demos(), ("y",)), Teacher("t", _demos(), ("y",), schedule=30)):  # none, from 30
        with pytest.raises(ValueError, match="needs a teacher that demonstrates on a schedule from the first"):
            Learner(FishingLearnerConfig(algorithm="imitation"), 4, {"y": 2}, teacher)


def test_least_explored_falls_back_to_any_demonstration_when_none_reaches_the_domain():
    blind = [Demonstration(np.full(4, 0.5), {"y": None, "z": np.array([0.5, 0.5])}) for _ in range(3)]
    learner = Learner(FishingLearnerConfig(algorithm="sgim-d"), 4, {"y": 2, "z": 2},
                      Teacher("t", blind, ("y",), schedule=30, start=0, choice="least-explored"), seed=0)
    assert learner.demonstration_tiles().tolist() == [-1, -1, -1]
    decision = learner.choose()
    assert decision.strategy == "imitation" and decision.demonstration in (0, 1, 2) and decision.space is None


def test_sgim_d_records_the_imitated_goals_in_its_one_interest_map():
    learner, decisions = _run(FishingLearnerConfig(algorithm="sgim-d"), _teacher(), 60)
    entries = [entry for region in learner.trees["y"].leaves() for entry in region.entries]
    imitated = [entry for entry in entries if entry[1] == "imitation"]
    assert len(imitated) == 2 and len(entries) == 12  # 2 demonstrated goals, 10 autonomous ones
    for entry, n in zip(imitated, (0, 30)):
        np.testing.assert_allclose(entry[0], learner.demonstration_outcome(decisions[n].demonstration, "y"))


def test_sgim_d_counts_the_imitated_goals_in_its_regions_interest():
    """A pooled preset's regions are drawn by the progress of every
    strategy's goals in them; an unpooled one's by the chosen strategy's only."""
    def learner(algorithm):
        config = FishingLearnerConfig(algorithm=algorithm, window=4, max_goals=4)
        made = Learner(config, 4, {"y": 2}, _teacher() if algorithm == "sgim-d" else None, seed=0)
        tree = made.trees["y"]
        for k, competence in enumerate([-0.9, -0.8, -0.1, 0.0]):  # imitation progresses on the left
            tree.add(np.array([0.1 + 0.02 * k, 0.5]), "imitation", competence)
        for k in range(4):
            tree.add(np.array([0.8 + 0.02 * k, 0.5]), "autonomous", -0.5)  # autonomous does not, on the right
        return made

    pooled, unpooled = learner("sgim-d"), learner("saggriac")
    leaves, p = pooled.region_probabilities("y", "autonomous")
    assert len(leaves) >= 2
    left = [k for k, region in enumerate(leaves) if region.contains(np.array([0.15, 0.5]))]
    assert p[left].sum() > 0.99
    _, q = unpooled.region_probabilities("y", "autonomous")
    np.testing.assert_allclose(q, np.full(len(q), 1 / len(q)))  # no autonomous progress anywhere: uniform
