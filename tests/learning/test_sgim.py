"""The four learners of seed 001 on a toy world (no simulator): theta in [0,1]^4,
outcome = the first two coordinates when theta[3] > 0.7 (a 'tablet' that is hard
to hit), nothing otherwise."""

import numpy as np
import pytest

from drake_curio.learning.choice import CHOICE_RULES
from drake_curio.learning.sgim import Demonstration, Learner, LearnerConfig, Teacher
from drake_curio.learning.strategies import PRESETS

SPACES = {"omega1": 2, "omega2": 4}


def toy(theta):
    if theta[3] <= 0.7:
        return {"omega1": None, "omega2": None}
    point = theta[:2]
    return {"omega1": point.copy(), "omega2": np.r_[point, theta[1:3]]}


def teacher():
    demos = []
    for x in (0.25, 0.75):
        theta = np.array([x, 0.5, 0.5, 0.9])
        demos.append(Demonstration(theta, toy(theta)))
    return Teacher("toy", demos, ("omega1",))


def run(algorithm, n=300, seed=0, **config):
    learner = Learner(LearnerConfig(algorithm=algorithm, **config), 4, SPACES, teacher(), seed=seed)
    decisions = []
    for _ in range(n):
        decision = learner.choose()
        learner.absorb(decision, toy(decision.theta))
        decisions.append(decision)
    return learner, decisions


EVAL = {"omega1": np.random.default_rng(9).uniform(size=(50, 2)), "omega2": np.random.default_rng(9).uniform(size=(50, 4))}


@pytest.mark.parametrize("algorithm", list(PRESETS))
def test_every_configuration_runs_and_uses_only_its_strategies(algorithm):
    learner, decisions = run(algorithm)
    assert {d.strategy for d in decisions} <= set(learner.config.strategies) and len(learner.memory) == 300
    assert all(np.all((d.theta >= 0) & (d.theta <= 1)) for d in decisions)
    errors = learner.evaluate(EVAL)
    assert set(errors) == {"omega1", "omega2", "overall"} and 0 < errors["overall"] < 2


def test_the_same_seed_gives_the_same_run():
    a = [d.theta for d in run("sgim-actscl", 120, seed=3)[1]]
    b = [d.theta for d in run("sgim-actscl", 120, seed=3)[1]]
    np.testing.assert_array_equal(a, b)


def test_goal_directed_learners_reach_the_hard_outcomes_more_than_random():
    hits = {alg: sum(toy(d.theta)["omega1"] is not None for d in run(alg, 400)[1])
            for alg in ("random", "saggriac", "sgim-actscl")}
    assert hits["saggriac"] > 1.5 * hits["random"] and hits["sgim-actscl"] > 1.5 * hits["random"]


def test_imitation_repeats_the_least_chosen_demonstration_with_variations():
    learner, decisions = run("imitation", 40, executions_per_goal=5)
    firsts = [d for d in decisions if d.execution == 0]
    assert all(np.array_equal(d.theta, learner.teacher.demonstrations[d.demonstration].theta) for d in firsts)
    assert list(learner.demonstration_counts) == [4, 4]  # the least chosen first: 8 goal episodes, 4 each
    varied = [d for d in decisions if d.execution > 0]
    assert all(0 < np.abs(d.theta - learner.teacher.demonstrations[d.demonstration].theta).max() < 0.15 for d in varied)


def test_competence_goes_into_the_region_tree_at_the_end_of_each_goal_episode():
    learner, decisions = run("saggriac", 50, executions_per_goal=5)
    recorded = sum(len(r.entries) for tree in learner.trees.values() for r in tree.leaves())
    assert recorded == 10
    interest = learner.interest_map()
    assert set(interest) == set(SPACES) and all("autonomous" in region for region in interest["omega1"])


def test_bad_configurations_are_refused():
    with pytest.raises(ValueError, match="algorithm='greedy'"):
        LearnerConfig(algorithm="greedy")
    with pytest.raises(ValueError, match="p_random"):
        LearnerConfig(p_random=1.5)
    with pytest.raises(ValueError, match="needs a teacher"):
        Learner(LearnerConfig(algorithm="imitation"), 4, SPACES, None)


@pytest.mark.parametrize("algorithm", list(PRESETS))
def test_a_learner_restored_from_its_state_continues_exactly(algorithm):
    """Stopped after 137 executions (inside a goal episode), serialised
    through JSON and arrays, restored into a new learner: the next 80
    decisions equal those of the learner that never stopped."""
    import json

    original, _ = run(algorithm, 137, seed=5)
    values, arrays = original.state()
    values = json.loads(json.dumps(values))
    restored = Learner(LearnerConfig(algorithm=algorithm), 4, SPACES, teacher(), seed=999)
    restored.restore(values, {k: v.copy() for k, v in arrays.items()})
    for _ in range(80):
        a, b = original.choose(), restored.choose()
        np.testing.assert_array_equal(a.theta, b.theta)
        assert (a.strategy, a.space, a.goal_episode, a.execution) == (b.strategy, b.space, b.goal_episode, b.execution)
        original.absorb(a, toy(a.theta))
        restored.absorb(b, toy(b.theta))
    assert original.evaluate(EVAL) == restored.evaluate(EVAL)
    assert original.interest_map() == restored.interest_map()


def test_a_state_of_another_learner_is_refused():
    values, arrays = run("saggriac", 20)[0].state()
    with pytest.raises(ValueError, match="algorithm is 'saggriac'"):
        Learner(LearnerConfig(algorithm="sgim-actscl"), 4, SPACES, teacher()).restore(values, arrays)
    arrays["thetas"] = arrays["thetas"][:, :3]
    with pytest.raises(ValueError, match="thetas have shape"):
        Learner(LearnerConfig(algorithm="saggriac"), 4, SPACES, teacher()).restore(values, arrays)


def _fed(costs=None, p_lowest=0.1):
    """An SGIM-ACTSCL learner whose Omega_1 tree holds 10 goals per strategy:
    autonomous competences rising by 0.08 per goal, imitation by 0.04, and
    whose Omega_2 tree holds two goals of each strategy without progress
    (every option tried, so each is judged by its interest)."""
    config = LearnerConfig(algorithm="sgim-actscl", window=10, p_random=0.0, p_lowest=p_lowest,
                           **({"costs": costs} if costs else {}))
    learner = Learner(config, 4, SPACES, teacher(), seed=1)
    for k in range(10):
        learner.trees["omega1"].add([0.2, 0.3], "autonomous", -0.9 + 0.08 * k)
        learner.trees["omega1"].add([0.6, 0.7], "imitation", -0.9 + 0.04 * k)
    for strategy in ("autonomous", "imitation"):
        for _ in range(2):
            learner.trees["omega2"].add([0.5] * 4, strategy, -0.5)
    return learner


def test_task_space_region_and_strategy_are_drawn_in_proportion_to_interest_over_cost():
    """Seed 000 Alg. IV.3 / eq. 2: weights = interest / cost - min; here the
    autonomous interest is |sum older half - sum newer half| / window =
    5 * 0.4 / 10 = 0.2, imitation 0.1, every Omega_2 option 0."""
    learner = _fed()
    draws = [CHOICE_RULES["interest"].triple(learner, list(SPACES), ("autonomous", "imitation")) for _ in range(3000)]
    assert {space for space, _, _ in draws} == {"omega1"}
    share = np.mean([strategy == "autonomous" for _, _, strategy in draws])
    assert abs(share - 2 / 3) < 0.03
    costly = _fed(costs=(("autonomous", 4.0), ("imitation", 1.0)))  # 0.2 / 4 = 0.05 < 0.1
    draws = [CHOICE_RULES["interest"].triple(costly, list(SPACES), ("autonomous", "imitation")) for _ in range(3000)]
    assert abs(np.mean([s == "autonomous" for _, _, s in draws]) - 1 / 3) < 0.03


def test_the_lowest_competence_mode_aims_near_the_worst_goal_of_the_region():
    learner = _fed(p_lowest=1.0)
    region = learner.trees["omega1"].leaves()[0]
    worst = min(region.entries, key=lambda entry: entry[2])[0]
    goals = np.array([learner._goal_in(region) for _ in range(200)])
    assert np.all(np.linalg.norm(goals - worst, axis=1) < 0.25) and np.all((goals >= 0) & (goals <= 1))
    uniform = _fed(p_lowest=0.0)
    spread = np.array([uniform._goal_in(region) for _ in range(200)])
    assert spread.std(axis=0).min() > 0.2  # uniform in the unit square: std 0.29


def test_evaluation_never_changes_the_learner():
    evaluated, _ = run("sgim-actscl", 60, seed=7)
    plain, _ = run("sgim-actscl", 60, seed=7)
    for _ in range(60):
        evaluated.evaluate(EVAL)
        a, b = evaluated.choose(), plain.choose()
        np.testing.assert_array_equal(a.theta, b.theta)
        evaluated.absorb(a, toy(a.theta))
        plain.absorb(b, toy(b.theta))
    assert evaluated.interest_map() == plain.interest_map()


def test_the_interest_map_lists_every_region_with_its_interest_per_strategy():
    learner, _ = run("sgim-actscl", 600, seed=4, executions_per_goal=2)
    mapped = learner.interest_map()
    assert set(mapped) == set(SPACES)
    for space, regions in mapped.items():
        leaves = learner.trees[space].leaves()
        assert len(regions) == len(leaves)
        for entry, region in zip(regions, leaves):
            assert entry["lower"] == region.lower.tolist() and entry["upper"] == region.upper.tolist()
            assert entry["goals"] == len(region.entries)
            for strategy in ("autonomous", "imitation"):
                assert entry[strategy] == region.interest(strategy, learner.config.window, learner.config.cost(strategy))
    assert sum(entry["goals"] for regions in mapped.values() for entry in regions) == 300  # one goal per goal episode
    assert any(entry["autonomous"] > 0 for regions in mapped.values() for entry in regions)


def test_a_decision_is_logged_exactly_and_read_back_as_the_same_decision():
    """Decision.log_fields is the run log's record of a decision (theta exact,
    the goal to 6 decimals); from_log reads it back, and reads a random run's
    line (theta only) as a random policy of its own goal episode."""
    import json

    from drake_curio.learning.sgim import Decision

    theta = np.array([0.1234567891234, -2.0, 1e-12])
    decision = Decision(theta, "imitation", "omega2", np.array([0.12345678, 0.5]), 7, 2, demonstration=3,
                        chosen="interest")
    fields = decision.log_fields()
    assert list(fields) == ["goal_episode", "execution", "strategy", "task_space", "goal", "demonstration", "chosen",
                            "theta"]
    assert fields["theta"] == theta.tolist() and fields["goal"] == [0.123457, 0.5]
    assert (fields["goal_episode"], fields["execution"], fields["strategy"], fields["task_space"],
            fields["demonstration"]) == (7, 2, "imitation", "omega2", 3)
    back = Decision.from_log(json.loads(json.dumps({"episode": 40, **fields})))
    np.testing.assert_array_equal(back.theta, theta)
    np.testing.assert_array_equal(back.goal, [0.123457, 0.5])
    assert (back.strategy, back.space, back.goal_episode, back.execution, back.demonstration, back.chosen) == \
        ("imitation", "omega2", 7, 2, 3, "interest")
    labelled = Decision.from_log({"episode": 1, **Decision([0.5], "autonomous", "toy", "bear", 1, 0).log_fields()})
    assert labelled.goal == "bear" and labelled.space == "toy"
    random = Decision.from_log({"episode": 9, "theta": [0.25, 0.75]})
    assert (random.strategy, random.space, random.goal, random.goal_episode, random.execution, random.demonstration) == \
        ("random", None, None, 9, 0, None)
    assert Decision([0.5], "random", None, None, 1, 0).log_fields()["goal"] is None


def test_presets_and_choice_rules_are_named_once():
    from drake_curio.learning.choice import CHOICE_RULES, NoGoal, register_choice_rule
    from drake_curio.learning.presets import NamedPreset, presets_of

    found = presets_of(NamedPreset("a", "first"), NamedPreset("b"))
    assert list(found) == ["a", "b"] and found["a"].description == "first" and not found["b"].chooses_by_interest
    with pytest.raises(ValueError, match="preset 'a' is named twice"):
        presets_of(NamedPreset("a"), NamedPreset("a"))
    with pytest.raises(ValueError, match="'none' is empty or already registered"):
        register_choice_rule(NoGoal())

    class Unnamed(NoGoal):
        name = ""

    with pytest.raises(ValueError, match="'' is empty or already registered"):
        register_choice_rule(Unnamed())

    class Fresh(NoGoal):
        name = "fresh-test-rule"

    try:
        assert register_choice_rule(Fresh()) is CHOICE_RULES["fresh-test-rule"]
    finally:
        CHOICE_RULES.pop("fresh-test-rule")
