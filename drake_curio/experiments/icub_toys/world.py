"""The icub-toys world (seed 000 Sec. V): the ``icub-toys`` scene simulated,
the robot holding its looking pose (``views.LOOKING``, the legs and the
other joints welded), and the caregiver who puts one toy down in front of
it (Sec. VI):

``unbiased``  "shows objects to the learner under different angles": a
              random position in the manipulation area, a random turn and
              a random side down (one of ``SIDES``);
``biased``    "always shows the same view of each object": the toy upright
              at the area's centre, unturned.

The caregiver is a world event (:mod:`drake_curio.systems.world_events`):
it sets the toys' free-body poses in the Context, the shown toy 1 mm above
the table (its lowest point found by a signed-distance query against the
table), the others parked out of view; the world is then simulated for
``settle`` s, so that the toy comes to rest by contact, and the overhead
camera looks.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np

from drake_curio.experiments.icub_toys.views import AREA, CAMERA, LOOKING, SCENE, TABLE_TOP, TOYS, place_toys

TEACHERS = ("unbiased", "biased")
SIDES = ((0.0, 0.0), (np.pi, 0.0), (np.pi / 2, 0.0), (-np.pi / 2, 0.0), (0.0, np.pi / 2), (0.0, -np.pi / 2))
"""The sides a toy can be put down on: (roll, pitch) before its turn about the vertical."""
CLEARANCE = 0.001


@dc.dataclass(frozen=True)
class IcubToysConfig:
    mode: str = "dynamic"
    seed: int = 0
    teacher: str = "unbiased"
    plant_step: float = 0.002
    settle: float = 1.0
    """Simulated seconds for a toy put down to come to rest before the camera looks."""

    def __post_init__(self):
        if self.mode != "dynamic":
            raise ValueError(f"IcubToysConfig.mode={self.mode!r}; allowed: dynamic")
        if self.seed < 0:
            raise ValueError(f"IcubToysConfig.seed={self.seed}; must be >= 0")
        if self.teacher not in TEACHERS:
            raise ValueError(f"IcubToysConfig.teacher={self.teacher!r}; allowed: {', '.join(TEACHERS)}")
        if not 0 < self.plant_step <= 0.01:
            raise ValueError(f"IcubToysConfig.plant_step={self.plant_step}; must be in (0, 0.01]")
        if not 0 < self.settle <= 10:
            raise ValueError(f"IcubToysConfig.settle={self.settle}; must be in (0, 10] s")


def presentation(toy: str, teacher: str, rng: np.random.Generator) -> tuple[float, float, float, int]:
    """(x, y, yaw, side index) of the caregiver's next showing of ``toy``."""
    if toy not in TOYS:
        raise ValueError(f"unknown toy {toy!r}; valid: {', '.join(TOYS)}")
    if teacher == "biased":
        return float(np.mean(AREA[0])), float(np.mean(AREA[1])), 0.0, 0
    (x0, x1), (y0, y1) = AREA
    return (float(rng.uniform(x0, x1)), float(rng.uniform(y0, y1)), float(rng.uniform(-np.pi, np.pi)),
            int(rng.integers(len(SIDES))))


class IcubToysWorld:
    def __init__(self, config: IcubToysConfig = IcubToysConfig()):
        from pydrake.systems.analysis import Simulator
        from pydrake.systems.framework import DiagramBuilder
        from pydrake.systems.primitives import ConstantVectorSource

        from drake_curio.scenes.scenario import load_scenario
        from drake_curio.scenes.station import build_station

        self.config = config
        scenario = load_scenario(SCENE)
        home = {**scenario.robot.home, **LOOKING}
        robot = dc.replace(scenario.robot, home=home, controlled_joints=list(LOOKING))
        cameras = [camera for camera in scenario.cameras if camera.name == CAMERA]
        self.station = build_station(dc.replace(scenario, time_step=config.plant_step, robot=robot, cameras=cameras),
                                     weld_uncontrolled=True)
        builder = DiagramBuilder()
        station = builder.AddNamedSystem("station", self.station.diagram)
        hold = builder.AddNamedSystem("looking", ConstantVectorSource(self.station.home_controlled_state()))
        builder.Connect(hold.get_output_port(), station.GetInputPort(f"{self.station.robot_name}.desired_state"))
        for port in ("color_image", "depth_image"):
            builder.ExportOutput(station.GetOutputPort(f"{CAMERA}.{port}"), port)
        builder.ExportOutput(station.GetOutputPort("query_object"), "query_object")
        self.diagram = builder.Build()
        self.simulator = Simulator(self.diagram)
        self.simulator.Initialize()
        self.rng = np.random.default_rng(config.seed)
        self.shown: str | None = None

    @property
    def context(self):
        return self.simulator.get_context()

    def put_down(self, context, toy: str, x: float, y: float, yaw: float, side: int) -> None:
        """The caregiver's world event: ``toy`` put down (module docstring), the others parked."""
        from pydrake.math import RigidTransform, RollPitchYaw, RotationMatrix

        plant = self.station.plant
        plant_context = plant.GetMyMutableContextFromRoot(context)
        roll, pitch = SIDES[side]
        rotation = RotationMatrix.MakeZRotation(yaw) @ RotationMatrix(RollPitchYaw(roll, pitch, 0.0))
        place_toys(plant, plant_context, toy, RigidTransform(rotation, [x, y, TABLE_TOP + 0.3]))
        drop = self._gap(context, toy) - CLEARANCE
        plant.SetFreeBodyPose(plant_context, plant.GetBodyByName(toy),
                              RigidTransform(rotation, [x, y, TABLE_TOP + 0.3 - drop]))
        self.shown = toy

    def _gap(self, context, toy: str) -> float:
        """The least signed distance between ``toy``'s and the table's collision geometry."""
        plant = self.station.plant
        query = self.diagram.GetOutputPort("query_object").Eval(context)
        inspector = query.inspector()
        mine = set(plant.GetCollisionGeometriesForBody(plant.GetBodyByName(toy)))
        table = set(plant.GetCollisionGeometriesForBody(plant.GetBodyByName("top", plant.GetModelInstanceByName("table"))))
        gaps = [query.ComputeSignedDistancePairClosestPoints(a, b).distance for a in mine for b in table]
        if not gaps:
            raise RuntimeError(f"icub-toys: no collision geometry between {toy} and the table ({inspector})")
        return min(gaps)

    def show(self, toy: str, pose: tuple[float, float, float, int] | None = None) -> tuple[np.ndarray, np.ndarray]:
        """The caregiver puts ``toy`` down (at ``pose``, else as the teacher
        does), the world settles, and the camera's (RGB, depth) are returned."""
        pose = presentation(toy, self.config.teacher, self.rng) if pose is None else pose
        context = self.simulator.get_mutable_context()
        self.put_down(context, toy, *pose)
        self.simulator.Initialize()
        self.simulator.AdvanceTo(context.get_time() + self.config.settle)
        return self.images()

    def images(self) -> tuple[np.ndarray, np.ndarray]:
        context = self.context
        colour = np.array(self.diagram.GetOutputPort("color_image").Eval(context).data[:, :, :3])
        depth = np.array(self.diagram.GetOutputPort("depth_image").Eval(context).data[:, :, 0], dtype=np.float32)
        return colour, depth

    def toy_pose(self, toy: str):
        plant = self.station.plant
        return plant.EvalBodyPoseInWorld(plant.GetMyContextFromRoot(self.context), plant.GetBodyByName(toy))

