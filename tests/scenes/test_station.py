"""Station diagrams: parsing, joints, holding the home pose, cameras."""

import logging
import time
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from pydrake.multibody.tree import BodyIndex
from pydrake.systems.analysis import Simulator

from drake_curio.scenes.icub_assets import ICUB_MODEL, icub_source_root

log = logging.getLogger(__name__)

SCENES = ["poppy-tablet", "icub-table", "icub-cup", "icub-toys"]
POPPY_JOINTS = [
    "abs_z", "bust_y", "bust_x", "head_z", "head_y",
    "l_shoulder_y", "l_shoulder_x", "l_arm_z", "l_elbow_y",
    "r_shoulder_y", "r_shoulder_x", "r_arm_z", "r_elbow_y",
]
POPPY_LEARNING_JOINTS = ["abs_z", "bust_y", "r_shoulder_y", "r_shoulder_x", "r_arm_z", "r_elbow_y"]
END_EFFECTOR = {"poppy-tablet": "stylus_tip", "icub-table": "r_hand", "icub-cup": "r_hand", "icub-toys": "r_hand"}


@pytest.mark.parametrize("scene", SCENES)
def test_station_builds_and_exports_ports(scene, held_of):
    start = time.perf_counter()
    held = held_of(scene)
    station = held.station
    built = time.perf_counter() - start
    context = held.diagram.CreateDefaultContext()
    ports = held.diagram.GetSubsystemByName("station")
    first = time.perf_counter()
    image = ports.GetOutputPort(f"{station.cameras[0]}.color_image").Eval(held.station_context(context))
    log.info("%s: station built in %.2f s (cached after the first test), first image %dx%d in %.2f s",
             scene, built, image.width(), image.height(), time.perf_counter() - first)
    assert station.plant.is_finalized()
    robot = station.robot_name
    assert station.diagram.HasInputPort(f"{robot}.desired_state")
    for port in [f"{robot}.state", "body_poses", "query_object", "contact_results"]:
        assert station.diagram.HasOutputPort(port), port
    for camera in station.cameras:
        for kind in ["color_image", "depth_image", "label_image"]:
            assert station.diagram.HasOutputPort(f"{camera}.{kind}")
    size = station.diagram.GetInputPort(f"{robot}.desired_state").size()
    assert size == 2 * len(station.controlled_joints)


def test_poppy_has_the_source_joints_and_six_learning_joints(held_of):
    station = held_of("poppy-tablet").station
    assert sorted(station.joint_names) == sorted(POPPY_JOINTS)
    assert station.controlled_joints == POPPY_LEARNING_JOINTS
    assert set(POPPY_LEARNING_JOINTS) <= set(station.actuated_joints)
    plant = station.plant
    assert plant.HasFrameNamed("stylus_tip") and plant.HasFrameNamed("active_area")


def test_welding_the_unmoved_joints_keeps_the_home_pose_and_actuates_only_the_learning_joints():
    """build_station(weld_uncontrolled=True), the learning station of seed 001:
    no weld is ever actuated (drake 1.58 once reported AddJointActuator on
    'chest_welds_to_l_shoulder'), and every body sits where the full station
    puts it at home, welded joints at non-zero angles included."""
    import dataclasses as dc

    from drake_curio.scenes.scenario import load_scenario
    from drake_curio.scenes.station import build_station

    scenario = load_scenario("poppy-tablet")
    home = dict(scenario.robot.home, bust_x=0.2, head_z=-0.4, l_shoulder_x=0.5, l_elbow_y=0.7)
    scenario = dc.replace(scenario, robot=dc.replace(scenario.robot, home=home))
    full, welded = build_station(scenario), build_station(scenario, weld_uncontrolled=True)
    plant = welded.plant
    assert welded.joint_names == welded.actuated_joints == welded.controlled_joints == POPPY_LEARNING_JOINTS
    assert plant.num_velocities() == plant.num_actuated_dofs() == len(POPPY_LEARNING_JOINTS)
    for index in plant.GetJointActuatorIndices(welded.robot):
        joint = plant.get_joint_actuator(index).joint()
        assert joint.type_name() == "revolute" and joint.num_velocities() == 1, joint.name()
    full_context, welded_context = full.plant.CreateDefaultContext(), plant.CreateDefaultContext()
    for name in ["stylus_tip", "l_forearm", "head", "chest"]:
        X_full = full.plant.GetFrameByName(name).CalcPoseInWorld(full_context)
        X_welded = plant.GetFrameByName(name).CalcPoseInWorld(welded_context)
        assert X_welded.IsNearlyEqualTo(X_full, 1e-12), name
    nominal = build_station("poppy-tablet").plant
    X_nominal = nominal.GetFrameByName("l_forearm").CalcPoseInWorld(nominal.CreateDefaultContext())
    assert not X_nominal.IsNearlyEqualTo(full.plant.GetFrameByName("l_forearm").CalcPoseInWorld(full_context), 1e-3)


def test_welding_survives_an_allocator_that_reuses_freed_addresses():
    """With glibc's caches off, a weld is allocated where a removed revolute
    joint was; drake 1.58's bindings then hand back the removed joint's
    Python wrapper for it, and code holding such wrappers actuates a weld
    ('AddJointActuator with joint chest_welds_to_l_shoulder failed').  Run in
    a fresh interpreter, where the allocator setting takes effect."""
    import os
    import subprocess
    import sys

    env = dict(os.environ, GLIBC_TUNABLES="glibc.malloc.tcache_count=0:glibc.malloc.mxfast=0")
    code = ("from drake_curio.scenes.station import build_station\n"
            "for _ in range(5):\n"
            "    assert build_station('poppy-tablet', weld_uncontrolled=True).actuated_joints == %r\n"
            % POPPY_LEARNING_JOINTS)
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr.strip().splitlines()[-1]


@pytest.mark.parametrize("scene", ["icub-table", "icub-toys"])
def test_icub_joint_count_is_what_the_urdf_declares(scene, held_of):
    source = ET.parse(icub_source_root() / "robots" / ICUB_MODEL / "model.urdf").getroot()
    declared = sorted(joint.get("name") for joint in source.iter("joint") if joint.get("type") == "revolute")
    station = held_of(scene).station
    assert sorted(station.joint_names) == declared
    assert len(declared) == 32
    assert sorted(station.actuated_joints) == declared


@pytest.mark.parametrize("scene", SCENES)
def test_two_seconds_at_home_stay_finite_without_drift(scene, held_of):
    held = held_of(scene)
    station = held.station
    simulator = Simulator(held.diagram)
    context = simulator.get_mutable_context()
    plant, plant_context = station.plant, station.plant_context(context)
    tip = plant.GetFrameByName(END_EFFECTOR[scene])
    p0 = tip.CalcPoseInWorld(plant_context).translation()
    q0 = plant.GetPositions(plant_context, station.robot)
    start = time.perf_counter()
    simulator.AdvanceTo(2.0)
    log.info("%s: 2 s at home simulated in %.2f s", scene, time.perf_counter() - start)
    state = plant.GetPositionsAndVelocities(plant_context)
    assert np.all(np.isfinite(state))
    drift = np.linalg.norm(tip.CalcPoseInWorld(plant_context).translation() - p0)
    assert drift < 0.003, f"{END_EFFECTOR[scene]} drifted {drift * 1000:.1f} mm"
    assert np.abs(plant.GetPositions(plant_context, station.robot) - q0).max() < 0.01
    np.testing.assert_allclose(q0, [station.scenario.robot.home.get(n, 0.0) for n in station.joint_names])


def _render(held, camera, positions=None):
    station = held.station
    context = held.diagram.CreateDefaultContext()
    if positions:
        plant_context = station.plant_context(context)
        for joint, angle in positions.items():
            station.plant.GetJointByName(joint).set_angle(plant_context, angle)
    return held.images(context, camera)


def _pixel(config, p_W):
    """Pinhole projection of world point p_W for a camera fixed in the world."""
    X_WC = config.X_PB.GetDeterministicValue()
    p_C = X_WC.inverse() @ np.asarray(p_W)
    color, _ = config.MakeCameras()
    K = color.core().intrinsics().intrinsic_matrix()
    u, v, w = K @ p_C
    return int(round(v / w)), int(round(u / w)), p_C[2]


VISIBLE = {
    ("poppy-tablet", "tablet_camera"): {"body", "top"},  # at rest the arm hangs outside the view
    ("icub-table", "left_eye"): {"top"},
    ("icub-table", "right_eye"): {"top", "r_hand"},
    ("icub-table", "overhead"): {"top", "head", "r_hand", "l_hand"},
    ("icub-cup", "left_eye"): {"top", "cup"},
    ("icub-cup", "right_eye"): {"top", "cup", "r_hand"},
    ("icub-cup", "overhead"): {"top", "cup", "r_hand"},
    ("icub-toys", "left_eye"): {"top", "dog"},
    ("icub-toys", "right_eye"): {"top", "dog", "r_hand"},
    ("icub-toys", "overhead"): {"top", "dog", "r_hand"},
}


@pytest.mark.parametrize("scene", SCENES)
def test_cameras_have_configured_size_and_show_the_scene(scene, held_of):
    held = held_of(scene)
    plant = held.station.plant
    for config in held.station.scenario.cameras:
        rgb, depth, label = _render(held, config.name)
        assert rgb.shape == (config.height, config.width, 3)
        assert depth.shape == label.shape == (config.height, config.width)
        ids, counts = np.unique(label, return_counts=True)
        seen = {plant.get_body(BodyIndex(int(i))).name() for i, c in zip(ids, counts) if i < plant.num_bodies() and c >= 100}
        expected = VISIBLE[(scene, config.name)]
        assert expected <= seen, f"{config.name} misses {expected - seen}"
        assert np.isfinite(depth).mean() > 0.9, f"{config.name}: depth has few valid pixels"
        if len(expected) > 1:
            assert rgb.reshape(-1, 3).std(axis=0).max() > 10, f"{config.name} image looks uniform"


@pytest.mark.parametrize(
    "scene, camera, body, point",
    [
        ("icub-table", "overhead", ("top", "table"), [0.55, 0.20, 0.50]),
        ("icub-toys", "overhead", ("top", "table"), [0.60, -0.20, 0.50]),
        ("poppy-tablet", "tablet_camera", ("body", "tablet"), [0.15, 0.02, 0.73]),
    ],
)
def test_fixed_camera_sees_the_table_where_geometry_says(scene, camera, body, point, held_of):
    held = held_of(scene)
    station = held.station
    config = station.scenario.camera(camera)
    rgb, depth, label = _render(held, camera)
    row, col, distance = _pixel(config, point)
    plant = station.plant
    body_label = int(plant.GetBodyByName(body[0], plant.GetModelInstanceByName(body[1])).index())
    window = label[row - 3: row + 4, col - 3: col + 4]
    assert (window == body_label).all(), f"expected {body} at pixel {(row, col)}"
    assert abs(depth[row, col] - distance) < 0.01


@pytest.mark.parametrize("camera", ["left_eye", "right_eye"])
def test_eye_cameras_move_with_the_head(camera, held_of):
    held = held_of("icub-toys")
    home, _, _ = _render(held, camera)
    turned, _, _ = _render(held, camera, {"neck_yaw": 0.5})
    assert np.abs(home.astype(int) - turned.astype(int)).mean() > 5


def test_eyes_see_different_views(held_of):
    held = held_of("icub-toys")
    left, _, _ = _render(held, "left_eye")
    right, _, _ = _render(held, "right_eye")
    assert np.abs(left.astype(int) - right.astype(int)).mean() > 1


SLIDER_ARM = """<?xml version="1.0"?>
<robot name="slider_arm">
  <link name="base"/>
  <link name="carriage"><inertial><mass value="1.0"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="upper"><inertial><origin xyz="0 0 -0.2"/><mass value="0.5"/>
    <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.001"/></inertial></link>
  <link name="pendulum"><inertial><origin xyz="0 0 -0.3"/><mass value="0.2"/>
    <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.0005"/></inertial></link>
  <joint name="slide" type="prismatic"><parent link="base"/><child link="carriage"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="100" velocity="10"/></joint>
  <joint name="shoulder" type="revolute"><parent link="carriage"/><child link="upper"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="10"/></joint>
  <joint name="swing" type="revolute"><parent link="upper"/><child link="pendulum"/><origin xyz="0 0 -0.4"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="0" velocity="20"/></joint>
</robot>
"""


def _slider_scenario(tmp_path, **robot):
    from drake_curio.scenes.scenario import RobotConfig, Scenario

    (tmp_path / "slider_arm.urdf").write_text(SLIDER_ARM)
    (tmp_path / "slider.dmd.yaml").write_text(
        "directives:\n"
        f"- add_model: {{name: arm, file: 'file://{tmp_path}/slider_arm.urdf'}}\n"
        "- add_weld: {parent: world, child: arm::base, X_PC: {translation: [0, 0, 1]}}\n")
    config = RobotConfig(kind="arm", model_instance="arm", kp=200.0, kd=20.0, **robot)
    return Scenario(name="slider", description="test", directives=str(tmp_path / "slider.dmd.yaml"), robot=config)


def test_prismatic_joints_are_actuated_and_passive_joints_are_left_free(tmp_path):
    """A slider, an arm joint and a pendulum at its end listed passive: the
    first two are held (the slider at its home translation), the pendulum,
    started off vertical, swings."""
    from drake_curio.scenes.station import build_station

    scenario = _slider_scenario(tmp_path, controlled_joints=["slide", "shoulder"], passive_joints=["swing"],
                                home={"slide": 0.3, "swing": 0.8})
    station = build_station(scenario)
    assert station.joint_names == ["slide", "shoulder", "swing"]
    assert station.actuated_joints == ["slide", "shoulder"] and station.passive_joints == ["swing"]
    plant = station.plant
    assert plant.num_actuated_dofs() == 2 and plant.num_velocities() == 3
    simulator = Simulator(station.diagram)
    context = simulator.get_mutable_context()
    station.diagram.GetInputPort("arm.desired_state").FixValue(context, [0.3, 0.0, 0.0, 0.0])
    plant_context = station.plant_context(context)
    swings = []
    for t in np.linspace(0.05, 1.0, 20):
        simulator.AdvanceTo(t)
        swings.append(plant.GetPositions(plant_context)[2])
    slide, shoulder, _ = plant.GetPositions(plant_context)
    assert abs(slide - 0.3) < 0.01 and abs(shoulder) < 0.05
    assert np.ptp(swings) > 0.5  # the pendulum swings from 0.8 through the vertical
    welded = build_station(_slider_scenario(tmp_path, controlled_joints=["shoulder"], passive_joints=["swing"],
                                            home={"slide": 0.3}), weld_uncontrolled=True)
    assert welded.joint_names == ["shoulder", "swing"] and welded.actuated_joints == ["shoulder"]
    X = welded.plant.GetFrameByName("carriage").CalcPoseInWorld(welded.plant.CreateDefaultContext())
    np.testing.assert_allclose(X.translation(), [0.3, 0.0, 1.0], atol=1e-12)  # welded at its home translation
    with pytest.raises(ValueError, match="both passive and controlled: \\['swing'\\]"):
        build_station(_slider_scenario(tmp_path, controlled_joints=["swing"], passive_joints=["swing"]))
