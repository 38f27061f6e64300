"""The camera of the icub-toys world as a real one looks (drake_curio.experiments.icub_toys.appearance):
per view a light setup, a gain, a small camera displacement and noise, each seeded by the view."""

import dataclasses as dc

import numpy as np
import pytest

from drake_curio.experiments.icub_toys.world import PLAIN_WORLD, IcubToysConfig, IcubToysWorld

POSE = (0.42, 0.02, 0.4, 0)
EXACT = IcubToysConfig(**PLAIN_WORLD)
"""The renderer's images: every amount 0."""
VARIED = dc.replace(EXACT, lightings=3, gain=0.1, view_shift=0.01, view_turn=1.0, rgb_noise=6.0, depth_noise=0.004)


@pytest.fixture(scope="module")
def clean():
    world = IcubToysWorld(EXACT)
    world.present("bear", POSE)
    return world


@pytest.fixture(scope="module")
def varied():
    world = IcubToysWorld(VARIED)
    world.present("bear", POSE)
    return world


def renderer(world):
    """The camera's images straight from the Diagram's ports."""
    colour = np.array(world.diagram.GetOutputPort("color_image").Eval(world.context).data[:, :, :3])
    depth = np.array(world.diagram.GetOutputPort("depth_image").Eval(world.context).data[:, :, 0])
    return colour, depth


def test_with_every_amount_zero_the_images_are_the_renderers(clean):
    colour, depth = clean.images()
    reference_colour, reference_depth = renderer(clean)
    assert np.array_equal(colour, reference_colour) and np.array_equal(depth, reference_depth)


def test_each_view_has_its_own_look_drawn_from_its_own_generator_and_the_camera_is_put_back(varied, clean):
    varied.views = 5
    first = varied.images()
    again = [varied.images() for _ in range(3)]
    varied.views = 5
    assert all(np.array_equal(a, b) for a, b in zip(first, varied.images()))  # view 5 again: the same look
    assert not any(np.array_equal(first[0], view[0]) for view in again)
    reference = renderer(clean)[0].astype(float)
    assert min(np.abs(view[0].astype(float) - reference).mean() for view in [first, *again]) > 3  # it varies
    sensor = varied._camera
    own = sensor.GetMyContextFromRoot(varied.context)
    assert sensor.GetX_PB(own).IsExactlyEqualTo(sensor.default_X_PB())
    assert sensor.GetColorRenderCamera(own).core().renderer_name() == \
        sensor.default_color_render_camera().core().renderer_name()
    assert np.array_equal(renderer(varied)[0], renderer(clean)[0])  # the ports themselves unchanged


def test_the_noise_has_the_configured_spread_in_colour_and_grows_with_depth_squared(clean):
    still = dc.replace(EXACT, rgb_noise=6.0, depth_noise=0.004)
    world = IcubToysWorld(still)
    world.present("bear", POSE)
    colour, depth = world.images()
    reference_colour, reference_depth = renderer(clean)
    unclipped = (reference_colour > 30) & (reference_colour < 225)
    noise = colour.astype(float)[unclipped] - reference_colour[unclipped]
    assert abs(noise.std() - 6.0) < 0.3 and abs(noise.mean()) < 0.2
    seen = np.isfinite(reference_depth) & (reference_depth > 0)
    scaled = (depth[seen] - reference_depth[seen]) / reference_depth[seen] ** 2
    assert abs(scaled.std() - 0.004) < 0.0003


def test_the_state_carries_the_count_of_views(varied):
    varied.views = 11
    state = varied.state
    varied.views = 0
    varied.state = state
    assert varied.views == 11
    del state["views"]  # a checkpoint from before views were counted
    varied.state = state
    assert varied.views == 0


def test_bad_amounts_are_refused_in_one_line():
    with pytest.raises(ValueError, match="lightings"):
        IcubToysConfig(lightings=4)
    with pytest.raises(ValueError, match="rgb_noise"):
        IcubToysConfig(rgb_noise=-1.0)
