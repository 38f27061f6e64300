import pytest

from drake_curio.scenes.scenario import Scenario, UnknownName, load_scenario, scene_names

SCENES = ["fishing-rod", "icub-cup", "icub-table", "icub-toys", "planar-arm", "playroom-static", "playroom-toy", "poppy-tablet"]
WITH_CAMERAS = ["icub-cup", "icub-table", "icub-toys", "poppy-tablet"]


def test_the_scenes_exist():
    assert scene_names() == SCENES


@pytest.mark.parametrize("scene", SCENES)
def test_scene_loads_typed(scene):
    scenario = load_scenario(scene)
    assert scenario.name == scene and scenario.description and bool(scenario.cameras) == (scene in WITH_CAMERAS)
    assert all(camera.renderer_name == "vtk" for camera in scenario.cameras)


def test_unknown_scene_lists_valid_names():
    with pytest.raises(UnknownName) as error:
        load_scenario("icub-kitchen")
    assert "icub-kitchen" in str(error.value) and "poppy-tablet" in str(error.value)


def test_unknown_camera_lists_valid_names():
    with pytest.raises(UnknownName, match="valid cameras: left_eye, right_eye, overhead"):
        load_scenario("icub-table").camera("nose")


@pytest.mark.parametrize(
    "field, value, message",
    [("time_step", 0.0, "time_step=0.0"), ("kind", "nao", "robot.kind='nao'"), ("kp", -1.0, "robot.kp=-1.0")],
)
def test_bad_values_are_named(field, value, message):
    scenario = Scenario(name="x")
    target = scenario if field == "time_step" else scenario.robot
    setattr(target, field, value)
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(".", r"\.")):
        scenario.validate()
