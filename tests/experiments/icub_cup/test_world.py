"""The iCub-cup world (seed 002 Sec. 6): roadmap moves, toppling by contact,
the experimenter, the grasp and the eye observation."""

import dataclasses as dc

import numpy as np
import pytest
from pydrake.math import RigidTransform

from drake_curio.experiments.icub_cup.roadmap import load_roadmap
from drake_curio.experiments.icub_cup.world import (
    CUP_HALF_HEIGHT, IcubCupConfig, build_icub_cup, can_grasp, experimenter_event, grasp_event,
    palm_position, step)

FAST = IcubCupConfig(eye_size=(15, 20), block=1, experimenter_delay=(1.0, 1.5), experimenter_clearance=0.12,
                     mode="fast")


def node(world):
    return tuple(int(v) for v in world.diagram.GetOutputPort("node").Eval(world.simulator.get_context()))


def run(world, actions, events=None):
    events = [grasp_event(world), experimenter_event(world)] if events is None else events
    for action in actions:
        step(world, action, events)
    return events


def test_actions_move_the_hand_from_node_to_node_on_the_roadmap():
    world = build_icub_cup(FAST)
    roadmap = load_roadmap()
    run(world, ["Hand-open"])  # the first step goes from home to the start node
    start = node(world)
    np.testing.assert_allclose(palm_position(world), roadmap.positions[start], atol=0.01)
    run(world, ["South", "East"])
    assert node(world) == (start[0] - 1, start[1] - 1)
    np.testing.assert_allclose(palm_position(world), roadmap.positions[node(world)], atol=0.01)
    run(world, ["South"] * 6)  # off the grid's edge: the hand stays on its last row
    assert node(world)[1] == 0


def test_the_hand_topples_the_cup_by_contact_and_the_experimenter_puts_it_back():
    world = build_icub_cup(FAST)
    run(world, ["Hand-open", "Hand-close", "North", "North"])  # a fist, to the far row, beside the cup's column
    events = run(world, ["West"] * 6)  # along the far row, through the cup's place
    assert np.degrees(world.cup_tilt()) > 45
    context = world.simulator.get_context()
    experimenter_context = world.experimenter.GetMyContextFromRoot(context)
    toppled_at, restore_at, _ = experimenter_context.get_discrete_state_vector().value()
    assert toppled_at > 0 and 1.0 <= restore_at - toppled_at <= 1.5
    run(world, ["East"] * 6, events)  # the hand leaves; the delay passes
    assert world.experimenter.restorations(world.experimenter.GetMyContextFromRoot(world.simulator.get_context())) == 1
    assert np.degrees(world.cup_tilt()) < 2
    np.testing.assert_allclose(world.cup_pose().translation(), world.cup_place.translation(), atol=0.005)


def test_the_experimenters_delays_repeat_with_the_seed():
    def delay(seed):
        world = build_icub_cup(IcubCupConfig(eye_size=(15, 20), block=1, seed=seed))
        run(world, ["Hand-open", "Hand-close", "North", "North"] + ["West"] * 6)
        x = world.experimenter.GetMyContextFromRoot(world.simulator.get_context()).get_discrete_state_vector().value()
        return x[1] - x[0]

    assert delay(3) == delay(3) != delay(4)


def place_cup_in_the_hand(world, offset=(0.0, 0.0)):
    """The cup standing on the table on the palm's vertical (shifted by ``offset``)."""
    palm = palm_position(world)
    X_WC = RigidTransform([palm[0] + offset[0], palm[1] + offset[1], 0.50 + CUP_HALF_HEIGHT])
    plant_context = world.plant.GetMyMutableContextFromRoot(world.simulator.get_mutable_context())
    world.plant.SetFreeBodyPose(plant_context, world.plant.GetBodyByName("cup"), X_WC)


def test_a_hand_closed_around_the_cup_holds_it_and_carries_it():
    world = build_icub_cup(FAST)
    events = run(world, ["Hand-open"], [grasp_event(world)])  # no experimenter: the cup is ours to place
    place_cup_in_the_hand(world)
    assert can_grasp(world)
    assert can_grasp(world)
    run(world, ["Hand-close", "Hand-close"], events)  # the grasp takes at the step after the hand closed
    assert world.grasped()
    before = world.cup_pose().translation()
    hand_before = palm_position(world)
    run(world, ["North", "North"], events)
    moved = world.cup_pose().translation() - before
    np.testing.assert_allclose(moved, palm_position(world) - hand_before, atol=0.01)
    assert np.linalg.norm(moved) > 0.08 and np.degrees(world.cup_tilt()) < 15  # the palm may tilt 10 degrees
    run(world, ["Hand-open", "Hand-open"], events)
    assert not world.grasped()


def test_a_hand_closed_away_from_the_cup_holds_nothing():
    world = build_icub_cup(FAST)
    events = run(world, ["Hand-open"], [grasp_event(world)])
    place_cup_in_the_hand(world, offset=(0.0, 0.12))  # beside the hand, not in it
    assert not can_grasp(world)
    run(world, ["Hand-close", "Hand-close"], events)
    assert not world.grasped()


def test_the_observation_is_both_eyes_in_grayscale_and_sees_the_cup_fall():
    world = build_icub_cup(FAST)
    run(world, ["Hand-open", "North", "North"])
    upright = world.diagram.GetOutputPort("observation").Eval(world.simulator.get_context()).copy()
    assert upright.shape == (2 * 15 * 20,) and 0 <= upright.min() and upright.max() <= 1
    left, right = upright[:300], upright[300:]
    assert not np.allclose(left, right)  # two viewpoints
    run(world, ["West"] * 6, events=[grasp_event(world)])  # no experimenter: the cup stays down
    run(world, ["East"] * 6, events=[grasp_event(world)])  # the hand back where it was
    fallen = world.diagram.GetOutputPort("observation").Eval(world.simulator.get_context())
    assert np.abs(fallen - upright).max() > 0.2


def test_bad_actions_and_configs_are_refused():
    world = build_icub_cup(FAST)
    run(world, ["Hand-open"])
    with pytest.raises(ValueError, match="action=7.0"):
        step(world, 7, [])
    with pytest.raises(ValueError, match="action_period"):
        IcubCupConfig(action_period=0.0031)


def test_the_eye_observation_is_luma_averaged_over_blocks():
    from pydrake.systems.sensors import ImageRgba8U

    from drake_curio.experiments.icub_cup.systems import EyeObservation

    system = EyeObservation(4, 6, block=2)
    left, right = ImageRgba8U(6, 4), ImageRgba8U(6, 4)
    left.mutable_data[:] = [0, 255, 0, 255]  # green: luma 0.587
    right.mutable_data[:] = 0
    right.mutable_data[:2, :2] = [255, 0, 0, 255]  # one red block top left: luma 0.299
    context = system.CreateDefaultContext()
    system.GetInputPort("left_image").FixValue(context, left)
    system.GetInputPort("right_image").FixValue(context, right)
    out = system.GetOutputPort("observation").Eval(context)
    np.testing.assert_allclose(out[:6], 0.587, atol=1e-12)
    np.testing.assert_allclose(out[6:], [0.299, 0, 0, 0, 0, 0], atol=1e-12)
    with pytest.raises(ValueError, match="block=4 must divide"):
        EyeObservation(6, 6, block=4)


APPROACHES = {
    # from the start node (3, 2) onto the cup's node (7, 3)
    "from the North": ["North", "North"] + ["West"] * 4 + ["South"],
    "from the South": ["West"] * 4 + ["North"],
}


def cup_after(config, route, hand="Hand-open"):
    """The cup's tilt (degrees) and its distance from its place (m) after
    the hand, open or closed, has followed ``route`` (no experimenter)."""
    world = build_icub_cup(config)
    run(world, ["Hand-open", hand] + route, [grasp_event(world)])  # the first step goes to the start
    return np.degrees(world.cup_tilt()), np.linalg.norm(world.cup_pose().translation() - world.cup_place.translation())


def test_the_open_hands_fingertips_push_the_cup_where_they_lead_and_the_palm_closes_around_it():
    """open_hand="fingertips": coming from the North, the open hand's palm
    arrives around the standing cup; coming from the South, its
    fingertips reach the cup first and push it off its place; a fist
    topples it from either side.  "admits-cup" passes the open hand
    through it from the South too, "hull" pushes it from the North."""
    north, south = APPROACHES["from the North"], APPROACHES["from the South"]
    tilt, moved = cup_after(FAST, north)
    assert tilt < 15 and moved < 0.03
    tilt, moved = cup_after(FAST, south)
    assert tilt > 45 or moved > 0.05
    for route in (north, south):
        tilt, moved = cup_after(FAST, route, "Hand-close")
        assert tilt > 45 or moved > 0.05
    tilt, moved = cup_after(dc.replace(FAST, open_hand="admits-cup"), south)
    assert tilt < 15 and moved < 0.03
    tilt, moved = cup_after(dc.replace(FAST, open_hand="hull"), north)
    assert tilt > 45 or moved > 0.05


def test_an_open_hand_moved_onto_the_standing_cup_grasps_it_when_it_closes():
    world = build_icub_cup(FAST)
    events = run(world, ["Hand-open"] + APPROACHES["from the North"])
    assert node(world) == (7, 3) and np.degrees(world.cup_tilt()) < 15
    run(world, ["Hand-close", "East"], events)
    assert world.grasped() and world.cup_pose().translation()[2] > world.cup_place.translation()[2]


def test_the_fixed_eyes_see_the_cup_at_the_image_centre_wherever_the_hand_is():
    """eyes="fixed": with the hand away from the cup at two nodes far apart,
    the red cup's pixels are centred in both eyes' images (within a tenth
    of the image) and do not move; on the head (the former world) they
    move with the roadmap's pose."""
    def red_centres(config, route):
        world = build_icub_cup(config)
        run(world, ["Hand-open"] + route, [])
        context = world.simulator.get_context()
        station = world.diagram.GetSubsystemByName("station")
        centres = []
        for side in ("left", "right"):
            image = station.GetOutputPort(f"{side}_eye.color_image").Eval(station.GetMyContextFromRoot(context))
            rgb = np.asarray(image.data, dtype=float)[..., :3]
            rows, columns = np.nonzero(rgb[..., 0] > rgb[..., 1] + 60)
            centres.append((rows.mean() / rgb.shape[0], columns.mean() / rgb.shape[1]))
        return np.array(centres)

    config = dc.replace(FAST, eye_size=(30, 40))
    routes = (["East", "East"], ["East", "East", "East", "South", "South"])  # from the start node (3, 2)
    first, second = (red_centres(config, route) for route in routes)
    np.testing.assert_allclose(first, 0.5, atol=0.1)
    np.testing.assert_allclose(second, first, atol=0.01)
    first, second = (red_centres(dc.replace(config, eyes="head"), route) for route in routes)
    assert np.abs(second - first).max() > 0.05


def test_the_fast_mode_topples_the_cup_as_the_dynamic_mode_does():
    """A fist along the far row through the cup: the same tilts at 10 ms
    (fast) and 2 ms plant steps, within a few degrees (SAP contact; the
    lagged approximation slides the cup at 10 ms instead)."""
    def tilts(config):
        world = build_icub_cup(config)
        events = run(world, ["Hand-open", "Hand-close", "North", "North"], [grasp_event(world)])
        seen = []
        for action in ["West"] * 6:
            run(world, [action], events)
            seen.append(np.degrees(world.cup_tilt()))
        return np.array(seen)

    fast, dynamic = tilts(FAST), tilts(dc.replace(FAST, mode="dynamic"))
    assert fast.max() > 80 and dynamic.max() > 80
    np.testing.assert_allclose(fast, dynamic, atol=5)


def test_a_toppled_cup_rolls_to_rest_on_the_table():
    """The first 30 steps of a random walk that topples the cup early
    (benchmarks/icub_cup_fast.py's first sequence): with the cup's damping
    it ends on the table; without it, the rigid cylinder rolls off."""
    from drake_curio.experiments.icub_cup.environment import IcubCupEnvironment
    from drake_curio.experiments.icub_cup.systems import ACTIONS

    actions = np.random.default_rng((0, 11)).integers(len(ACTIONS), size=30)

    def cup_height(config):
        environment = IcubCupEnvironment(config)
        for action in actions:
            environment.act([action])
        return environment.world.cup_pose().translation()[2], environment.counts["topples"]

    height, topples = cup_height(dc.replace(FAST, experimenter_delay=(60.0, 120.0)))
    assert topples == 1 and height > 0.5
    height, _ = cup_height(dc.replace(FAST, experimenter_delay=(60.0, 120.0), cup_damping=0.0))
    assert height < 0.5


def test_the_former_worlds_config_file_is_the_former_world():
    """docs/results/icub-cup-former-world.json (what the page tells a user
    to pass with --config) sets every field IcubCupConfig.former() changes."""
    import json
    from pathlib import Path

    from drake_curio.runner.config import from_mapping

    values = json.loads((Path(__file__).parents[3] / "docs/results/icub-cup-former-world.json").read_text())["world"]
    assert from_mapping(IcubCupConfig, values, "world") == IcubCupConfig.former()  # as --config reads it


def test_the_chosen_reading_file_is_the_learners_defaults_and_the_former_file_the_former_learner():
    """docs/results/icub-cup-reading.json (the page's --config for its runs)
    holds the learner's defaults; the former world's file keeps the former
    learner (among them Sec. 5.1's LSPI-Exploration as the first option)."""
    import json
    from pathlib import Path

    from drake_curio.experiments.icub_cup.experiment import CcsaLearnerConfig
    from drake_curio.runner.config import from_mapping

    results = Path(__file__).parents[3] / "docs/results"
    chosen = json.loads((results / "icub-cup-reading.json").read_text())["learner"]
    assert from_mapping(CcsaLearnerConfig, chosen, "learner") == CcsaLearnerConfig()
    former = from_mapping(CcsaLearnerConfig, json.loads((results / "icub-cup-former-world.json").read_text())["learner"],
                          "learner")
    assert former.first_option == "lspi-exploration" and (former.delta, former.tau, former.mca_rate) == (0.1, 50, 0.1)
