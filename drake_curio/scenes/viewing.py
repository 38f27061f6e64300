"""Look at a scene: hold the home pose in Meshcat, record a replay, take pictures."""

from __future__ import annotations

import contextlib
import dataclasses as dc
import json
import time
from pathlib import Path

import cv2
import numpy as np
from pydrake.common.schema import Transform
from pydrake.geometry import Meshcat, MeshcatVisualizer, MeshcatVisualizerParams, Rgba, Role
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import Diagram, DiagramBuilder, EventStatus
from pydrake.systems.primitives import ConstantVectorSource
from pydrake.systems.sensors import CameraConfig

from drake_curio.atomic import write_atomic
from drake_curio.scenes.station import Station, build_station

DEPTH_PNG_SCALE = 1000.0
"""Depth PNGs store millimetres as uint16 (0 where no surface is in range)."""


@dc.dataclass
class HomeHold:
    """A station whose controlled joints track the home pose, ready to simulate."""

    diagram: Diagram
    station: Station
    visualizer: MeshcatVisualizer | None
    visualizer_meshcat: Meshcat | None = None

    def station_context(self, root_context):
        return self.diagram.GetSubsystemByName("station").GetMyContextFromRoot(root_context)

    def images(self, root_context, camera: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Evaluate ``camera``'s three output ports in ``root_context``: RGB
        (H, W, 3) uint8, depth (H, W) float32 metres, label (H, W) int16."""
        ports = self.diagram.GetSubsystemByName("station")
        station_context = self.station_context(root_context)

        def plane(kind):
            return np.array(ports.GetOutputPort(f"{camera}.{kind}").Eval(station_context).data)

        return plane("color_image")[:, :, :3], plane("depth_image")[:, :, 0], plane("label_image")[:, :, 0]


def hold_home(station: Station | str, meshcat: Meshcat | None = None) -> HomeHold:
    """``station`` with a constant desired state at home (and Meshcat if given)."""
    if isinstance(station, str):
        station = build_station(station)
    builder = DiagramBuilder()
    plant_station = builder.AddNamedSystem("station", station.diagram)
    home = builder.AddNamedSystem("home", ConstantVectorSource(station.home_controlled_state()))
    builder.Connect(home.get_output_port(), plant_station.GetInputPort(f"{station.robot_name}.desired_state"))
    visualizer = None
    if meshcat is not None:
        visualizer = MeshcatVisualizer.AddToBuilder(
            builder,
            plant_station.GetOutputPort("query_object"),
            meshcat,
            MeshcatVisualizerParams(role=Role.kIllustration),
        )
        frame_view(meshcat, station)
    diagram = builder.Build()
    diagram.set_name(f"{station.scenario.name}_home")
    return HomeHold(diagram, station, visualizer, meshcat)


def view(scene: str, seconds: float, html: Path | None = None, meshcat: Meshcat | None = None) -> HomeHold:
    """Simulate ``seconds`` of ``scene`` at home in Meshcat (a new server unless
    ``meshcat`` is given); with ``html`` also write a self-contained replay."""
    held = hold_home(scene, meshcat or Meshcat())
    record(held, seconds, html)
    return held


def record(held: HomeHold, seconds: float, html: Path | None = None) -> None:
    """Simulate ``held`` for ``seconds`` in its Meshcat; with ``html`` write the
    recording as one self-contained page (Meshcat.StaticHtml)."""
    if held.visualizer is None:
        raise ValueError("record() needs a HomeHold built with a Meshcat")
    simulator = Simulator(held.diagram)
    if html is not None:
        held.visualizer.StartRecording(set_transforms_while_recording=False)
    simulator.AdvanceTo(seconds)
    if html is not None:
        held.visualizer.PublishRecording()
        write_atomic(Path(html), held.visualizer_meshcat.StaticHtml())


@dc.dataclass
class Snapshot:
    rgb: np.ndarray
    """(H, W, 3) uint8."""
    depth: np.ndarray
    """(H, W) float32 metres; +inf where nothing is in range."""
    label: np.ndarray
    """(H, W) int16 render labels."""
    seconds_to_build: float
    seconds_to_render: float


def snapshot(scene: str | HomeHold, camera: str) -> Snapshot:
    """Render ``camera`` at the home pose (``scene`` is a name or a HomeHold)."""
    start = time.perf_counter()
    held = hold_home(scene) if isinstance(scene, str) else scene
    held.station.scenario.camera(camera)  # clear error for a bad camera name
    context = held.diagram.CreateDefaultContext()
    built = time.perf_counter()
    rgb, depth, label = held.images(context, camera)
    rendered = time.perf_counter()
    return Snapshot(rgb, depth, label, built - start, rendered - built)


def write_snapshot(shot: Snapshot, out: Path) -> tuple[Path, Path]:
    """Write the RGB PNG at ``out`` and the depth as 16-bit PNG (mm) beside it."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    depth_path = out.with_name(out.stem + "_depth.png")
    depth_mm = np.where(np.isfinite(shot.depth), shot.depth * DEPTH_PNG_SCALE, 0.0)
    write_png(out, cv2.cvtColor(shot.rgb, cv2.COLOR_RGB2BGR))
    write_png(depth_path, np.clip(depth_mm, 0, np.iinfo(np.uint16).max).astype(np.uint16))
    return out, depth_path


def write_png(path: Path, image: np.ndarray) -> None:
    """PNG-encode in memory, then write through the one atomic writer: no
    temporary is left when the path cannot be written."""
    ok, encoded = cv2.imencode(".png", image)
    if not ok:
        raise OSError(f"could not encode image {path}")
    write_atomic(Path(path), encoded.tobytes())


def view_camera(scenario, width: int = 960, height: int = 640) -> CameraConfig:
    """A camera standing at the scene's ``view`` and looking at its target
    (the replays' framing), upright: its image y axis points down the world's z."""
    position, target = np.asarray(scenario.view.position, float), np.asarray(scenario.view.target, float)
    forward = (target - position) / np.linalg.norm(target - position)  # the camera's +z
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right = right / np.linalg.norm(right) if np.linalg.norm(right) > 1e-9 else np.array([1.0, 0.0, 0.0])
    down = np.cross(forward, right)
    pose = RigidTransform(RotationMatrix(np.column_stack([right, down, forward])), position)
    return CameraConfig(name="view", width=width, height=height, focal=CameraConfig.FovDegrees(y=50.0),
                        X_PB=Transform(pose), renderer_name="vtk", background=Rgba(0.86, 0.88, 0.91, 1.0))


def picture(scene: str, width: int = 960, height: int = 640) -> np.ndarray:
    """The scene at home, rendered from its view: (H, W, 3) uint8 RGB."""
    from drake_curio.scenes.scenario import load_scenario

    scenario = load_scenario(scene)
    scenario = dc.replace(scenario, cameras=[*scenario.cameras, view_camera(scenario, width, height)])
    held = hold_home(build_station(scenario))
    return held.images(held.diagram.CreateDefaultContext(), "view")[0]


def frame_view(meshcat: Meshcat, station: Station) -> None:
    """Point ``meshcat``'s camera as the scene's ``view`` says (it is kept in
    a page StaticHtml writes, so a replay opens framed on the robot)."""
    view = station.scenario.view
    meshcat.SetCameraPose(np.asarray(view.position, dtype=float), np.asarray(view.target, dtype=float))


def with_labels(page: str, labels) -> str:
    """A StaticHtml page with a text overlay that shows, as the animation
    plays, the label of the moment: ``labels`` are (start time, text) pairs
    in the recording's time.  The overlay reads the page's ``viewer.animator.time``."""
    if not labels:
        return page
    events = json.dumps([[float(t), str(text)] for t, text in labels])
    overlay = (
        "<div id='replay-label' style='position:fixed;top:12px;left:12px;z-index:1000;max-width:70%;"
        "font:15px/1.4 system-ui,sans-serif;background:rgba(255,255,255,.88);color:#1d2330;padding:6px 10px;"
        "border-radius:4px;pointer-events:none'></div>\n<script>(function(){"
        f"const events={events};const box=document.getElementById('replay-label');"
        "function show(){const a=(typeof viewer!=='undefined'&&viewer.animator)?viewer.animator:null;"
        "const t=a?a.time:0;let text=events[0][1];for(const e of events){if(t>=e[0]-1e-6)text=e[1];}"
        "box.textContent=text;}show();setInterval(show,100);})();</script>\n")
    end = page.rfind("</body>")  # the last one: the embedded viewer's code may hold the string too
    return page[:end] + overlay + page[end:] if end >= 0 else page + overlay


class FrameRecorder:
    """A replay's frames of a simulation: (time, the plant's positions)
    pairs, one every ``every`` seconds of simulated time at the most."""

    def __init__(self, every: float = 1 / 30):
        self.every, self.frames = every, []

    def add(self, t: float, q) -> None:
        if not self.frames or t - self.frames[-1][0] >= self.every - 1e-9:
            self.frames.append((t, np.array(q, dtype=float)))

    @contextlib.contextmanager
    def monitoring(self, simulator: Simulator, plant):
        """Record ``plant``'s positions at every step ``simulator`` takes in the block (its monitor)."""
        plant_context = plant.GetMyContextFromRoot(simulator.get_context())

        def monitor(root):
            self.add(root.get_time(), plant.GetPositions(plant_context))
            return EventStatus.Succeeded()

        simulator.set_monitor(monitor)
        try:
            yield self.frames
        finally:
            simulator.clear_monitor()


def write_pose_replay(station: Station, frames, html: Path, meshcat: Meshcat | None = None, labels=()) -> None:
    """A self-contained Meshcat page (StaticHtml) of ``station`` shown in the
    poses ``frames``: (time, {joint name: position}) pairs (the robot's
    joints, or ``model::joint``), the other joints at their default
    positions, or (time, the plant's whole position vector)
    pairs (free bodies too), framed by the scene's view, with ``labels``
    ((start time, text) pairs) shown over it as it plays.  Kinematic
    playback: nothing is simulated."""
    from pydrake.geometry import MeshcatVisualizer, MeshcatVisualizerParams, Role
    from pydrake.systems.framework import DiagramBuilder

    meshcat = meshcat or Meshcat()
    builder = DiagramBuilder()
    plant_station = builder.AddNamedSystem("station", station.diagram)
    visualizer = MeshcatVisualizer.AddToBuilder(
        builder, plant_station.GetOutputPort("query_object"), meshcat, MeshcatVisualizerParams(role=Role.kIllustration)
    )
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant = station.plant
    plant_context = plant.GetMyMutableContextFromRoot(context)
    visualizer_context = visualizer.GetMyContextFromRoot(context)
    default = plant.GetPositions(plant_context)
    starts: dict[str, int] = {}
    visualizer.StartRecording(set_transforms_while_recording=False)
    for moment, pose in frames:
        positions = default.copy()
        if not isinstance(pose, dict):
            positions[:] = pose
            pose = {}
        for name, value in pose.items():
            if name not in starts:  # "model::joint" names another model instance's joint
                instance, _, joint = name.rpartition("::")
                model = plant.GetModelInstanceByName(instance) if instance else station.robot
                starts[name] = plant.GetJointByName(joint, model).position_start()
            positions[starts[name]] = value
        plant.SetPositions(plant_context, positions)
        context.SetTime(moment)
        visualizer.ForcedPublish(visualizer_context)
    visualizer.StopRecording()
    visualizer.PublishRecording()
    frame_view(meshcat, station)
    write_atomic(Path(html), with_labels(meshcat.StaticHtml(), labels))
