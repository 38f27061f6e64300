"""Seed 000's strategies in the simulated world: push moves a toy by
contact, take-lift-drop carries it by the grasp constraint and drops it,
ask is the caregiver's; what the arm cannot reach it does not attempt; the
world's state continues a run exactly."""

import numpy as np
import pytest
from pydrake.trajectories import PiecewisePolynomial

from drake_curio.experiments.icub_toys.manipulation import ArmController, Motion
from drake_curio.experiments.icub_toys.world import PLAIN_WORLD, IcubToysConfig, IcubToysWorld


@pytest.fixture(scope="module")
def world():
    return IcubToysWorld(IcubToysConfig(seed=2, **PLAIN_WORLD))


def test_the_arm_controller_follows_its_motion_holds_its_end_and_grips_in_its_window():
    home = np.array([0.1, -0.2])
    arm = ArmController(2, home)
    context = arm.CreateDefaultContext()
    desired, grip = arm.GetOutputPort("desired_state"), arm.GetOutputPort("grip")
    np.testing.assert_allclose(desired.Eval(context), [0.1, -0.2, 0.0, 0.0])
    knots = np.array([[0.1, 0.5, 0.3], [-0.2, 0.4, -0.2]])
    trajectory = PiecewisePolynomial.CubicHermite([1.0, 2.0, 3.0], knots, np.zeros_like(knots))
    arm.start(context, Motion("push", "dog", trajectory, grip=(1.5, 2.5)))
    for t, gripping in ((1.2, 0.0), (1.7, 1.0), (2.5, 0.0)):
        context.SetTime(t)
        np.testing.assert_allclose(desired.Eval(context), np.r_[trajectory.value(t).ravel(),
                                                                 trajectory.EvalDerivative(t, 1).ravel()])
        assert grip.Eval(context)[0] == gripping
    assert np.any(np.abs(trajectory.EvalDerivative(1.7, 1).ravel()) > 0.1)  # the velocity is there to check
    context.SetTime(7.0)
    np.testing.assert_allclose(desired.Eval(context), [0.3, -0.2, 0.0, 0.0])
    arm.start(context, None)
    np.testing.assert_allclose(desired.Eval(context), [0.1, -0.2, 0.0, 0.0])


def test_a_push_moves_the_toy_towards_its_target_by_contact(world):
    world.show("cubes", (0.32, -0.06, 0.3, 0))
    before = np.array(world.toy_state("cubes"))
    target = np.array([0.40, 0.06])
    moved, held = world.manipulate("push", "cubes", [*target, 0.5])
    after = np.array(world.toy_state("cubes"))
    assert moved and not held
    assert np.linalg.norm(after[:2] - before[:2]) > 0.04
    assert np.linalg.norm(after[:2] - target) < np.linalg.norm(before[:2] - target) - 0.04
    assert after[2] > 0.45  # still on the table


def test_take_lift_drop_carries_the_toy_by_the_grasp_and_lets_it_fall(world):
    world.show("ball", (0.38, 0.08, 0.0, 0))
    before = np.array(world.toy_state("ball"))
    target = np.array([0.31, -0.08])
    moved, held = world.manipulate("take-lift-drop", "ball", [*target, 1.0])
    after = np.array(world.toy_state("ball"))
    assert moved and held
    # the hand's contact with the toy is filtered: only the grasp carries it
    assert np.linalg.norm(after[:2] - target) < 0.06 < np.linalg.norm(before[:2] - target)
    assert after[2] > 0.45
    plant = world.station.plant
    plant_context = plant.GetMyContextFromRoot(world.context)
    assert not any(plant.GetConstraintActiveStatus(plant_context, c) for c in world.grasps.values())


def test_a_target_out_of_reach_is_not_attempted_and_the_scene_stays(world):
    world.show("car", (0.35, 0.0, 0.0, 0))
    before, time = world.toy_state("car"), world.context.get_time()
    assert world.manipulate("push", "car", [1.2, 0.9, 0.5]) == (False, False)
    assert world.toy_state("car") == before and world.context.get_time() == time
    with pytest.raises(ValueError, match="bear is not on the table"):
        world.manipulate("push", "bear", [0.3, 0.0, 0.5])


def test_a_trial_switches_to_the_asked_toy_and_reports_what_happened(world):
    world.show("dog", (0.35, 0.0, 0.0, 0))
    trial = world.perform("push", "bear", [0.33, 0.05, 0.2])
    assert trial.switched and trial.toy == "bear" and world.shown == "bear"
    assert trial.colour.shape == (480, 640, 3) and trial.depth.shape == (480, 640)
    again = world.perform("ask", "bear", None)
    assert again.moved and not again.switched
    with pytest.raises(ValueError, match="unknown strategy 'throw'"):
        world.perform("throw", "bear", None)


def test_the_world_state_continues_a_run_exactly(world):
    world.perform("ask", "car", None)
    state = world.state
    twin = IcubToysWorld(IcubToysConfig(seed=9, **PLAIN_WORLD))
    twin.state = state
    first, second = world.perform("push", "car", [0.40, -0.05, 0.7]), twin.perform("push", "car", [0.40, -0.05, 0.7])
    assert first.pose == second.pose and np.array_equal(first.depth, second.depth)
    with pytest.raises(ValueError, match="toy on the table is 'kite'"):
        twin.state = {**state, "shown": "kite"}


def test_the_default_world_s_state_continues_a_run_exactly():
    """With the rest check and the camera's per-view draws: the same config, the state carried over."""
    world = IcubToysWorld(IcubToysConfig(seed=5))
    world.perform("ask", "bear", None)
    twin = IcubToysWorld(IcubToysConfig(seed=5))
    twin.state = world.state
    first, second = (w.perform("take-lift-drop", "bear", [0.33, 0.05, 0.4]) for w in (world, twin))
    assert first.pose == second.pose and np.array_equal(first.colour, second.colour)
    assert np.array_equal(first.depth, second.depth, equal_nan=True)


def test_the_moves_from_and_to_the_looking_pose_pass_over_the_toys(world, monkeypatch):
    """Every leg of a plan between knots at or above HOVER crosses the toys' ground at least PASS_OVER
    above the table; without the detours the joint-space line from the looking pose dips lower for
    some of the same plans (it struck the bear)."""
    from drake_curio.experiments.icub_toys import manipulation

    planner = world.planner
    plant = world.station.plant
    q_look = plant.GetPositions(plant.GetMyContextFromRoot(world.context))[world._controlled]
    rng = np.random.default_rng(3)

    def lowest(detours: int) -> list[float]:
        monkeypatch.setattr(manipulation, "DETOURS", detours)
        found = []
        for _ in range(10):
            centre, target = np.r_[rng.uniform(0.28, 0.42), rng.uniform(-0.12, 0.12), 0.55], rng.uniform(
                [0.28, -0.12], [0.42, 0.12])
            motion = planner.push("bear", centre, target, 0.5, q_look, 0.0)
            if motion is None:
                continue
            knots = [motion.trajectory.value(t).ravel() for t in motion.trajectory.get_segment_times()]
            high = [planner.palm(q)[2] - manipulation.TABLE_HEIGHT >= manipulation.HOVER - manipulation.POSITION_TOLERANCE
                    for q in knots]
            high[0] = high[-1] = True  # the looking pose
            first, last = high.index(False), len(high) - high[::-1].index(False)
            legs = [*zip(knots[:first - 1], knots[1:first]), *zip(knots[last:-1], knots[last + 1:])]
            found.append(min(planner.lowest_pass(a, b) for a, b in legs))
        return found

    rng = np.random.default_rng(3)
    with_detours = lowest(manipulation.DETOURS)
    rng = np.random.default_rng(3)
    without = lowest(0)
    assert len(with_detours) >= 7 and min(with_detours) >= manipulation.PASS_OVER
    assert min(without) < manipulation.PASS_OVER - 0.02
