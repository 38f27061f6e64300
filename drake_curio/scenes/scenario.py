"""Typed scene descriptions, loaded from ``models/scenes/<name>.yaml``.

A scene is the world (model directives), the robot that acts in it, its home
pose and PD gains, and the cameras.  The YAML files are read with
``pydrake.common.yaml.yaml_load_typed`` into the dataclasses below, so a typo
in a field name is an error, not a silently ignored key.
"""


import dataclasses as dc
from pathlib import Path

from pydrake.common.yaml import yaml_load_typed
from pydrake.systems.sensors import CameraConfig

from drake_curio.scenes.packages import models_dir

ROBOT_KINDS = ("poppy", "icub", "arm", "mobile")


@dc.dataclass
class RobotConfig:
    """The acting robot of a scene.

    Every revolute and prismatic joint of ``model_instance`` gets a
    PD-controlled actuator (Drake's JointActuator gains, tracked by the
    plant's desired-state input), except the ``passive_joints``, which have
    none.  ``controlled_joints`` are the joints an experiment drives; the
    other actuated joints are held at their ``home`` position (angle or
    translation).  Joints absent from ``home`` are held at 0.
    """

    kind: str = "poppy"
    model_instance: str = "poppy"
    icub_model: str = ""
    controlled_joints: list[str] = dc.field(default_factory=list)
    home: dict[str, float] = dc.field(default_factory=dict)
    kp: float = 100.0
    kd: float = 2.0
    passive_joints: list[str] = dc.field(default_factory=list)
    gains: dict[str, list[float]] = dc.field(default_factory=dict)
    """Per-joint ``[kp, kd]`` overriding ``kp`` and ``kd``."""
    effort_limit: float = 0.0
    """The actuators' torque (force) limit; 0: none.  Drake clamps the PD
    actuation to it: a motor's limit, which keeps a step in the desired
    state from becoming an impulse (the fishing arm's first via-point)."""


@dc.dataclass
class ViewConfig:
    """Where a Meshcat page's camera stands and what it looks at (world
    frame, metres): a scene's replays open framed on its robot and workspace."""

    position: list[float] = dc.field(default_factory=lambda: [2.0, -2.0, 1.5])
    target: list[float] = dc.field(default_factory=lambda: [0.0, 0.0, 0.5])


CONTACT_APPROXIMATIONS = ("lagged", "sap", "similar", "tamsi")


@dc.dataclass
class Scenario:
    name: str = ""
    description: str = ""
    directives: str = ""
    """``package://drake_curio/...`` path of the model directives YAML."""
    time_step: float = 0.001
    contact_approximation: str = "lagged"
    """MultibodyPlant's discrete contact approximation (lagged, sap, similar, tamsi)."""
    robot: RobotConfig = dc.field(default_factory=RobotConfig)
    cameras: list[CameraConfig] = dc.field(default_factory=list)
    view: ViewConfig = dc.field(default_factory=ViewConfig)

    def validate(self):
        view = self.view
        if len(view.position) != 3 or len(view.target) != 3 or list(view.position) == list(view.target):
            raise ValueError(f"scene {self.name}: view.position={view.position}, view.target={view.target}; "
                             f"need two different points of three coordinates")
        if self.robot.kind not in ROBOT_KINDS:
            raise ValueError(f"scene {self.name}: robot.kind={self.robot.kind!r}; allowed: {', '.join(ROBOT_KINDS)}")
        if not self.time_step > 0:
            raise ValueError(f"scene {self.name}: time_step={self.time_step}; must be > 0")
        if self.contact_approximation not in CONTACT_APPROXIMATIONS:
            raise ValueError(f"scene {self.name}: contact_approximation={self.contact_approximation!r}; allowed: "
                             f"{', '.join(CONTACT_APPROXIMATIONS)}")
        if not (self.robot.kp > 0 and self.robot.kd >= 0):
            raise ValueError(f"scene {self.name}: robot.kp={self.robot.kp}, robot.kd={self.robot.kd}; need kp > 0, kd >= 0")
        names = [camera.name for camera in self.cameras]
        if len(set(names)) != len(names):
            raise ValueError(f"scene {self.name}: camera names repeat: {names}")
        return self

    def camera(self, name: str) -> CameraConfig:
        for camera in self.cameras:
            if camera.name == name:
                return camera
        raise UnknownName("camera", name, [camera.name for camera in self.cameras])


class UnknownName(KeyError):
    """A scene or camera name that does not exist; the message lists the valid ones."""

    def __init__(self, what: str, name: str, valid: list[str]):
        super().__init__(what, name)
        self.message = f"unknown {what} {name!r}; valid {what}s: {', '.join(valid)}"

    def __str__(self) -> str:
        return self.message


def scenes_dir() -> Path:
    return models_dir() / "scenes"


def scene_names() -> list[str]:
    return sorted(path.stem for path in scenes_dir().glob("*.yaml"))


def load_scenario(name: str) -> Scenario:
    """The scene called ``name`` (one of :func:`scene_names`)."""
    if name not in scene_names():
        raise UnknownName("scene", name, scene_names())
    scenario = yaml_load_typed(schema=Scenario, filename=str(scenes_dir() / f"{name}.yaml"))
    scenario.name = scenario.name or name
    return scenario.validate()
