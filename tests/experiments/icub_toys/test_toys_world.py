"""The icub-toys world: the caregiver puts a toy down and it comes to rest
by contact, seen by the overhead camera (seed 000 Secs. V-VI)."""

import numpy as np
import pytest

from drake_curio.experiments.icub_toys.views import AREA_IN_IMAGE, TABLE_TOP, TOYS
from drake_curio.experiments.icub_toys.world import PLAIN_WORLD, SIDES, IcubToysConfig, IcubToysWorld, presentation
from drake_curio.learning.recognition import segment


@pytest.fixture(scope="module")
def world():
    return IcubToysWorld(IcubToysConfig(**PLAIN_WORLD))


def test_the_biased_caregiver_always_shows_the_same_view_and_the_unbiased_one_varies():
    rng = np.random.default_rng(0)
    assert len({presentation("car", "biased", rng) for _ in range(5)}) == 1
    shown = [presentation("car", "unbiased", rng) for _ in range(60)]
    assert len({pose[:3] for pose in shown}) == 60 and {pose[3] for pose in shown} == set(range(len(SIDES)))
    with pytest.raises(ValueError, match="unknown toy 'kite'"):
        presentation("kite", "biased", rng)


@pytest.mark.parametrize("side", [0, 2, 5])
def test_a_toy_put_down_on_a_side_comes_to_rest_on_the_table_in_view(world, side):
    colour, depth = world.show("car", (0.45, 0.05, 0.7, side))
    resting = world.toy_pose("car").translation()
    world.simulator.AdvanceTo(world.context.get_time() + 0.3)
    assert np.linalg.norm(world.toy_pose("car").translation() - resting) < 0.003  # at rest (contact jitters by less)
    assert abs(resting[0] - 0.45) < 0.05 and abs(resting[1] - 0.05) < 0.05 and TABLE_TOP - 0.02 < resting[2] < TABLE_TOP + 0.2
    assert segment(depth, 0.008, 0.3, AREA_IN_IMAGE).sum() > 1000
    for other in set(TOYS) - {"car"}:  # parked, out of view
        assert world.toy_pose(other).translation()[0] > 0.9


def test_a_bad_world_configuration_is_refused_in_one_line():
    with pytest.raises(ValueError, match="teacher='kind'; allowed: unbiased, biased"):
        IcubToysConfig(teacher="kind")
    with pytest.raises(ValueError, match="settle=0"):
        IcubToysConfig(settle=0)


def test_a_settle_without_a_rest_check_lasts_its_time_and_with_one_ends_at_rest_or_at_its_limit(world):
    import dataclasses as dc

    world.present("car", (0.35, 0.0, 0.0, 2))
    assert world.settle("car") == pytest.approx(world.config.settle)
    original = world.config
    try:
        world.config = dc.replace(original, settle=0.2, rest_speed=0.002, settle_limit=3.0)
        world.put_down(world.simulator.get_mutable_context(), "car", 0.35, 0.0, 0.0, 2)
        world.simulator.Initialize()
        took = world.settle("car")
        assert 0.2 <= took < 3.0
        resting = world.toy_pose("car")
        world.simulator.AdvanceTo(world.context.get_time() + 0.5)
        assert world.mean_speed("car", resting, world.toy_pose("car"), 0.5) < 0.004
        world.config = dc.replace(original, settle=0.2, rest_speed=1e-9, settle_limit=0.5)
        assert world.settle("car") == pytest.approx(0.5)  # never at rest: the limit ends it
    finally:
        world.config = original


def test_the_mean_speed_bounds_every_point_by_the_centre_s_displacement_and_the_turn(world):
    from pydrake.math import RigidTransform, RotationMatrix

    com = world.station.plant.GetBodyByName("car").default_com()
    start = RigidTransform([0.3, 0.0, 0.5])
    assert world.mean_speed("car", start, RigidTransform([0.31, 0.0, 0.5]), 0.1) == pytest.approx(0.1)
    turn = RigidTransform(RotationMatrix.MakeZRotation(0.1), [0.3, 0.0, 0.5])
    turned_about_com = RigidTransform(turn.rotation(), start @ com - turn.rotation() @ com)
    assert world.mean_speed("car", start, turned_about_com, 0.1) == pytest.approx(world.radii["car"], rel=1e-6)


def test_an_unknown_toy_set_is_refused_by_name():
    from drake_curio.experiments.icub_toys.views import toy_url, toys_scenario

    with pytest.raises(ValueError, match="toys='felt'; allowed: plain, textured"):
        IcubToysConfig(toys="felt")
    with pytest.raises(ValueError, match="unknown toy set 'felt'; valid: plain, textured"):
        toys_scenario("felt")
    assert toy_url("car", "textured") == "package://drake_curio/toys/textured/car.sdf"
    assert toy_url("car") == "package://drake_curio/toys/car.sdf"
