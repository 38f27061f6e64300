"""Station diagrams: a scene's plant, scene graph, PD actuation and cameras.

:func:`build_station` turns a :class:`~drake_curio.scenes.scenario.Scenario`
into a Drake ``Diagram`` whose exported ports are what later diagrams connect
to.  Port names (``<robot>`` is the robot's model instance, ``<camera>`` each
camera's name):

inputs
  ``<robot>.desired_state``      desired ``[q, v]`` of the controlled joints,
                                 in ``Station.controlled_joints`` order; the
                                 other actuated joints are held at home.
  ``<model>.desired_state``      for every other model instance given PD
                                 actuators by ``before_finalize`` (a prop an
                                 experiment moves: the playroom's toy), the
                                 desired ``[q, v]`` of its actuated joints
outputs
  ``<robot>.state``              measured ``[q, v]`` of the robot's joints
                                 (plant order, ``Station.joint_names``)
  ``<model>.state``              ``[q, v]`` of each such other model instance
  ``body_poses``                 poses of all bodies (RigidTransform list)
  ``query_object``               the scene graph's query object
  ``contact_results``            the plant's contact results
  ``<camera>.color_image``, ``<camera>.depth_image``, ``<camera>.label_image``
"""

from __future__ import annotations

import dataclasses as dc
from typing import Callable

import numpy as np
from pydrake.geometry import RenderEngineVtkParams, MakeRenderEngineVtk, SceneGraph
from pydrake.common.eigen_geometry import AngleAxis
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.parsing import LoadModelDirectives, ProcessModelDirectives
from pydrake.multibody.plant import (
    AddMultibodyPlant,
    MultibodyPlant,
    MultibodyPlantConfig,
)
from pydrake.multibody.tree import ModelInstanceIndex, PdControllerGains, PrismaticJoint, RevoluteJoint
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import Adder, ConstantVectorSource, MatrixGain
from pydrake.systems.sensors import CameraConfig, RgbdSensor

from drake_curio.scenes.packages import make_parser, models_dir
from drake_curio.scenes.scenario import Scenario, load_scenario

@dc.dataclass
class Station:
    """A built station and what is needed to drive and read it."""

    diagram: Diagram
    plant: MultibodyPlant
    scene_graph: SceneGraph
    scenario: Scenario
    robot: ModelInstanceIndex
    joint_names: list[str]
    """The robot's revolute and prismatic joints, in plant (state) order."""
    actuated_joints: list[str]
    """Joints with a PD actuator, in actuator order."""
    controlled_joints: list[str]
    """Joints driven by ``<robot>.desired_state``, in that port's order."""
    home_positions: np.ndarray
    """The full plant position vector of the home pose."""
    cameras: list[str]
    passive_joints: list[str] = dc.field(default_factory=list)
    """Joints without an actuator."""

    @property
    def robot_name(self) -> str:
        return self.plant.GetModelInstanceName(self.robot)

    def home_controlled_state(self) -> np.ndarray:
        """``[q_home, 0]`` for the controlled joints: holds the home pose."""
        q = [self.scenario.robot.home.get(name, 0.0) for name in self.controlled_joints]
        return np.concatenate([q, np.zeros(len(q))])

    def plant_context(self, diagram_context):
        return self.plant.GetMyContextFromRoot(diagram_context)

    def set_contact(self, diagram_context, bodies, others, allowed: bool) -> None:
        """Contact between the collision geometries of ``bodies`` and those of
        ``others`` (body names) on (``allowed``) or off, in this context's
        SceneGraph: a hand that holds an object, or opens around it."""
        from pydrake.geometry import CollisionFilterDeclaration, GeometrySet

        def geometries(names):
            return GeometrySet([g for name in names
                                for g in self.plant.GetCollisionGeometriesForBody(self.plant.GetBodyByName(name))])

        declaration = CollisionFilterDeclaration()
        a, b = geometries(bodies), geometries(others)
        declaration = declaration.AllowBetween(a, b) if allowed else declaration.ExcludeBetween(a, b)
        self.scene_graph.collision_filter_manager(self.scene_graph.GetMyMutableContextFromRoot(diagram_context)).Apply(
            declaration)


def build_station(scenario: Scenario | str, weld_uncontrolled: bool = False,
                  before_finalize: Callable[[MultibodyPlant], None] | None = None,
                  renderers: dict | None = None) -> Station:
    """Build the station Diagram of ``scenario`` (a Scenario or a scene name).

    The robot's revolute and prismatic joints get PD actuators, except its
    ``passive_joints`` (a fishing line's links, a free wheel), which move
    only as the dynamics move them.

    ``weld_uncontrolled`` replaces every actuated joint that is not a
    controlled joint by a weld at its home position: the robot keeps its
    bodies and masses but only the controlled (and passive) joints remain
    degrees of freedom (the Poppy learning runs: 6 of 13 joints move, seed
    001 Sec. III-C.1).

    ``before_finalize(plant)`` adds what must come before the plant is
    finalised (a constraint, a body); it runs after the robot's actuators.

    ``renderers`` adds render engines beside the cameras' own: name ->
    ``RenderEngineVtkParams`` (other lights, for one), for a camera whose
    render camera is switched to one of them in its context
    (``RgbdSensor.SetColorRenderCamera``).
    """
    if isinstance(scenario, str):
        scenario = load_scenario(scenario)
    robot_cfg = scenario.robot
    builder = DiagramBuilder()
    builder_name = f"{scenario.name}_station"
    plant, scene_graph = AddMultibodyPlant(
        # Outputs computed from the state when evaluated, not sampled at every
        # step: nothing here reads a plant output between two steps, and
        # sampling them cost about 5 % of a poppy-tablet step.
        MultibodyPlantConfig(time_step=scenario.time_step,
                             discrete_contact_approximation=scenario.contact_approximation,
                             use_sampled_output_ports=False),
        builder,
    )
    parser = make_parser(plant, icub_model=robot_cfg.icub_model or None)
    directives = LoadModelDirectives(str(models_dir() / scenario.directives.removeprefix("package://drake_curio/")))
    ProcessModelDirectives(directives, plant, parser)
    robot = plant.GetModelInstanceByName(robot_cfg.model_instance)
    joint_names = _joint_names(plant, robot)
    passive = list(robot_cfg.passive_joints)
    unknown = sorted(set(robot_cfg.home) - set(joint_names))
    unknown += sorted(set(robot_cfg.controlled_joints) - set(joint_names))
    unknown += sorted(set(passive) - set(joint_names))
    if unknown:
        raise ValueError(f"scene {scenario.name}: joints not in {robot_cfg.model_instance}: {unknown}")
    if both := sorted(set(passive) & set(robot_cfg.controlled_joints)):
        raise ValueError(f"scene {scenario.name}: joints both passive and controlled: {both}")
    if weld_uncontrolled and robot_cfg.controlled_joints:
        welded = [n for n in joint_names if n not in robot_cfg.controlled_joints and n not in passive]
        for name in welded:
            _weld_at(plant, name, robot, robot_cfg.home.get(name, 0.0))
        joint_names = [name for name in joint_names if name not in welded]
    for name in joint_names:
        joint = plant.GetJointByName(name, robot)
        _set_default_position(joint, robot_cfg.home.get(name, 0.0))
        if name in passive:
            continue
        kp, kd = robot_cfg.gains.get(name, [robot_cfg.kp, robot_cfg.kd])
        actuator = plant.AddJointActuator(name, joint, effort_limit=robot_cfg.effort_limit or np.inf)
        actuator.set_controller_gains(PdControllerGains(p=kp, d=kd))
    _exclude_self_collisions(plant, scene_graph, robot)
    if before_finalize is not None:
        before_finalize(plant)
    plant.Finalize()

    for renderer in sorted({camera.renderer_name for camera in scenario.cameras}):
        scene_graph.AddRenderer(renderer, MakeRenderEngineVtk(RenderEngineVtkParams()))
    for renderer, params in (renderers or {}).items():
        scene_graph.AddRenderer(renderer, MakeRenderEngineVtk(params))
    name = robot_cfg.model_instance
    actuated = [plant.get_joint_actuator(index).joint().name() for index in plant.GetJointActuatorIndices(robot)]
    controlled = list(robot_cfg.controlled_joints) or actuated
    _export_desired_state(builder, plant, robot, actuated, controlled, robot_cfg.home, name)
    builder.ExportOutput(plant.get_state_output_port(robot), f"{name}.state")
    for instance in range(plant.num_model_instances()):
        instance = ModelInstanceIndex(instance)
        if instance != robot and plant.num_actuated_dofs(instance):
            prop = plant.GetModelInstanceName(instance)
            builder.ExportInput(plant.get_desired_state_input_port(instance), f"{prop}.desired_state")
            builder.ExportOutput(plant.get_state_output_port(instance), f"{prop}.state")
    builder.ExportOutput(plant.get_body_poses_output_port(), "body_poses")
    builder.ExportOutput(scene_graph.get_query_output_port(), "query_object")
    builder.ExportOutput(plant.get_contact_results_output_port(), "contact_results")
    for camera in scenario.cameras:
        _add_camera(builder, plant, scene_graph, camera)
    diagram = builder.Build()
    diagram.set_name(builder_name)
    return Station(
        diagram=diagram,
        plant=plant,
        scene_graph=scene_graph,
        scenario=scenario,
        robot=robot,
        joint_names=joint_names,
        actuated_joints=actuated,
        controlled_joints=controlled,
        home_positions=plant.GetPositions(plant.CreateDefaultContext()),
        cameras=[camera.name for camera in scenario.cameras],
        passive_joints=passive,
    )


ONE_DOF_JOINTS = (RevoluteJoint.kTypeName, PrismaticJoint.kTypeName)


def _joint_names(plant: MultibodyPlant, robot: ModelInstanceIndex) -> list[str]:
    """The robot's revolute and prismatic joints, by name, in plant order.  The
    type is read on the C++ side (``type_name()``), never from the Python
    wrapper's class."""
    joints = (plant.get_joint(index) for index in plant.GetJointIndices(robot))
    return [joint.name() for joint in joints if joint.type_name() in ONE_DOF_JOINTS]


def _set_default_position(joint, value: float) -> None:
    if joint.type_name() == PrismaticJoint.kTypeName:
        joint.set_default_translation(value)
    else:
        joint.set_default_angle(value)


def _weld_at(plant: MultibodyPlant, name: str, robot: ModelInstanceIndex, position: float) -> None:
    """Replace the joint ``name`` by a weld holding its child at ``position``:
    X_PC = X_PF X_FM(position) X_MC^-1 (F, M: the joint's frames on parent,
    child; X_FM a rotation about the revolute axis or a translation along
    the prismatic one).

    Joints are looked up by name and no Python wrapper of the removed joint is
    kept: once ``RemoveJoint`` has freed it, the bindings may hand out an old
    wrapper for whatever Drake allocates at the same address next (a weld
    seen as a ``RevoluteJoint``, reported with drake 1.58)."""
    joint = plant.GetJointByName(name, robot)
    X_PF = joint.frame_on_parent().GetFixedPoseInBodyFrame()
    X_CM = joint.frame_on_child().GetFixedPoseInBodyFrame()
    if joint.type_name() == PrismaticJoint.kTypeName:
        X_FM = RigidTransform(position * np.asarray(joint.translation_axis()))
    else:
        X_FM = RigidTransform(RotationMatrix(AngleAxis(position, joint.revolute_axis())))
    parent, child = joint.parent_body().body_frame(), joint.child_body().body_frame()
    plant.RemoveJoint(joint)
    del joint
    plant.WeldFrames(parent, child, X_PF @ X_FM @ X_CM.inverse())


def _exclude_self_collisions(plant, scene_graph, robot) -> None:
    """The robot's own bodies never collide with each other (their simplified
    geometry overlaps at the joints); contact with the world is kept."""
    from pydrake.geometry import CollisionFilterDeclaration, GeometrySet

    bodies = [plant.get_body(index) for index in plant.GetBodyIndices(robot)]
    geometries = GeometrySet(
        [geometry for body in bodies for geometry in plant.GetCollisionGeometriesForBody(body)]
    )
    scene_graph.collision_filter_manager().Apply(CollisionFilterDeclaration().ExcludeWithin(geometries))


def _export_desired_state(builder, plant, robot, actuated, controlled, home, name) -> None:
    """Map the desired state of the controlled joints into the plant's desired
    state (actuator order): ``x_d = S x_c + x_held`` with Drake's MatrixGain,
    ConstantVectorSource and Adder."""
    n = len(actuated)
    desired_port = plant.get_desired_state_input_port(robot)
    if controlled == actuated:
        builder.ExportInput(desired_port, f"{name}.desired_state")
        return
    m = len(controlled)
    selector = np.zeros((2 * n, 2 * m))
    held = np.zeros(2 * n)
    for i, joint in enumerate(actuated):
        if joint in controlled:
            j = controlled.index(joint)
            selector[i, j] = 1.0
            selector[n + i, m + j] = 1.0
        else:
            held[i] = home.get(joint, 0.0)
    gain = builder.AddNamedSystem("controlled_to_actuated", MatrixGain(selector))
    hold = builder.AddNamedSystem("held_joints", ConstantVectorSource(held))
    adder = builder.AddNamedSystem("desired_state_sum", Adder(2, 2 * n))
    builder.Connect(gain.get_output_port(), adder.get_input_port(0))
    builder.Connect(hold.get_output_port(), adder.get_input_port(1))
    builder.Connect(adder.get_output_port(), desired_port)
    builder.ExportInput(gain.get_input_port(), f"{name}.desired_state")


def _add_camera(builder, plant, scene_graph, config: CameraConfig) -> RgbdSensor:
    """An RgbdSensor rendered by RenderEngineVtk, attached to the frame named
    by ``config.X_PB.base_frame`` (world if empty): it moves with that frame."""
    X_PB = config.X_PB.GetDeterministicValue()
    frame_name = config.X_PB.base_frame
    if frame_name:
        frame = plant.GetFrameByName(*_split_scoped(plant, frame_name))
        X_PB = frame.GetFixedPoseInBodyFrame() @ X_PB
        parent = plant.GetBodyFrameIdOrThrow(frame.body().index())
    else:
        parent = scene_graph.world_frame_id()
    color, depth = config.MakeCameras()
    sensor = builder.AddNamedSystem(
        f"camera_{config.name}", RgbdSensor(parent_id=parent, X_PB=X_PB, color_camera=color, depth_camera=depth)
    )
    builder.Connect(scene_graph.get_query_output_port(), sensor.query_object_input_port())
    builder.ExportOutput(sensor.color_image_output_port(), f"{config.name}.color_image")
    builder.ExportOutput(sensor.depth_image_32F_output_port(), f"{config.name}.depth_image")
    builder.ExportOutput(sensor.label_image_output_port(), f"{config.name}.label_image")
    return sensor


def _split_scoped(plant, scoped: str) -> tuple:
    if "::" in scoped:
        instance, frame = scoped.split("::", 1)
        return frame, plant.GetModelInstanceByName(instance)
    return (scoped,)
