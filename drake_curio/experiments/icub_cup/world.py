"""The iCub-cup world of seed 002 as a Diagram, and its step.

The ``icub-cup`` station (models/scenes/icub-cup.yaml) with the 20 roadmap
joints controlled and the legs welded at home; a :class:`~drake_curio.experiments.icub_cup.systems.RoadmapController`
driving it along the roadmap (:mod:`.roadmap`); the light cup (30 g), which
topples when the hand hits it (real contact); an :class:`~drake_curio.experiments.icub_cup.systems.Experimenter`; the
two eye cameras rendering colour images at ``block`` times the observation's
size, turned into one grayscale vector by an :class:`~drake_curio.experiments.icub_cup.systems.EyeObservation`.

The grasp: icub-models has no fingers, so a grasp is a Drake weld
constraint between the hand and the cup (MultibodyPlant.AddWeldConstraint,
inactive by default), switched on by :func:`grasp_event` only when the hand
has just closed around the cup -- the cup upright, its axis within
``GRASP_REACH[0]`` of the palm centre across and the palm at the height of
the cup's upper part -- and switched off when the hand opens.  The weld
holds the cup upright on the palm's axis with its top ``GRASP_TOP`` above
the palm centre, the hand around the cup's upper part, which lifts a cup
standing on the table by about 1 cm; while it holds, contact between the
hand (and forearm) and the cup is filtered out in the context (the hand's hull stands
for the fingers and would otherwise push against the weld).

The open hand (:attr:`IcubCupConfig.open_hand`).  The hand's hull has no
gap where an open hand's spread fingers would let the cup in: with it
alone (``hull``) a hand moving onto the cup's node always topples the cup
before it is around it, and no grasp of a standing cup is possible.  So
while the hand is open, contact between the hull and the cup is filtered
out: the spread hand passes around the cup.  With ``fingertips`` (the
default) the open hand's outstretched fingertips, a box across the far end
of the hull (:data:`FINGERTIPS`), still push: a hand whose fingers lead
towards the cup displaces or topples it (seed 002 Sec. 6.1: "the
outstretched hand ... displace[s] or topple[s] the plastic-cup"), while
one arriving with its wrist or its side first (from the North or the East
of the cup's node) closes around it.  ``admits-cup`` (the former world)
has no fingertips: the open hand passes around the cup from every side.
The forearm and a closed hand always push.  The filters follow the hand at
each step's start, with the grasp; a Hand-close or Hand-open step does not
move the hand, so the step's lag does not show.

Time structure (seed 002 Sec. 6.1).  The experimenter stands a fallen cup
up again after ``experimenter_delay`` (default 60-120 s, 120-240 steps)
and only once the hand is ``experimenter_clearance`` (25 cm) from its
place; the eyes (``eyes="fixed"``) stay where the home pose puts them,
aimed at the cup, so the image moves only where the robot's arm, hand or
the cup move.  Contact is Drake's ``sap`` discrete approximation, which gives the same
topple at 2, 5 and 10 ms plant steps; the ``fast`` mode simulates at 10
ms (benchmarks/icub_cup_fast.py compares it with the dynamic mode).
:meth:`IcubCupConfig.former` is the former world: the open hand passing
around the cup, the eyes on the head, a 2-6 s restoration with 12 cm of
clearance, the lagged contact approximation and the former targets.

The world events (drake_curio.systems.world_events) run at the start of
every action step, before the controller reads the next action: the grasp,
then the experimenter's restoration of the cup.
"""

from __future__ import annotations

import dataclasses as dc
import functools

import numpy as np
from pydrake.common.schema import Transform
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder

from drake_curio.bounds import bounded, check
from drake_curio.experiments.icub_cup.roadmap import load_roadmap, solve_order
from drake_curio.scenes.icub_body import PALM, PALM_NORMAL, UPPER_BODY_JOINTS, palm_in_world
from drake_curio.experiments.icub_cup.systems import ACTIONS, EyeObservation, Experimenter, RoadmapController, tilt
from drake_curio.scenes.scenario import load_scenario
from drake_curio.scenes.station import Station, build_station

CUP_HALF_HEIGHT = 0.055
"""models/props/cup.sdf: an 11 cm cup, its link frame at its centre."""
GRASP_TOP = 0.035
"""The welded cup's top lies this far above the palm centre: at the
roadmap's plane (palm 8.5 cm above the table) a held cup clears the table by 1 cm."""
GRASP_REACH = (0.06, (-0.01, 0.06))
"""A closing hand grasps the cup when the cup's axis passes within 6 cm of
the palm centre and the cup's top lies between 1 cm below and 6 cm above
the palm centre, the cup upright (tilt under GRASP_TILT)."""
GRASP_TILT = np.radians(20.0)
FAST_PLANT_STEP = 0.01
"""The fast mode's plant step (s): five times the dynamic mode's."""
MODES = ("dynamic", "fast")
OPEN_HANDS = ("fingertips", "admits-cup", "hull")
EYES = ("fixed", "head")
TARGET_NODES = {
    "source": ((3, 2), (3, 3), (3, 1), (4, 2), (2, 2)),
    "former": ((4, 1), (3, 1), (5, 1), (4, 0), (4, 2)),
}
"""The nodes (i, j) where a dropped cup earns the external reward.
``source``: seed 002 Sec. 6.3's (6, 2), (6, 3), (6, 1), (5, 2), (7, 2), its
lost digits restored (docs/results/icub-cup.md), with its x counted from
this grid's East end (i = 9 - x; the cup's node (7, 3) is then the source's
(2, 3)); ``former``: (4, 1) and its neighbours."""
FINGERTIPS = ((-0.139, 0.008, 0.02), (0.02, 0.03, 0.08))
"""The open hand's outstretched fingertips in the r_hand frame: a box
(centre, size) across the far end of the hand's hull, 8 cm from the palm
centre along the fingers."""
FORMER = dict(open_hand="admits-cup", eyes="head", experimenter_delay=(2.0, 6.0), experimenter_clearance=0.12,
              targets="former", contact="lagged", floor=False,
              cup_damping=0.0)


@dc.dataclass(frozen=True)
class IcubCupConfig:
    seed: int = bounded(0, ge=0)
    plant_step: float = bounded(0.002, gt=0, le=0.01, unit="s")
    """The dynamic mode's MultibodyPlant step (s); the scene's own is 1 ms."""
    action_period: float = bounded(0.5, gt=0, le=10, unit="s")
    """Simulated seconds per roadmap action (a move between nodes)."""
    eye_size: tuple[int, int] = (75, 100)
    """Observation image size per eye (rows, columns): the source's 75 x 100."""
    block: int = bounded(2, ge=1, le=8)
    """Rendered at block times eye_size and averaged over block x block pixels."""
    experimenter_delay: tuple[float, float] = (60.0, 120.0)
    """Seconds between the cup's fall and its restoration, drawn uniformly:
    long enough that the toppled phase lasts over 120 steps, as "cup down"
    must to be the slowest cause of the images (docs/results/icub-cup.md)."""
    experimenter_clearance: float = bounded(0.25, ge=0.05, le=0.5, unit="m")
    """How far the hand must be from the cup's place for the experimenter
    to put the cup back (seed 002 Fig. 9c: it replaced the cup "only when
    the icub's hand is around far east")."""
    contact: str = bounded("sap", choices=("sap", "lagged"))
    """MultibodyPlant's discrete contact approximation: ``sap`` gives the
    same topple at 2, 5 and 10 ms steps, ``lagged`` (the former world's)
    slides the cup at 10 ms where it topples it at 2 ms
    (docs/results/icub-cup.md)."""
    mode: str = bounded("dynamic", choices=MODES)
    """``dynamic``: the plant at ``plant_step``; ``fast``: the same plant
    and contact at FAST_PLANT_STEP, validated against it (benchmarks/icub_cup_fast.py)."""
    open_hand: str = bounded("fingertips", choices=OPEN_HANDS)
    """How the open hand meets the cup (module docstring): ``fingertips``,
    ``admits-cup`` (the former world's) or ``hull``."""
    cup_damping: float = bounded(1e-4, ge=0, le=1e-2, unit="N m s / rad")
    """Angular damping of the cup's free motion, standing for the rolling
    resistance a plastic cup has and a rigid cylinder lacks: a toppled cup
    rolls some 30 cm and stops on the table instead of rolling off it
    (measured); 0 in the former world."""
    floor: bool = True
    """A floor (a collision box, its face at z = 0) where a cup that rolled
    off the table comes to rest; without it (the former world) such a cup
    falls for ever."""
    eyes: str = bounded("fixed", choices=EYES)
    """``fixed``: the eyes held where the home pose puts them, aimed at the
    cup (the head held still); ``head``: on the head, moving with the
    roadmap's poses (the former world's)."""
    targets: str = bounded("source", choices=tuple(TARGET_NODES))
    """Where a dropped cup earns the external reward (:data:`TARGET_NODES`)."""

    @property
    def time_step(self) -> float:
        """The plant step the mode simulates at (s)."""
        return FAST_PLANT_STEP if self.mode == "fast" else self.plant_step

    @classmethod
    def former(cls, **changes) -> "IcubCupConfig":
        """The world of the runs before the source's time structure
        (docs/results/icub-cup.md keeps their results): the open hand passing
        around the cup, the eyes on the head, a 2-6 s restoration and the
        targets (4, 1) and its neighbours."""
        return cls(**{**FORMER, **changes})

    def __post_init__(self):
        check(self)
        for plant_step in dict.fromkeys((self.plant_step, self.time_step)):  # the dynamic mode's, the mode's
            steps = self.action_period / plant_step
            if abs(steps - round(steps)) > 1e-9:
                raise ValueError(f"IcubCupConfig.action_period={self.action_period}; must be a whole number "
                                 f"of plant steps ({plant_step} s)")
        rows, columns = self.eye_size
        if not (4 <= rows <= 480 and 4 <= columns <= 640 and 1 <= self.block <= 8):
            raise ValueError(f"IcubCupConfig: eye_size={self.eye_size} and block={self.block}; need 4 <= rows <= 480, "
                             f"4 <= columns <= 640 and 1 <= block <= 8")
        low, high = self.experimenter_delay
        if not 0 <= low <= high <= 600:
            raise ValueError(f"IcubCupConfig.experimenter_delay={self.experimenter_delay}; need 0 <= low <= high <= 600 s")


@dc.dataclass
class IcubCupWorld:
    config: IcubCupConfig
    diagram: object
    station: Station
    controller: RoadmapController
    experimenter: Experimenter
    observation: EyeObservation
    grasp: object
    """The weld constraint's id."""
    cup_place: RigidTransform
    simulator: Simulator | None = None

    @property
    def plant(self):
        return self.station.plant

    def plant_context(self, context=None):
        context = context if context is not None else self.simulator.get_context()
        return self.plant.GetMyContextFromRoot(context)

    def cup_pose(self, context=None) -> RigidTransform:
        plant = self.plant
        return plant.GetBodyByName("cup").EvalPoseInWorld(self.plant_context(context))

    def cup_tilt(self, context=None) -> float:
        return tilt(self.cup_pose(context))

    def grasped(self, context=None) -> bool:
        return bool(self.plant.GetConstraintActiveStatus(self.plant_context(context), self.grasp))


def drawn_station(config: IcubCupConfig):
    """The world's plant as a station without its cameras: what a replay draws."""
    return build_station(dc.replace(_scenario(config), cameras=[]), weld_uncontrolled=True)


def _scenario(config: IcubCupConfig):
    scenario = load_scenario("icub-cup")
    rows, columns = config.eye_size
    eyes = []
    for camera in scenario.cameras:
        if camera.name in ("left_eye", "right_eye"):  # a CameraConfig (Drake's, not a dataclass)
            camera.width, camera.height = columns * config.block, rows * config.block
            camera.depth = camera.label = False
            if config.eyes == "fixed":
                camera.X_PB = Transform(fixed_eye(camera.name, _cup_centre()))
            eyes.append(camera)
    robot = dc.replace(scenario.robot, controlled_joints=list(UPPER_BODY_JOINTS))
    return dc.replace(scenario, time_step=config.time_step, contact_approximation=config.contact, cameras=eyes,
                      robot=robot)


def fixed_eye(name: str, target) -> RigidTransform:
    """The ``fixed`` eyes' pose in the world: where the home pose puts the
    eye ``name`` (left_eye or right_eye, on the head), turned to look at
    ``target`` with the image's rows level (a camera looks along its z, x to
    the image's right, y down)."""
    X_WE = _home_eye(name)
    forward = np.asarray(target, dtype=float) - X_WE.translation()
    z = forward / np.linalg.norm(forward)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    return RigidTransform(RotationMatrix(np.column_stack([x, np.cross(z, x), z])), X_WE.translation())


@functools.cache
def _home_eye(name: str) -> RigidTransform:
    from drake_curio.scenes.icub_body import upper_body_world

    scenario = load_scenario("icub-cup")
    camera = next(c for c in scenario.cameras if c.name == name)
    world = upper_body_world()
    X_WH = world.plant.GetFrameByName("head").CalcPoseInWorld(world.context)
    return X_WH @ camera.X_PB.GetDeterministicValue()


@functools.cache
def _cup_centre() -> tuple[float, float, float]:
    """The cup's centre at its place, as the scene's directives put it."""
    from pydrake.multibody.parsing import LoadModelDirectives

    from drake_curio.scenes.packages import models_dir

    scenario = load_scenario("icub-cup")
    directives = LoadModelDirectives(str(models_dir() / scenario.directives.removeprefix("package://drake_curio/")))
    cup = next(d.add_model for d in directives.directives if d.add_model and d.add_model.name == "cup")
    return tuple(cup.default_free_body_pose["cup"].translation)


def _before_finalize(added: list, config: IcubCupConfig):
    """A before_finalize hook adding what the world puts in the plant; the
    weld's id is appended to ``added``.

    - The floor (``floor``): a collision box, its face at z = 0.
    - The open hand's fingertips (``open_hand="fingertips"``): a body
      ``r_fingertips`` welded to the hand, its one collision box
      :data:`FINGERTIPS` (no visual: the eyes see the hand's mesh; the
      other worlds' plants have no such body).
    - The hand-cup weld (module docstring): frame P on the hand at the palm
      centre, z up when the palm faces down; frame Q on the cup's axis
      GRASP_TOP below its top, z along its axis.  Constraints are active by
      default; :func:`build_icub_cup` sets the context's status off."""
    def hook(plant) -> None:
        from pydrake.geometry import Box, ProximityProperties
        from pydrake.multibody.tree import SpatialInertia

        hand, cup = plant.GetBodyByName("r_hand"), plant.GetBodyByName("cup")
        if config.floor:
            plant.RegisterCollisionGeometry(plant.world_body(), RigidTransform([0.0, 0.0, -0.05]), Box(4.0, 4.0, 0.1),
                                            "floor", ProximityProperties())
        if config.open_hand == "fingertips":
            centre, size = FINGERTIPS
            body = plant.AddRigidBody("r_fingertips", hand.model_instance(),
                                      SpatialInertia.SolidBoxWithMass(0.005, *size))
            plant.WeldFrames(hand.body_frame(), body.body_frame(), RigidTransform(centre))
            plant.RegisterCollisionGeometry(body, RigidTransform(), Box(*size), "r_fingertips", ProximityProperties())
        down = np.asarray(PALM_NORMAL, dtype=float)
        X_HP = RigidTransform(RotationMatrix.MakeFromOneVector(-down, 2), PALM)
        X_CQ = RigidTransform([0.0, 0.0, CUP_HALF_HEIGHT - GRASP_TOP])
        added.append(plant.AddWeldConstraint(hand, X_HP, cup, X_CQ))

    return hook


def build_icub_cup(config: IcubCupConfig = IcubCupConfig(), perception=None, agent=None) -> IcubCupWorld:
    """The world's Diagram and its Simulator.  ``perception``: a
    SlowFeatureSystem fed the observation and the abstracted state, its
    ``gate`` exported as the Diagram's input ``gate``, its outputs exported
    under their names.  ``agent``: a stepwise agent closing the loop (the
    CCSA agent, :class:`~drake_curio.learning.ccsa.CcsaStepwise`) in a
    :class:`~drake_curio.systems.stepwise_controller.StepwiseController`
    named ``agent``: its sensation [s^Phi, 0, observation] (this Diagram has
    no external task: the reward entry is 0), its motor the roadmap's action,
    its event at each action step's start, where the roadmap reads the action,
    from the end of the first period (the move from home to the start node;
    drive it with :func:`run_closed_loop`); the Diagram then has no
    ``action`` input."""
    roadmap = load_roadmap()
    added = []
    station = build_station(_scenario(config), weld_uncontrolled=True,
                            before_finalize=_before_finalize(added, config))
    plant = station.plant
    grasp = added[0]
    order = [station.controlled_joints.index(name) for name in UPPER_BODY_JOINTS]
    if order != list(range(len(UPPER_BODY_JOINTS))):
        raise RuntimeError("icub-cup: the station's controlled joints are not in the roadmap's order")
    home = station.home_controlled_state()[: len(UPPER_BODY_JOINTS)]
    start = solve_order(roadmap.spec, _nearest_node(roadmap, station))[0]
    builder = DiagramBuilder()
    station_system = builder.AddNamedSystem("station", station.diagram)
    controller = builder.AddNamedSystem("roadmap", RoadmapController(roadmap.poses, home, start, config.action_period))
    cup_body, hand_body = plant.GetBodyByName("cup"), plant.GetBodyByName("r_hand")
    default_pose = getattr(plant, "GetDefaultFloatingBaseBodyPose", None) or plant.GetDefaultFreeBodyPose
    place = default_pose(cup_body)
    experimenter = builder.AddNamedSystem("experimenter", Experimenter(
        int(cup_body.index()), int(hand_body.index()), place.translation(), seed=config.seed,
        delay=config.experimenter_delay, hand_clearance=config.experimenter_clearance))
    rows, columns = config.eye_size
    observation = builder.AddNamedSystem("eyes", EyeObservation(rows * config.block, columns * config.block,
                                                                config.block))
    builder.Connect(controller.GetOutputPort("desired_state"), station_system.GetInputPort("icub.desired_state"))
    builder.Connect(station_system.GetOutputPort("body_poses"), experimenter.GetInputPort("body_poses"))
    builder.Connect(station_system.GetOutputPort("left_eye.color_image"), observation.GetInputPort("left_image"))
    builder.Connect(station_system.GetOutputPort("right_eye.color_image"), observation.GetInputPort("right_image"))
    if agent is None:
        builder.ExportInput(controller.GetInputPort("action"), "action")
    else:
        from pydrake.systems.primitives import ConstantVectorSource, Multiplexer

        from drake_curio.systems.stepwise_controller import StepwiseController

        size = observation.GetOutputPort("observation").size()
        stepwise = builder.AddNamedSystem("agent", StepwiseController(agent, 2 + size, 1, config.action_period,
                                                                      p_len=1, offset=config.action_period))
        sensation = builder.AddNamedSystem("sensation", Multiplexer([1, 1, size]))
        no_reward = builder.AddNamedSystem("no_external_reward", ConstantVectorSource([0.0]))
        builder.Connect(controller.GetOutputPort("abstracted_state"), sensation.get_input_port(0))
        builder.Connect(no_reward.get_output_port(), sensation.get_input_port(1))
        builder.Connect(observation.GetOutputPort("observation"), sensation.get_input_port(2))
        builder.Connect(sensation.get_output_port(), stepwise.GetInputPort("sensation"))
        builder.Connect(stepwise.GetOutputPort("motor"), controller.GetInputPort("action"))
    for port in ("node", "abstracted_state", "hand_closed"):
        builder.ExportOutput(controller.GetOutputPort(port), port)
    builder.ExportOutput(observation.GetOutputPort("observation"), "observation")
    builder.ExportOutput(station_system.GetOutputPort("body_poses"), "body_poses")
    builder.ExportOutput(station_system.GetOutputPort("query_object"), "query_object")
    if perception is not None:
        builder.AddNamedSystem("slow_features", perception)
        builder.Connect(observation.GetOutputPort("observation"), perception.GetInputPort("observation"))
        builder.Connect(controller.GetOutputPort("abstracted_state"), perception.GetInputPort("abstracted_state"))
        builder.ExportInput(perception.GetInputPort("gate"), "gate")
        for port in ("slow_features", "estimation_error", "abstraction"):
            builder.ExportOutput(perception.GetOutputPort(port), port)
    diagram = builder.Build()
    diagram.set_name("icub_cup")
    world = IcubCupWorld(config, diagram, station, controller, experimenter, observation, grasp, place)
    world.simulator = Simulator(diagram)
    context = world.simulator.get_mutable_context()
    if agent is None:
        diagram.GetInputPort("action").FixValue(context, [0.0])
    if perception is not None:
        diagram.GetInputPort("gate").FixValue(context, [1.0])
    set_grasp(world, context, held=False, closed=False)  # the roadmap's hand starts open
    if config.cup_damping:
        cup_joint = next(plant.get_joint(index) for index in plant.GetJointIndices(cup_body.model_instance()))
        cup_joint.SetDampingVector(plant.GetMyMutableContextFromRoot(context), [config.cup_damping] * 3 + [0.0] * 3)
    return world


def _nearest_node(roadmap, station: Station) -> tuple[int, int]:
    """The node whose palm position is nearest the home pose's palm."""
    plant = station.plant
    context = plant.CreateDefaultContext()
    palm = palm_in_world(plant, context)
    return min(np.ndindex(roadmap.spec.columns, roadmap.spec.rows),
               key=lambda node: np.linalg.norm(roadmap.positions[node] - palm))


def palm_position(world: IcubCupWorld, context=None) -> np.ndarray:
    return palm_in_world(world.plant, world.plant_context(context))


def can_grasp(world: IcubCupWorld, context=None) -> bool:
    """The hand-cup geometry a grasp needs (module docstring)."""
    X_WC = world.cup_pose(context)
    top = X_WC @ np.array([0.0, 0.0, CUP_HALF_HEIGHT])
    palm = palm_position(world, context)
    across, above = np.linalg.norm(top[:2] - palm[:2]), top[2] - palm[2]
    low, high = GRASP_REACH[1]
    return tilt(X_WC) < GRASP_TILT and across <= GRASP_REACH[0] and low <= above <= high


def set_grasp(world: IcubCupWorld, context, held: bool, closed: bool = True) -> None:
    """Switch the weld, and the contact filters between the cup and the
    hand's bodies as the hand holds the cup, is closed or is open
    (:attr:`IcubCupConfig.open_hand`, module docstring)."""
    plant = world.plant
    plant.SetConstraintActiveStatus(plant.GetMyMutableContextFromRoot(context), world.grasp, held)
    for body, touches in contact_of_hand(world.config.open_hand, held, closed).items():
        _filter(world, context, (body,), not touches)


def contact_of_hand(open_hand: str, held: bool, closed: bool) -> dict[str, bool]:
    """Which of the hand's bodies touch the cup: none while it holds the
    cup; the forearm always otherwise; a closed hand by its hull; an open
    one by its fingertips (``fingertips``), by nothing (``admits-cup``) or
    by its hull (``hull``)."""
    touches = ({"r_forearm": False, "r_hand": False} if held else
               {"r_forearm": True, "r_hand": closed or open_hand == "hull"})
    if open_hand == "fingertips":  # the only world whose hand has them
        touches["r_fingertips"] = not held and not closed
    return touches


def _filter(world: IcubCupWorld, context, bodies, excluded: bool) -> None:
    """Contact between ``bodies`` and the cup off (``excluded``) or on."""
    world.station.set_contact(context, bodies, ("cup",), not excluded)


def hand_closed(world: IcubCupWorld, context) -> bool:
    return world.diagram.GetOutputPort("hand_closed").Eval(context)[0] > 0.5


def grasp_event(world: IcubCupWorld):
    """The world event of the grasp: a hand that has closed since the last
    step grasps the cup if :func:`can_grasp`; an open hand lets go; the
    contact filter follows the hand (:func:`set_grasp`)."""
    def event(context, step) -> None:
        closed = hand_closed(world, context)
        held = world.grasped(context)
        if not closed and held:
            held = False
        elif closed and not held and not event.was_closed and can_grasp(world, context):
            held = True
        if (held, closed) != event.applied:
            set_grasp(world, context, held, closed)
            event.applied = (held, closed)
        event.was_closed = closed

    event.was_closed = False
    event.applied = (False, False)  # as built (build_icub_cup): no weld, the hand open
    return event


def experimenter_event(world: IcubCupWorld):
    """The world event of the experimenter: when its ``restore`` output says
    so, the cup goes back upright, at rest, at its place -- unless the hand
    holds it (a cup carried away is not taken from the hand)."""
    cup = world.plant.GetBodyByName("cup")
    experimenter = world.experimenter

    def event(context, step) -> None:
        experimenter_context = experimenter.GetMyMutableContextFromRoot(context)
        if experimenter.GetOutputPort("restore").Eval(experimenter_context)[0] < 0.5 or world.grasped(context):
            return
        plant_context = world.plant.GetMyMutableContextFromRoot(context)
        world.plant.SetFreeBodyPose(plant_context, cup, world.cup_place)
        world.plant.SetVelocities(plant_context, cup.model_instance(), np.zeros(6))
        experimenter.restored(experimenter_context)

    return event


def step(world: IcubCupWorld, action: int | str, events) -> None:
    """One action step: the world events, then ``action`` for one period."""
    index = ACTIONS.index(action) if isinstance(action, str) else int(action)
    simulator = world.simulator
    context = simulator.get_mutable_context()
    k = int(round(context.get_time() / world.config.action_period))
    for event in events:
        event(context, k)
    world.diagram.GetInputPort("action").FixValue(context, [float(index)])
    simulator.AdvanceTo((k + 1) * world.config.action_period)


def run_closed_loop(world: IcubCupWorld, steps: int, events) -> None:
    """Drive a world built with an ``agent`` for ``steps`` action steps: at
    each step's start the world events, then (the Simulator's events at that
    instant) the agent's step and the roadmap's reading of its action, as
    :func:`step` does for an action given from outside
    (:func:`~drake_curio.systems.world_events.run_episodes`)."""
    from drake_curio.systems.world_events import run_episodes

    run_episodes(world.simulator, world.config.action_period, steps, events)
