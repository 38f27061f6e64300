"""The kinematic mode's forward kinematics and surface against Drake's and the source's."""

import numpy as np
import pytest

from drake_curio.experiments.poppy_tablet.kinematics import TipKinematics
from drake_curio.experiments.poppy_tablet.tablet import ActiveArea, on_surface, touching
from drake_curio.experiments.poppy_tablet.world import TIP_FRAME, TIP_RADIUS, PoppyTablet, PoppyTabletConfig


@pytest.fixture(scope="module")
def world():
    return PoppyTablet(PoppyTabletConfig(mode="kinematic", noise=None))


def test_the_numpy_chain_equals_the_plants_forward_kinematics(world):
    station = world.world.station
    plant = station.plant
    context = plant.CreateDefaultContext()
    kinematics = TipKinematics(plant, station.controlled_joints, TIP_FRAME)
    q = np.random.default_rng(0).uniform(world.space.lower, world.space.upper, size=(200, 6))
    tip = plant.GetFrameByName(TIP_FRAME)
    expected = []
    for qk in q:
        for name, value in zip(station.controlled_joints, qk):
            plant.GetJointByName(name).set_angle(context, value)
        expected.append(tip.CalcPoseInWorld(context).translation())
    np.testing.assert_allclose(kinematics.tips(q), np.array(expected), atol=1e-12, rtol=0)


def test_a_joint_off_the_tips_path_is_refused(world):
    station = world.world.station
    with pytest.raises(ValueError, match="not on the path"):
        TipKinematics(station.plant, [*station.controlled_joints, "no_such_joint"], TIP_FRAME)


@pytest.mark.parametrize("surface", ["stop", "slide"])
def test_no_sensed_sample_lies_below_the_surface(world, surface):
    """Policies whose forward kinematics go deep below the tablet: with the
    surface respected, every touched sample sits at touching height, none below."""
    rng = np.random.default_rng(4)
    area, deep = world.area, 0
    for theta in rng.uniform(size=(600, 37)):
        _, q = world.joint_trajectory(theta)
        raw = world.tip_positions(q)
        over = area.contains(raw[:, :2])
        deep += bool(np.any(over & (raw[:, 2] < TIP_RADIUS - 0.01)))
        held = on_surface(raw, area, TIP_RADIUS, surface)
        touched = touching(held, area, TIP_RADIUS)
        assert np.all(held[touched, 2] == pytest.approx(TIP_RADIUS)) and np.all(held[over, 2] >= TIP_RADIUS)
    assert deep >= 5  # the fixture holds paths more than 1 cm into the tablet


def test_stop_holds_the_ball_where_it_met_the_surface_and_slide_lets_it_follow():
    area = ActiveArea()
    path = np.array([[0.05, 0.05, 0.02], [0.06, 0.05, 0.003], [0.08, 0.05, -0.03], [0.10, 0.05, -0.01],
                     [0.11, 0.05, 0.02]])
    stop, slide, through = (on_surface(path, area, 0.004, s) for s in ("stop", "slide", "pass"))
    np.testing.assert_array_equal(stop[1:4, :2], [[0.06, 0.05]] * 3)
    np.testing.assert_array_equal(slide[1:4, :2], path[1:4, :2])
    np.testing.assert_array_equal(stop[1:4, 2], [0.004] * 3)
    np.testing.assert_array_equal(through, path)
