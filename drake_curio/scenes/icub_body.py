"""The iCub's upper body at the table, for optimisation: the plant that
Drake's InverseKinematics solves poses on, shared by the experiments that
place the iCub's right hand (seed 002's Task-Relevant Roadmap,
drake_curio.experiments.icub_cup.roadmap; seed 000's push and grasp poses,
drake_curio.experiments.icub_toys.manipulation).

The iCub asset keeps collision geometry on the forearms and hands only (the
links that touch objects, :mod:`drake_curio.scenes.icub_assets`).  For
optimisation, spheres and capsules approximating the chest, the torso, the
head and the upper arms are added (:data:`BODY_SHAPES`), so a
MinimumDistanceLowerBoundConstraint keeps the arms off the body and off
the table.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np

UPPER_BODY_JOINTS = (
    "torso_pitch", "torso_roll", "torso_yaw", "neck_pitch", "neck_roll", "neck_yaw",
    "r_shoulder_pitch", "r_shoulder_roll", "r_shoulder_yaw", "r_elbow", "r_wrist_prosup", "r_wrist_pitch",
    "r_wrist_yaw", "l_shoulder_pitch", "l_shoulder_roll", "l_shoulder_yaw", "l_elbow", "l_wrist_prosup",
    "l_wrist_pitch", "l_wrist_yaw")
"""The 20 joints of the torso, the neck and both arms that the poses move."""
PALM = (-0.06, 0.0, 0.02)
"""The palm centre in the r_hand frame (m): the middle of the hand's hull."""
PALM_NORMAL = (0.0, 1.0, 0.0)
"""The hand's thin axis in the r_hand frame: the palm faces along it."""


BODY_SHAPES = (
    # (body, kind, radius, world point a, world point b) at the home pose
    ("chest", "capsule", 0.065, (0.03, 0.0, 0.67), (0.07, 0.0, 0.79)),
    ("root_link", "sphere", 0.075, (0.0, 0.0, 0.62), None),
    ("head", "sphere", 0.065, (0.13, 0.0, 0.90), None),
    ("r_upper_arm", "capsule", 0.03, (0.088, -0.113, 0.749), (0.115, -0.114, 0.613)),
    ("l_upper_arm", "capsule", 0.03, (0.09, 0.16, 0.75), (0.076, 0.215, 0.648)),
)
"""Collision shapes added for optimisation where the asset has none: the
chest and the waist, the head, the upper arms (shoulder to elbow), placed
by their end points in the world at the home pose."""
EXCLUDED_GROUPS = (
    ("root_link", "chest", "head", "r_upper_arm", "l_upper_arm"),
    ("r_upper_arm", "r_forearm", "r_hand"),
    ("l_upper_arm", "l_forearm", "l_hand"),
)
"""Bodies whose geometries are not checked against each other: the trunk
with the upper arms (they meet at the shoulders), and each arm's links
(they meet at the elbow and the wrist)."""


@dc.dataclass
class UpperBodyWorld:
    """The plant poses are solved on, with its diagram context."""

    diagram: object
    plant: object
    context: object
    """The plant's context inside the diagram's (collision queries need the SceneGraph)."""
    indices: np.ndarray
    """Position indices of :data:`UPPER_BODY_JOINTS`."""
    home: np.ndarray
    """The full home position vector."""


def upper_body_world() -> UpperBodyWorld:
    """The iCub and the table (no objects: the poses are the robot's own) with
    the collision shapes of :data:`BODY_SHAPES` and filters of
    :data:`EXCLUDED_GROUPS`, at the icub-cup scene's home pose."""
    from pydrake.geometry import Capsule, CollisionFilterDeclaration, GeometrySet, ProximityProperties, Sphere
    from pydrake.math import RigidTransform, RotationMatrix
    from pydrake.multibody.parsing import LoadModelDirectives, ProcessModelDirectives
    from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
    from pydrake.systems.framework import DiagramBuilder

    from drake_curio.scenes.packages import make_parser, models_dir
    from drake_curio.scenes.scenario import load_scenario

    scenario = load_scenario("icub-cup")
    directives = LoadModelDirectives(str(models_dir() / scenario.directives.removeprefix("package://drake_curio/")))
    directives.directives = [d for d in directives.directives
                             if not (d.add_model and d.add_model.name == "cup")]

    def build(shapes_in_body):
        builder = DiagramBuilder()
        plant, scene_graph = AddMultibodyPlantSceneGraph(builder, 0.0)
        ProcessModelDirectives(directives, plant, make_parser(plant, scenario.robot.icub_model))
        robot = plant.GetModelInstanceByName(scenario.robot.model_instance)
        for index in plant.GetJointIndices(robot):
            joint = plant.get_joint(index)
            if joint.num_positions() == 1:
                joint.set_default_positions([scenario.robot.home.get(joint.name(), 0.0)])
        for k, (body, kind, radius, _, _) in enumerate(BODY_SHAPES):
            if shapes_in_body is None:
                break
            X_BG, length = shapes_in_body[k]
            shape = Sphere(radius) if kind == "sphere" else Capsule(radius, length)
            plant.RegisterCollisionGeometry(plant.GetBodyByName(body, robot), X_BG, shape, f"roadmap_{body}",
                                            ProximityProperties())
        plant.Finalize()
        diagram = builder.Build()
        return diagram, plant, scene_graph, robot

    diagram, plant, _, robot = build(None)
    context = plant.CreateDefaultContext()
    shapes = []
    for body, kind, _, a, b in BODY_SHAPES:
        X_WB = plant.GetBodyByName(body, robot).EvalPoseInWorld(context)
        a_B = X_WB.inverse() @ np.asarray(a)
        if kind == "sphere":
            shapes.append((RigidTransform(a_B), 0.0))
            continue
        b_B = X_WB.inverse() @ np.asarray(b)
        axis = b_B - a_B  # a capsule lies along its frame's z
        shapes.append((RigidTransform(RotationMatrix.MakeFromOneVector(axis, 2), (a_B + b_B) / 2),
                       float(np.linalg.norm(axis))))
    diagram, plant, scene_graph, robot = build(shapes)
    declaration = CollisionFilterDeclaration()
    for group in EXCLUDED_GROUPS:
        ids = [g for name in group for g in plant.GetCollisionGeometriesForBody(plant.GetBodyByName(name, robot))]
        declaration.ExcludeWithin(GeometrySet(ids))
    scene_graph.collision_filter_manager().Apply(declaration)
    diagram_context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(diagram_context)
    indices = np.array([plant.GetJointByName(name, robot).position_start() for name in UPPER_BODY_JOINTS])
    return UpperBodyWorld(diagram, plant, plant_context, indices, plant.GetPositions(plant_context).copy())


def palm_in_world(plant, plant_context) -> np.ndarray:
    """The palm centre (PALM on the right hand) in the world, at the plant context's pose."""
    return plant.GetFrameByName("r_hand").CalcPoseInWorld(plant_context) @ np.asarray(PALM)
