"""Views of one toy on the table through the overhead RGB-D camera of the
``icub-toys`` scene (seed 000 Sec. III: 640 x 480), for the recogniser.

The robot looks with its arms raised to the sides (``LOOKING``), out of the
camera's view ("during the execution of the action, the vision processing
system is inactive"; it sees the settled scene).  The toy shown stands in
the manipulation area; the others are parked at the table's far end, out of
view.  Its pose is a position and a turn about the vertical; resting on
another side comes with the manipulation strategies, whose physics
decides it.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np

TOYS = ("dog", "ball", "bear", "car", "cubes")
SCENE = "icub-toys"
TOY_SETS = ("plain", "textured")
"""The toys' models: ``plain``, coloured primitives (``models/toys``); ``textured``, the faces printed and the
fur textured (``models/toys/textured``, :mod:`.toy_models`)."""
CAMERA = "overhead"
TABLE_TOP = 0.5005
"""The toys' resting height (the scene's default: their frames at their footprint's centre)."""
AREA = ((0.28, 0.42), (-0.12, 0.12))
"""(x, y) ranges (world, m) of the manipulation area in the camera's view."""
PARKED = {"dog": (0.95, -0.4), "ball": (0.95, -0.2), "bear": (0.95, 0.0), "car": (0.95, 0.2), "cubes": (0.95, 0.4)}
LOOKING = {"r_shoulder_pitch": -1.2, "l_shoulder_pitch": -1.2, "r_shoulder_roll": 1.6, "l_shoulder_roll": 1.6,
           "r_elbow": 0.3, "l_elbow": 0.3}
"""Arm joints (rad) while the robot looks: raised, out of the manipulation area."""
AREA_IN_IMAGE = (0.0, 0.8, 0.0, 1.0)
"""The manipulation area in the overhead image (top, bottom, left, right shares): the rows below show
the robot's head and shoulders at the table's edge (RecognizerConfig.area)."""


def toy_url(toy: str, toys: str = "plain") -> str:
    """The model of ``toy`` in the set ``toys`` (one of TOY_SETS)."""
    if toys not in TOY_SETS:
        raise ValueError(f"unknown toy set {toys!r}; valid: {', '.join(TOY_SETS)}")
    return f"package://drake_curio/toys/{'' if toys == 'plain' else toys + '/'}{toy}.sdf"


def toys_scenario(toys: str = "plain"):
    """The ``icub-toys`` scene with the toys of the set ``toys``: the textured set's directives are the plain
    set's with the models' paths changed (written by :mod:`.toy_models`)."""
    from drake_curio.scenes.scenario import load_scenario

    scenario = load_scenario(SCENE)
    if toys == "plain":
        return scenario
    toy_url("dog", toys)  # the set's name checked
    return dc.replace(scenario, directives=scenario.directives.replace(".dmd.yaml", f"_{toys}.dmd.yaml"))


def place_toys(plant, plant_context, toy: str, X_WT) -> None:
    """``toy`` at pose ``X_WT``, the other toys parked out of view, all at rest."""
    from pydrake.math import RigidTransform
    from pydrake.multibody.math import SpatialVelocity

    if toy not in TOYS:
        raise ValueError(f"unknown toy {toy!r}; valid: {', '.join(TOYS)}")
    for name in TOYS:
        body = plant.GetBodyByName(name)
        plant.SetFreeBodyPose(plant_context, body, X_WT if name == toy else RigidTransform([*PARKED[name], TABLE_TOP]))
        plant.SetFreeBodySpatialVelocity(plant_context, body, SpatialVelocity(np.zeros(3), np.zeros(3)))


class ToyViews:
    """Renders ``view(toy, x, y, yaw)`` -> (RGB uint8 (480, 640, 3), depth float32 m (480, 640))."""

    def __init__(self, toys: str = "plain"):
        from drake_curio.scenes.station import build_station

        self.station = build_station(toys_scenario(toys))
        self.context = self.station.diagram.CreateDefaultContext()
        plant = self.station.plant
        self._plant_context = plant.GetMyContextFromRoot(self.context)
        for name, angle in LOOKING.items():
            plant.GetJointByName(name).set_angle(self._plant_context, angle)
        self._colour = self.station.diagram.GetOutputPort(f"{CAMERA}.color_image")
        self._depth = self.station.diagram.GetOutputPort(f"{CAMERA}.depth_image")

    def place(self, toy: str, x: float, y: float, yaw: float) -> None:
        from pydrake.math import RigidTransform, RotationMatrix

        place_toys(self.station.plant, self._plant_context, toy,
                   RigidTransform(RotationMatrix.MakeZRotation(yaw), [x, y, TABLE_TOP]))

    def images(self) -> tuple[np.ndarray, np.ndarray]:
        colour = np.array(self._colour.Eval(self.context).data[:, :, :3])
        depth = np.array(self._depth.Eval(self.context).data[:, :, 0], dtype=np.float32)
        return colour, depth

    def view(self, toy: str, x: float, y: float, yaw: float) -> tuple[np.ndarray, np.ndarray]:
        self.place(toy, x, y, yaw)
        return self.images()

    def random_view(self, toy: str, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
        """``toy`` anywhere in the manipulation area, turned at random."""
        (x0, x1), (y0, y1) = AREA
        return self.view(toy, rng.uniform(x0, x1), rng.uniform(y0, y1), rng.uniform(-np.pi, np.pi))
