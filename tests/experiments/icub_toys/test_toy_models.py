"""The textured toys (drake_curio.experiments.icub_toys.toy_models): the
committed files are what the module writes, the meshes face outwards with
their tiles where the design puts them, the spheres collide as polyhedra,
and a toy's sides look different through the camera."""

import numpy as np
import pytest

from drake_curio.experiments.icub_toys import toy_models
from drake_curio.scenes.packages import models_dir

TEXTURED = models_dir() / "toys" / "textured"


def _read_obj(path):
    vertices, uvs, faces = [], [], []
    for line in path.read_text().splitlines():
        kind, *rest = line.split() or [""]
        if kind == "v":
            vertices.append([float(x) for x in rest])
        elif kind == "vt":
            uvs.append([float(x) for x in rest])
        elif kind == "f":
            faces.append([int(corner.split("/")[0]) - 1 for corner in rest])
    return np.array(vertices), np.array(uvs), np.array(faces)


def test_the_committed_models_are_what_the_module_writes(tmp_path):
    """Text files to the byte, images to the pixel (PNG encoders may differ)."""
    import cv2

    toy_models.write_toys(models_dir() / "toys", tmp_path)
    written = sorted(p.name for p in tmp_path.iterdir())
    assert written == sorted(p.name for p in TEXTURED.iterdir())
    for name in written:
        if name.endswith(".png"):
            np.testing.assert_array_equal(cv2.imread(str(tmp_path / name)), cv2.imread(str(TEXTURED / name)))
        else:
            assert (tmp_path / name).read_text() == (TEXTURED / name).read_text(), name
    plain = (models_dir() / "directives" / "icub_toys.dmd.yaml").read_text()
    assert toy_models.directives(plain) == (models_dir() / "directives" / "icub_toys_textured.dmd.yaml").read_text()


def test_a_box_faces_outwards_and_each_face_takes_its_own_tile():
    atlas = toy_models.Atlas([np.zeros((toy_models.TILE, toy_models.TILE, 3), np.uint8)] * 6)
    centre = np.array([0.1, -0.2, 0.3])
    atlas.box(centre, (0.2, 0.1, 0.06), {face: k for k, face in enumerate(toy_models.FACES)})
    vertices, uvs, faces = (np.concatenate(part) for part in (atlas.vertices, atlas.uvs, atlas.faces))
    for k, face in enumerate(toy_models.FACES):
        triangles = faces[2 * k:2 * k + 2]
        corners = vertices[triangles]
        normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
        outward = corners.mean(axis=1) - centre
        assert np.all(np.einsum("ij,ij->i", normals, outward) > 0), face
        axis = "xyz".index(face[1])
        assert np.allclose(np.sign(normals[:, axis]), 1 if face[0] == "+" else -1), face
        row, column = divmod(k, atlas.columns)  # the tile's cell of the atlas
        u, v = uvs[triangles].reshape(-1, 2).T
        assert np.all((u > column / atlas.columns) & (u < (column + 1) / atlas.columns)), face
        assert np.all((1 - v > row / atlas.rows) & (1 - v < (row + 1) / atlas.rows)), face


def test_a_tile_is_seen_unmirrored_from_outside():
    """u x v along the outward normal: the tile's u (its image's columns) then v (up its rows) turn
    counter-clockwise seen from outside, so a letter printed on a face reads right."""
    for face, (normal, u, v) in toy_models._AXES.items():
        assert np.allclose(np.cross(u, v), normal), face


def test_the_icosphere_is_closed_on_the_unit_sphere_and_faces_outwards():
    vertices, faces = toy_models.icosphere(1)
    assert vertices.shape == (42, 3) and faces.shape == (80, 3)
    assert np.allclose(np.linalg.norm(vertices, axis=1), 1)
    corners = vertices[faces]
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    assert np.all(np.einsum("ij,ij->i", normals, corners.mean(axis=1)) > 0)
    edges = {tuple(sorted(e)) for f in faces for e in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0]))}
    assert len(vertices) - len(edges) + len(faces) == 2  # Euler: a closed surface of genus 0


def test_the_uv_sphere_lies_on_the_unit_sphere_faces_outwards_and_wraps_its_texture_once():
    vertices, faces, uvs = toy_models.uv_sphere(8)
    assert np.allclose(np.linalg.norm(vertices, axis=1), 1)
    corners = vertices[faces]
    normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    area = np.linalg.norm(normals, axis=1)
    assert np.all(np.einsum("ij,ij->i", normals, corners.mean(axis=1))[area > 1e-9] > 0)
    assert np.isclose(area.sum() / 2, 4 * np.pi, rtol=0.05)  # it covers the sphere once
    assert uvs.min() == 0 and uvs.max() == 1
    longitude = np.arctan2(vertices[:, 2], vertices[:, 1]) % (2 * np.pi)
    seam = np.isclose(uvs[:, 0], 1) | (np.linalg.norm(vertices[:, 1:], axis=1) < 1e-9)
    assert np.allclose(uvs[~seam, 0], longitude[~seam] / (2 * np.pi))


def test_every_furred_visual_has_texture_coordinates():
    """Drake's renderer draws a sphere or a cylinder given a diffuse map plain white (it has no texture
    coordinates): a furred part is a box or a mesh."""
    import re

    for toy in ("dog", "bear"):
        for visual in re.findall(r"<visual.*?</visual>", (TEXTURED / f"{toy}.sdf").read_text()):
            if "diffuse_map" in visual:
                assert "<box>" in visual or "uv_sphere.obj" in visual, (toy, visual)


def test_the_ball_mesh_has_a_purple_and_a_blue_half():
    """The half x >= 0 takes the atlas's first tile (purple), x <= 0 its second (blue)."""
    vertices, uvs, faces = _read_obj(TEXTURED / "ball.obj")
    centre = vertices[faces].mean(axis=1)
    first = (uvs[faces][:, :, 0] < 0.5).all(axis=1)
    assert np.all(centre[first, 0] > 0) and np.all(centre[~first, 0] < 0)
    assert np.allclose(np.linalg.norm(vertices - [0, 0, 0.05], axis=1), 0.05, atol=1e-6)


def test_the_shared_colours_are_shared():
    assert toy_models.BLOCKS[(1, 1)]["+z"][0] == toy_models.YELLOW  # the car's body colour
    assert {colour for faces in toy_models.BLOCKS.values() for colour, _ in faces.values()} == {
        toy_models.YELLOW, toy_models.RED, toy_models.GREEN}
    assert toy_models.FUR[(0.8, 0.1, 0.1)] == "red"  # the bear's red fur is drawn in the cubes' RED


def test_a_bad_drawing_is_refused_by_name():
    with pytest.raises(ValueError, match="unknown drawing 'zebra'"):
        toy_models.panel(toy_models.YELLOW, "zebra")


@pytest.fixture(scope="module")
def world():
    from drake_curio.experiments.icub_toys.world import PLAIN_WORLD, IcubToysConfig, IcubToysWorld

    return IcubToysWorld(IcubToysConfig(**{**PLAIN_WORLD, "toys": "textured"}))


def _mean_colour(world, toy, side):
    from drake_curio.experiments.icub_toys.views import AREA_IN_IMAGE
    from drake_curio.learning.recognition import segment

    colour, depth = world.show(toy, (0.35, 0.0, 0.3, side))
    mask = segment(depth, 0.008, 0.3, AREA_IN_IMAGE)
    return colour[mask].mean(axis=0) / 255, mask.sum()


def test_the_cubes_look_yellow_from_one_large_face_and_red_and_green_from_the_other(world):
    """Upright the camera sees four yellow blocks; turned over, red and green ones: more red and green
    than yellow's blue-poor mix (yellow: red and green high, blue low; red and green: one of them low)."""
    top, top_pixels = _mean_colour(world, "cubes", 0)
    under, under_pixels = _mean_colour(world, "cubes", 1)
    assert top[0] > 0.6 and top[1] > 0.5 and top[2] < 0.3
    assert abs(under[0] - under[1]) < 0.25 and under[1] < top[1] - 0.15
    lateral, lateral_pixels = _mean_colour(world, "cubes", 4)  # on a lateral face: two blocks seen
    assert lateral_pixels < 0.7 * top_pixels and abs(under_pixels - top_pixels) < 0.2 * top_pixels


def test_the_bear_looks_red(world):
    """Its fur red, not the white of a diffuse map on geometry without texture coordinates."""
    front, _ = _mean_colour(world, "bear", 0)
    assert front[0] > 0.45 and front[1] < 0.3 and front[2] < 0.3, front


def test_the_textured_ball_sent_rolling_comes_to_rest_within_the_settle_limit(world):
    """At rest within the settle limit, and slower than the rest bound over the next second (a polyhedron
    may still rock onto a face: 8.5 mm/s with drake 1.58); its reach radius that of its sphere."""
    import dataclasses as dc

    world.config = dc.replace(world.config, rest_speed=0.01, settle_limit=5.0)
    try:
        world.present("ball", (0.35, 0.0, 0.0, 0))
        body = world.station.plant.GetBodyByName("ball")
        plant_context = world.station.plant.GetMyMutableContextFromRoot(world.simulator.get_mutable_context())
        from pydrake.multibody.math import SpatialVelocity

        world.station.plant.SetFreeBodySpatialVelocity(plant_context, body, SpatialVelocity([0, 3, 0], [0.3, 0, 0]))
        took = world.settle("ball")
        assert took < 5.0
        resting = world.toy_pose("ball")
        world.simulator.AdvanceTo(world.context.get_time() + 1.0)
        assert world.mean_speed("ball", resting, world.toy_pose("ball"), 1.0) < world.config.rest_speed
    finally:
        world.config = dc.replace(world.config, rest_speed=0.0)
    assert world.radii["ball"] == pytest.approx(0.05, abs=1e-6)
