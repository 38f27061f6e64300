"""TabletTouchSensor alone, driven by a scripted tip trajectory (no robot)."""

import numpy as np
import pytest
from pydrake.math import RigidTransform, RollPitchYaw
from pydrake.systems.analysis import Simulator

from drake_curio.experiments.poppy_tablet.tablet import ActiveArea
from drake_curio.experiments.poppy_tablet.touch_sensor import TabletTouchSensor

AREA = ActiveArea()
# The active area rotated and lifted like the poppy-tablet scene's (x along world +y).
X_WA = RigidTransform(RollPitchYaw(0, 0, np.pi / 2), [0.268, -0.1685, 0.73])
RADIUS = 0.004


def _scripted(tip_positions_in_area, period=0.01, offset=None, capacity=1024):
    """Feed one tip position (active-area frame) per sensor sample; return the sensor's context."""
    sensor = TabletTouchSensor(X_WA, body_index=1, tip_radius=RADIUS, area=AREA, period=period, capacity=capacity)
    simulator = Simulator(sensor)
    context = simulator.get_mutable_context()
    if offset is not None:
        sensor.set_tip_offset(context, offset)
    sensor.GetInputPort("episode_start").FixValue(context, [0.0])
    poses = sensor.GetInputPort("body_poses")
    poses.FixValue(context, [RigidTransform(), X_WA @ RigidTransform([0.1, 0.05, 0.5])])
    simulator.AdvanceTo(0.5 * period)  # the first sample starts the episode
    for k, p_A in enumerate(tip_positions_in_area, start=1):
        poses.FixValue(context, [RigidTransform(), RigidTransform(X_WA.multiply(np.asarray(p_A, dtype=float)))])
        simulator.AdvanceTo((k + 0.5) * period)
    return sensor, context


def _line(start, end, n, z):
    return [np.r_[p, z] for p in np.linspace(start, end, n)]


def test_a_straight_stroke_gives_its_start_end_and_length():
    start, end = np.array([0.03, 0.02]), np.array([0.18, 0.11])
    sensor, context = _scripted(_line(start, end, 31, RADIUS - 0.0005))
    out = sensor.GetOutputPort("observables").Eval(context)
    assert out[0] == 1.0
    np.testing.assert_allclose(out[1:3], start / AREA.size, atol=1e-9)
    np.testing.assert_allclose(out[3:5], end / AREA.size, atol=1e-9)
    np.testing.assert_allclose(out[5], np.linalg.norm(end - start) / np.hypot(*AREA.size), atol=1e-9)
    outcome = sensor.GetOutputPort("outcome").Eval(context)
    assert len(outcome.points) == 31 and set(outcome.strokes) == {0}


def test_touches_beyond_the_capacity_are_not_stored():
    start, end = np.array([0.03, 0.02]), np.array([0.18, 0.11])
    line = _line(start, end, 31, RADIUS - 0.0005)
    sensor, context = _scripted(line, capacity=5)
    outcome = sensor.GetOutputPort("outcome").Eval(context)
    np.testing.assert_allclose(outcome.points, [p[:2] / AREA.size for p in line[:5]], atol=1e-9)


def test_lifting_and_touching_again_is_one_list_without_the_gap():
    first = _line([0.02, 0.02], [0.08, 0.02], 7, 0.0)  # 6 cm
    lifted = _line([0.09, 0.03], [0.11, 0.05], 3, 0.02)
    second = _line([0.12, 0.06], [0.12, 0.10], 5, -0.001)  # 4 cm, below the surface counts too
    sensor, context = _scripted(first + lifted + second)
    outcome = sensor.GetOutputPort("outcome").Eval(context)
    assert len(outcome.points) == 12
    assert list(outcome.strokes) == [0] * 7 + [1] * 5
    np.testing.assert_allclose(outcome.m_start, np.array([0.02, 0.02]) / AREA.size)
    np.testing.assert_allclose(outcome.m_end, np.array([0.12, 0.10]) / AREA.size)
    np.testing.assert_allclose(outcome.length, 0.10 / np.hypot(*AREA.size), atol=1e-9)


def test_no_touch_and_touches_outside_the_area_give_no_outcome():
    hovering = _line([0.02, 0.02], [0.2, 0.1], 10, RADIUS + 0.001)
    outside = _line([-0.03, 0.05], [-0.01, 0.05], 5, 0.0) + _line([0.1, 0.14], [0.1, 0.16], 5, 0.0)
    sensor, context = _scripted(hovering + outside)
    assert sensor.GetOutputPort("observables").Eval(context)[0] == 0.0
    outcome = sensor.GetOutputPort("outcome").Eval(context)
    assert not outcome.touched and outcome.task("omega1") is None


def test_a_new_episode_clears_the_list_and_the_offset_moves_the_tip():
    sensor, context = _scripted(_line([0.05, 0.05], [0.06, 0.05], 3, 0.0), offset=[0.0, 0.0, 0.01])
    assert not sensor.GetOutputPort("outcome").Eval(context).touched  # lifted 1 cm by the offset
    sensor, context = _scripted(_line([0.05, 0.05], [0.06, 0.05], 3, 0.0))
    assert sensor.GetOutputPort("outcome").Eval(context).touched
    simulator = Simulator(sensor, context)
    sensor.GetInputPort("episode_start").FixValue(context, [context.get_time()])
    simulator.AdvanceTo(context.get_time() + 0.01)
    assert not sensor.GetOutputPort("outcome").Eval(context).touched


def test_bad_construction_is_refused():
    with pytest.raises(ValueError, match="period"):
        TabletTouchSensor(X_WA, body_index=0, period=0.0)
    with pytest.raises(ValueError, match="size"):
        ActiveArea(size=(0.2, -0.1))
