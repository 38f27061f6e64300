import base64
import re

import cv2
import numpy as np
import pytest

from drake_curio.scenes.viewing import snapshot, view, write_snapshot


def _meshcat_payload(html: str) -> bytes:
    """The binary Meshcat commands a StaticHtml page embeds as base64."""
    data = b""
    for blob in re.findall(r"[A-Za-z0-9+/]{400,}={0,2}", html):
        try:
            data += base64.b64decode(blob + "=" * (-len(blob) % 4))
        except ValueError:
            continue
    return data


@pytest.mark.parametrize(
    "scene, names",
    [("poppy-tablet", [b"stylus", b"tablet", b"r_forearm", b"table"]), ("icub-toys", [b"dog", b"cubes", b"r_hand"])],
)
def test_static_html_replay_holds_the_scene_geometry(tmp_path, scene, names):
    html = tmp_path / f"{scene}.html"
    view(scene, 0.2, html)
    text = html.read_text()
    assert text.startswith("<!DOCTYPE html>") or "<html" in text[:200]
    payload = _meshcat_payload(text)
    for name in names:
        assert name in payload, name


def test_snapshot_writes_rgb_and_16_bit_depth(tmp_path):
    shot = snapshot("poppy-tablet", "tablet_camera")
    rgb_path, depth_path = write_snapshot(shot, tmp_path / "tablet.png")
    rgb = cv2.imread(str(rgb_path), cv2.IMREAD_UNCHANGED)
    depth = cv2.imread(str(depth_path), cv2.IMREAD_UNCHANGED)
    assert rgb.shape == (480, 640, 3) and depth.dtype == np.uint16
    finite = np.isfinite(shot.depth)
    np.testing.assert_allclose(depth[finite], np.round(shot.depth[finite] * 1000), atol=1)


@pytest.mark.parametrize("scene", ["poppy-tablet", "fishing-rod", "playroom-toy"])
def test_a_scene_pictured_from_its_view_has_its_robot_in_the_middle(scene):
    """The replays' view, rendered: the robot (and its table or room) fills
    the middle of the picture, the background its border."""
    from drake_curio.scenes.viewing import picture

    rgb = picture(scene, 240, 160).astype(int)
    background = rgb[0, 0]
    differs = np.abs(rgb - background).max(axis=2) > 30
    assert differs[50:110, 80:160].mean() > 0.03 and differs[:8].mean() < 0.2


def test_a_view_must_be_two_points_and_the_labels_go_before_the_last_body_end():
    import dataclasses as dc

    from drake_curio.scenes.scenario import ViewConfig, load_scenario
    from drake_curio.scenes.viewing import with_labels

    scenario = load_scenario("planar-arm")
    with pytest.raises(ValueError, match="view.position=.*need two different points"):
        dc.replace(scenario, view=ViewConfig(position=[1.0, 0.0, 0.0], target=[1.0, 0.0, 0.0])).validate()
    page = "<html><script>'</body>'</script></body></html>"
    assert with_labels(page, []) == page
    labelled = with_labels(page, [(0.0, "first"), (1.5, "second")])
    assert labelled.index("replay-label") > labelled.index("'</body>'") and labelled.endswith("</body></html>")
    assert '[[0.0, "first"], [1.5, "second"]]' in labelled
