"""The planar arm: closed form against the MultibodyPlant, the dynamic mode
against the closed form, noise, and the experiment's evaluation."""

import copy

import numpy as np
import pytest

from drake_curio import experiments
from drake_curio.experiments.planar_arm.arm import (
    LENGTHS, MAX_ANGLE, PlanarArm, PlanarArmConfig, hand_position, segment_lengths,
)
from drake_curio.learning.sgim import Learner, LearnerConfig

ANGLES = np.random.default_rng(3).uniform(-MAX_ANGLE, MAX_ANGLE, size=(12, 3))


def test_segments_are_in_ratio_three_to_one_and_sum_to_one():
    np.testing.assert_allclose(LENGTHS, np.array([9, 3, 1]) / 13)
    np.testing.assert_allclose(segment_lengths(4, 2.0), np.array([8, 4, 2, 1]) / 15)
    np.testing.assert_allclose(hand_position([0.0, 0.0, 0.0]), [1.0, 0.0])
    np.testing.assert_allclose(hand_position([np.pi / 2, 0.0, 0.0]), [0.0, 1.0], atol=1e-15)
    np.testing.assert_allclose(hand_position([0.0, np.pi / 2, -np.pi / 2]), [10 / 13, 3 / 13])


def test_the_closed_form_is_the_plants_forward_kinematics():
    from drake_curio.scenes.station import build_station

    station = build_station("planar-arm")
    plant = station.plant
    context = plant.CreateDefaultContext()
    hand, base = plant.GetFrameByName("hand"), plant.GetFrameByName("base")
    for angles in ANGLES:
        plant.SetPositions(context, angles)
        np.testing.assert_allclose(hand.CalcPose(context, base).translation()[:2], hand_position(angles), atol=1e-12)


def test_the_dynamic_mode_settles_where_the_closed_form_puts_the_hand():
    dynamic = PlanarArm(PlanarArmConfig(mode="dynamic", noise=0.0))
    errors = [np.linalg.norm(dynamic.reach(a) - hand_position(a)) for a in ANGLES[:6]]
    assert max(errors) < 5e-4  # a fortieth of the observation noise
    short = PlanarArm(PlanarArmConfig(mode="dynamic", noise=0.0, settle=0.2))
    assert np.linalg.norm(short.reach(ANGLES[0]) - hand_position(ANGLES[0])) > 5e-3  # the plant really moves


def test_the_noise_is_seeded_gaussian_of_the_configured_spread():
    first, again = PlanarArm(PlanarArmConfig(seed=5)), PlanarArm(PlanarArmConfig(seed=5))
    hands = np.array([first.execute(ANGLES[0]) for _ in range(4000)])
    np.testing.assert_array_equal(hands[:3], [again.execute(ANGLES[0]) for _ in range(3)])
    np.testing.assert_allclose(hands.mean(axis=0), hand_position(ANGLES[0]), atol=2e-3)
    np.testing.assert_allclose(hands.std(axis=0), [0.02, 0.02], rtol=0.05)
    np.testing.assert_array_equal(PlanarArm(PlanarArmConfig(noise=0.0)).execute(ANGLES[0]), hand_position(ANGLES[0]))
    np.testing.assert_allclose(first.reach([2.0, -2.0, 0.0]), hand_position([MAX_ANGLE, -MAX_ANGLE, 0.0]))


@pytest.mark.parametrize("field, value", [("mode", "fast"), ("noise", -0.1), ("noise", float("inf")), ("settle", 0.0),
                                          ("settle", float("inf")), ("seed", -1), ("joints", 1), ("joints", 51),
                                          ("length_ratio", 0.5)])
def test_bad_configurations_are_refused(field, value):
    with pytest.raises(ValueError, match=f"PlanarArmConfig.{field}"):
        PlanarArmConfig(**{field: value})


def test_exploit_evaluation_executes_the_best_policies_and_never_changes_the_learner():
    experiment = experiments.get("planar-arm")
    config = PlanarArmConfig(noise=0.0)
    policy_space, task_spaces = experiment.spaces(config)
    learner = Learner(LearnerConfig(algorithm="saggriac"), policy_space, task_spaces, seed=0)
    world = experiment.make_world(config)
    for _ in range(300):
        decision = learner.choose()
        learner.absorb(decision, experiment.task_values(world.execute(decision.theta)))
    before = copy.deepcopy(learner.state())
    columns = experiment.evaluate(learner, config, seed=(0, 3, 300))
    goals = experiment.evaluation_sets(config)["hand"]
    expected = np.mean([np.linalg.norm(hand_position(learner.best_policy("hand", g)) - g) for g in goals])
    assert columns["exploit"] == pytest.approx(expected)
    assert columns["nearest"] <= columns["exploit"] + 1e-12  # noise-free: the best policy reaches its nearest outcome
    assert learner.state()[0] == before[0]
    noisy = experiment.evaluate(learner, PlanarArmConfig(), seed=(0, 3, 300))
    assert noisy == experiment.evaluate(learner, PlanarArmConfig(), seed=(0, 3, 300)) != columns


def test_the_test_goals_cover_the_reachable_crescent():
    goals = experiments.get("planar-arm").evaluation_sets(PlanarArmConfig())["hand"]
    assert goals.shape == (200, 2)
    grid = np.linspace(-MAX_ANGLE, MAX_ANGLE, 40)
    hands = hand_position(np.stack(np.meshgrid(grid, grid, grid), axis=-1).reshape(-1, 3))
    assert np.min(np.linalg.norm(hands[:, None] - goals[None], axis=2), axis=0).max() < 0.02
    assert goals[:, 0].min() < 0.2 and goals[:, 1].min() < -0.7 and goals[:, 1].max() > 0.7


def test_a_random_run_writes_its_figure_and_a_replay_of_the_arm(tmp_path, capsys):
    from drake_curio.cli import main

    out = tmp_path / "run"
    assert main(["run", "planar-arm", "--policy", "random", "--episodes", "4", "--html", "--out", str(out)]) == 0
    import json
    import re

    page = (out / "replay.html").read_text()
    shown = json.loads(re.search(r"const events=(\[.*?\]);", page).group(1))
    assert len(page) > 100_000 and [text.split(" ")[1] for _, text in shown] == ["0", "1", "2", "3"]
    assert (out / "reached.png").stat().st_size > 10_000
    assert "4 episodes" in capsys.readouterr().out


def test_longer_chains_are_the_reference_librarys_arms():
    """explauto's mid-dimensional arm: 7 joints, each segment 1/1.5 of the
    previous, normalised to a total length of 1 (0.354 first); the dynamic
    mode has the 3-joint model only."""
    arm = PlanarArm(PlanarArmConfig(joints=7, length_ratio=1.5, noise=0.0))
    assert arm.lengths.sum() == pytest.approx(1.0) and arm.lengths[0] == pytest.approx(0.354, abs=5e-4)
    np.testing.assert_allclose(arm.lengths[1:] / arm.lengths[:-1], 1 / 1.5)
    np.testing.assert_allclose(arm.execute(np.zeros(7)), [1.0, 0.0])
    with pytest.raises(ValueError, match="3 joints of ratio 3"):
        PlanarArmConfig(mode="dynamic", joints=7)
