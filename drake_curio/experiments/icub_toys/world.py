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

The robot's own strategies (:mod:`.manipulation`): an
:class:`~.manipulation.ArmController` drives the controlled joints (the
looking pose's and :data:`~.manipulation.ARM_JOINTS`) along a planned
motion, given as a world event; the grasp's ball constraint is switched on
and off as world events at the motion's grip times.  :meth:`IcubToysWorld.perform`
is one trial of seed 000 Alg. IV.1: the caregiver first puts the goal toy
down when another is on the table (the robot "can ask the caregiver to
switch to a specific object" at any time); ``ask`` is a new presentation
of it by the caregiver; ``push`` and ``take-lift-drop`` act on it; the world
settles and the camera looks ("during the execution of the action, the
vision processing system is inactive").
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem

from drake_curio.bounds import bounded, check
from drake_curio.experiments.icub_toys.appearance import LIGHTS, look, renderers
from drake_curio.experiments.icub_toys.manipulation import (ARM_JOINTS, GRASP_TOLERANCE, ArmController, ArmPlanner,
                                                             hold_point, reach_radius)
from drake_curio.experiments.icub_toys.views import (AREA, CAMERA, LOOKING, TABLE_TOP, TOY_SETS, TOYS, place_toys, toy_url,
                                                     toys_scenario)
from drake_curio.experiments.icub_toys.learner import STRATEGIES
from drake_curio.systems.discrete_state import discrete_groups, set_discrete_groups
from drake_curio.systems.maybe import Maybe

TEACHERS = ("unbiased", "biased")
CONTROLLED = tuple(dict.fromkeys((*LOOKING, *ARM_JOINTS)))
SIDES = ((0.0, 0.0), (np.pi, 0.0), (np.pi / 2, 0.0), (-np.pi / 2, 0.0), (0.0, np.pi / 2), (0.0, -np.pi / 2))
"""The sides a toy can be put down on: (roll, pitch) before its turn about the vertical."""
CLEARANCE = 0.001
VIEWS = 7
"""The stream of the views' generators, (seed, VIEWS, k): apart from the caregiver's (seed)."""
REST_STEP = 0.1
"""Seconds between two checks of the settling toy's speed."""
PLAIN_WORLD = {"toys": "plain", "rest_speed": 0.0, "lightings": 1, "gain": 0.0, "view_shift": 0.0, "view_turn": 0.0,
               "blur": 0.0, "rgb_noise": 0.0, "depth_noise": 0.0}
"""The world settings of the first reported runs (:class:`IcubToysConfig`'s docstring), the others default."""
REACH_MARGIN = 0.08
"""A toy whose centre ends farther than this (m) outside the manipulation area, or below the table
top (knocked off the table), is out of the robot's reach: the caregiver puts it back before the next trial."""


@dc.dataclass(frozen=True)
class IcubToysConfig:
    """The world.  The defaults are the task calibrated in docs/results/icub-toys.md ("How hard the task
    is"): the textured toys, settled to rest, seen by a camera whose light, place and noise vary per view
    so that Random's first 150 trials recognise about 75-80 % of the database (the source's Random: 50 of
    64).  ``IcubToysConfig(**PLAIN_WORLD)`` is the world of the first runs: the plain toys in the
    renderer's exact images, settled for ``settle`` s."""

    mode: str = bounded("dynamic", choices=("dynamic",))
    seed: int = bounded(0, ge=0)
    teacher: str = bounded("unbiased", choices=TEACHERS)
    toys: str = bounded("textured", choices=TOY_SETS)
    """The toys' models (:data:`~.views.TOY_SETS`): coloured primitives, or printed faces and fur."""
    plant_step: float = bounded(0.002, gt=0, le=0.01, unit="s")
    settle: float = bounded(1.0, gt=0, le=10, unit="s")
    """Simulated seconds a toy put down, pushed or dropped is left before the camera looks; then, with
    ``rest_speed``, more until it is at rest."""
    rest_speed: float = bounded(0.01, ge=0, le=1, unit="m/s")
    """At rest: every point of the toy moved slower than this over the last ``REST_STEP`` s
    (:meth:`IcubToysWorld.mean_speed`); the world runs on by ``REST_STEP`` until then, ``settle_limit`` s at
    the most.  0: no check, ``settle`` s alone."""
    settle_limit: float = bounded(5.0, gt=0, le=20, unit="s")
    """The most simulated seconds a settle lasts, however the toy still moves (a rolling ball)."""
    database: int = bounded(64, ge=1, le=64, unit="views per toy")
    """Views per toy of the evaluation database (Sec. V-C: 64), the first of the poses file's; fewer for a quick look."""
    lightings: int = bounded(3, ge=1, le=len(LIGHTS))
    """Light setups a view is lit by, one drawn per view (:mod:`.appearance`); 1: the camera's headlight alone."""
    gain: float = bounded(0.3, ge=0, le=1)
    """Spread of the per-view brightness and colour gain, exp(N(0, gain)) per channel (:mod:`.appearance`)."""
    view_shift: float = bounded(0.03, ge=0, le=0.05, unit="m")
    """Standard deviation of the camera's per-view displacement along each axis (:mod:`.appearance`)."""
    view_turn: float = bounded(3.0, ge=0, le=5, unit="deg")
    """Standard deviation of the camera's per-view turn about a random axis (:mod:`.appearance`)."""
    blur: float = bounded(0.0, ge=0, le=5, unit="pixels")
    """Standard deviation of the colour image's Gaussian blur (:mod:`.appearance`)."""
    rgb_noise: float = bounded(16.0, ge=0, le=50, unit="8-bit levels")
    """Standard deviation of the colour image's additive noise (:mod:`.appearance`)."""
    depth_noise: float = bounded(0.005, ge=0, le=0.02, unit="m at 1 m")
    """The depth image's noise: standard deviation depth_noise z^2 at depth z (:mod:`.appearance`)."""

    def __post_init__(self):
        check(self)


@dc.dataclass
class Trial:
    """What one trial did and what the camera saw after it."""

    strategy: str
    toy: str
    colour: np.ndarray
    depth: np.ndarray
    moved: bool
    """The strategy acted: the caregiver presented, or the arm's motion could be planned."""
    switched: bool
    """The caregiver first put this toy on the table (it was not there) before the robot's strategy."""
    pose: list[float]
    """The toy's settled pose: x, y, z (m), roll, pitch, yaw (rad)."""
    held: bool = False
    """Take-lift-drop's grasp held the toy."""
    lost: bool = False
    """The toy ended out of reach (module constant REACH_MARGIN): the caregiver puts it back before the next trial."""
    recognition: object = None
    """The recogniser's :class:`~drake_curio.learning.recognition.Recognition` of the view before it was
    learnt, set by the learner that judged it (:class:`~.learner.RecognitionModel`); None: no object in view."""


def presentation(toy: str, teacher: str, rng: np.random.Generator) -> tuple[float, float, float, int]:
    """(x, y, yaw, side index) of the caregiver's next showing of ``toy``."""
    if toy not in TOYS:
        raise ValueError(f"unknown toy {toy!r}; valid: {', '.join(TOYS)}")
    if teacher == "biased":
        return float(np.mean(AREA[0])), float(np.mean(AREA[1])), 0.0, 0
    (x0, x1), (y0, y1) = AREA
    return (float(rng.uniform(x0, x1)), float(rng.uniform(y0, y1)), float(rng.uniform(-np.pi, np.pi)),
            int(rng.integers(len(SIDES))))


def toy_radii(toys: str = "plain") -> dict[str, float]:
    """Each toy's :func:`~.manipulation.reach_radius`, from its model alone."""
    from pydrake.multibody.plant import AddMultibodyPlantSceneGraph
    from pydrake.systems.framework import DiagramBuilder

    from drake_curio.scenes.packages import make_parser

    plant, scene_graph = AddMultibodyPlantSceneGraph(DiagramBuilder(), 0.0)
    parser = make_parser(plant, icub_model=None)
    for toy in TOYS:
        parser.AddModels(url=toy_url(toy, toys))
    return {toy: reach_radius(plant, scene_graph.model_inspector(), toy) for toy in TOYS}


def _grasp_constraints(radii: dict[str, float], added: dict):
    """A before_finalize hook adding one ball constraint per toy (the grasp,
    :mod:`.manipulation`) into ``added``; :class:`IcubToysWorld` switches them off."""
    def hook(plant) -> None:
        hand = plant.GetBodyByName("r_hand")
        for toy in TOYS:
            body = plant.GetBodyByName(toy)
            added[toy] = plant.AddBallConstraint(hand, hold_point(radii[toy]), body, body.default_com())

    return hook


def toys_station(config: IcubToysConfig, radii=None, grasps=None):
    """The world's station: the arm's joints controlled from the looking
    pose, the others welded, the overhead camera, the grasp constraints
    (into ``grasps``)."""
    from drake_curio.scenes.station import build_station

    scenario = toys_scenario(config.toys)
    robot = dc.replace(scenario.robot, home={**scenario.robot.home, **LOOKING}, controlled_joints=list(CONTROLLED))
    cameras = [camera for camera in scenario.cameras if camera.name == CAMERA]
    return build_station(dc.replace(scenario, time_step=config.plant_step, robot=robot, cameras=cameras),
                         weld_uncontrolled=True,
                         before_finalize=_grasp_constraints(toy_radii(config.toys) if radii is None else radii,
                                                            {} if grasps is None else grasps),
                         renderers=renderers(config.lightings))


class IcubToysWorld:
    """``learner``: a learner closing the loop inside the Diagram
    (:func:`run_curious_toys`): a :class:`~drake_curio.systems.curiosity_controller.CuriosityController`
    named ``learner``, one event per trial every ``TRIAL_PERIOD`` s, whose
    ``outcome`` is a :class:`TrialSensor`'s."""

    def __init__(self, config: IcubToysConfig = IcubToysConfig(), learner=None):
        from pydrake.systems.analysis import Simulator
        from pydrake.systems.framework import DiagramBuilder

        self.config = config
        home = {**toys_scenario(config.toys).robot.home, **LOOKING}
        self.radii, self.grasps = toy_radii(config.toys), {}
        self.station = toys_station(config, self.radii, self.grasps)
        builder = DiagramBuilder()
        station = builder.AddNamedSystem("station", self.station.diagram)
        home_q = self.station.home_controlled_state()[: len(CONTROLLED)]
        self.arm = builder.AddNamedSystem("arm", ArmController(len(CONTROLLED), home_q))
        builder.Connect(self.arm.GetOutputPort("desired_state"),
                        station.GetInputPort(f"{self.station.robot_name}.desired_state"))
        for port in ("color_image", "depth_image"):
            builder.ExportOutput(station.GetOutputPort(f"{CAMERA}.{port}"), port)
        builder.ExportOutput(station.GetOutputPort("query_object"), "query_object")
        builder.ExportOutput(self.arm.GetOutputPort("grip"), "grip")
        self.controller = self.sensor = None
        if learner is not None:
            from drake_curio.systems.curiosity_controller import CuriosityController

            self.sensor = builder.AddNamedSystem("trial", TrialSensor())
            self.controller = builder.AddNamedSystem(
                "learner", CuriosityController(learner, TRIAL_PERIOD, _observe, settle=0.0))
            builder.Connect(self.sensor.GetOutputPort("outcome"), self.controller.GetInputPort("outcome"))
        self.diagram = builder.Build()
        self.simulator = Simulator(self.diagram)
        plant_context = self.station.plant.GetMyMutableContextFromRoot(self.simulator.get_mutable_context())
        for constraint in self.grasps.values():
            self.station.plant.SetConstraintActiveStatus(plant_context, constraint, False)
        self.simulator.Initialize()
        self.planner = ArmPlanner(list(CONTROLLED), home, self.radii)
        self._controlled = np.array([self.station.plant.GetJointByName(j).position_start() for j in CONTROLLED])
        self.rng = np.random.default_rng(config.seed)
        self.shown: str | None = None
        self.views = 0
        """Views the camera has taken: view k's appearance is drawn from its own generator (seed, VIEWS, k)."""
        self._camera = self.station.diagram.GetSubsystemByName(f"camera_{CAMERA}")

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

    def present(self, toy: str, pose: tuple[float, float, float, int] | None = None) -> None:
        """The caregiver puts ``toy`` down (at ``pose``, else as the teacher
        does), and the world settles."""
        pose = presentation(toy, self.config.teacher, self.rng) if pose is None else pose
        context = self.simulator.get_mutable_context()
        self.put_down(context, toy, *pose)
        self.simulator.Initialize()
        self.settle(toy)

    def settle(self, toy: str) -> float:
        """Let the world run until ``toy`` is at rest (``IcubToysConfig.settle``, ``rest_speed``,
        ``settle_limit``); returns the seconds it took."""
        context = self.simulator.get_context()
        start = context.get_time()
        self.simulator.AdvanceTo(start + self.config.settle)
        if self.config.rest_speed > 0:
            before = self.toy_pose(toy)
            while context.get_time() < start + self.config.settle_limit - 1e-9:
                step = min(REST_STEP, start + self.config.settle_limit - context.get_time())
                self.simulator.AdvanceTo(context.get_time() + step)
                after = self.toy_pose(toy)
                if self.mean_speed(toy, before, after, step) <= self.config.rest_speed:
                    break
                before = after
        return context.get_time() - start

    def mean_speed(self, toy: str, X_before, X_after, seconds: float) -> float:
        """An upper bound on the mean speed of every point of ``toy`` between two of its poses ``seconds``
        apart: its centre of mass's displacement plus its turn (rad) times its reach radius, over the time.
        Not the velocity now: point contact keeps a resting toy vibrating by about 1e-4 rad at tens of hertz,
        whose angular velocity (0.15 rad/s for the dog) says nothing of where the camera sees it."""
        from pydrake.common.eigen_geometry import AngleAxis

        com = self.station.plant.GetBodyByName(toy).default_com()
        moved = np.linalg.norm(X_after @ com - X_before @ com)
        turned = AngleAxis((X_before.rotation().inverse() @ X_after.rotation()).matrix()).angle()
        return float((moved + abs(turned) * self.radii[toy]) / seconds)

    def show(self, toy: str, pose: tuple[float, float, float, int] | None = None) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`present`, then the camera's (RGB, depth)."""
        self.present(toy, pose)
        return self.images()

    # -- the robot's strategies ----------------------------------------------------------
    def manipulate(self, strategy: str, toy: str, theta) -> tuple[bool, bool]:
        """Run ``strategy`` (push or take-lift-drop) on ``toy``, the one on the
        table, with ``theta`` = (x, y, s) (:mod:`.manipulation`), then let the world settle; returns
        (moved: the motion could be planned, held: the grasp held the toy)."""
        if toy != self.shown:
            raise ValueError(f"icub-toys: {toy} is not on the table ({self.shown} is)")
        context = self.simulator.get_mutable_context()
        plant = self.station.plant
        plant_context = plant.GetMyContextFromRoot(context)
        q_now, t0 = plant.GetPositions(plant_context)[self._controlled], context.get_time()
        centre = self._centre(plant_context, toy)
        plan = self.planner.push if strategy == "push" else self.planner.take_lift_drop
        motion = plan(toy, centre, theta[:2], float(theta[2]), q_now, t0)
        if motion is None:
            return False, False
        self.arm.start(self.arm.GetMyMutableContextFromRoot(context), motion)
        self.station.set_contact(context, ("r_hand",), (toy,), strategy != "take-lift-drop")
        held = False
        if motion.grip is not None:
            self.simulator.AdvanceTo(motion.grip[0])
            held = self.can_grasp(context, toy)
            self._grasp(context, toy, held)
            self.simulator.AdvanceTo(motion.grip[1])
            self._grasp(context, toy, False)
        self.simulator.AdvanceTo(motion.end)
        self.station.set_contact(context, ("r_hand",), (toy,), True)
        self.arm.start(self.arm.GetMyMutableContextFromRoot(context), None)
        self.settle(toy)
        return True, held

    def can_grasp(self, context, toy: str) -> bool:
        """The closing hand holds ``toy`` when its hold point is within GRASP_TOLERANCE of the toy's centre of mass."""
        plant = self.station.plant
        plant_context = plant.GetMyContextFromRoot(context)
        hold = plant.GetBodyByName("r_hand").EvalPoseInWorld(plant_context) @ hold_point(self.radii[toy])
        centre = self._centre(plant_context, toy)
        return bool(np.linalg.norm(hold - centre) <= GRASP_TOLERANCE)

    def _centre(self, plant_context, toy: str) -> np.ndarray:
        """The toy's centre of mass in the world."""
        body = self.station.plant.GetBodyByName(toy)
        return body.EvalPoseInWorld(plant_context) @ body.CalcCenterOfMassInBodyFrame(plant_context)

    def _grasp(self, context, toy: str, held: bool) -> None:
        plant = self.station.plant
        plant.SetConstraintActiveStatus(plant.GetMyMutableContextFromRoot(context), self.grasps[toy], held)

    def perform(self, strategy: str, toy: str, theta) -> Trial:
        """One trial (module docstring): the caregiver switches to ``toy`` if
        needed, ``strategy`` acts, the world settles, the camera looks."""
        if strategy not in STRATEGIES:
            raise ValueError(f"icub-toys: unknown strategy {strategy!r}; strategies: {', '.join(STRATEGIES)}")
        switched = strategy == "ask" or toy != self.shown
        if switched:
            self.present(toy)
        moved, held = (True, False) if strategy == "ask" else self.manipulate(strategy, toy, theta)
        colour, depth = self.images()
        pose = self.toy_state(toy)
        (x0, x1), (y0, y1) = AREA
        reachable = (x0 - REACH_MARGIN <= pose[0] <= x1 + REACH_MARGIN and y0 - REACH_MARGIN <= pose[1] <= y1 + REACH_MARGIN
                     and pose[2] > TABLE_TOP - 0.05)
        if not reachable:
            self.shown = None
        return Trial(strategy, toy, colour, depth, moved, switched and strategy != "ask", pose, held, not reachable)

    def toy_state(self, toy: str) -> list[float]:
        """The toy's pose: position (m) and roll, pitch, yaw (rad)."""
        from pydrake.math import RollPitchYaw

        X = self.toy_pose(toy)
        return [*np.round(X.translation(), 5).tolist(), *np.round(RollPitchYaw(X.rotation()).vector(), 4).tolist()]

    # -- checkpoints ---------------------------------------------------------------------
    @property
    def state(self) -> dict:
        """The physical state (the Diagram's discrete state and time), the toy
        on the table and the caregiver's generator: all a trial depends on."""
        context = self.context
        return {"time": context.get_time(), "discrete": discrete_groups(context), "shown": self.shown,
                "rng": self.rng.bit_generator.state, "views": self.views}

    @state.setter
    def state(self, values: dict) -> None:
        if values.get("shown") not in (None, *TOYS):
            raise ValueError(f"the world state's toy on the table is {values.get('shown')!r}; toys: {', '.join(TOYS)}")
        context = self.simulator.get_mutable_context()
        context.SetTime(float(values["time"]))
        set_discrete_groups(context, values["discrete"])
        self.arm.start(self.arm.GetMyMutableContextFromRoot(context), None)
        self.rng.bit_generator.state = values["rng"]
        self.shown = values["shown"]
        self.views = int(values.get("views", 0))  # a checkpoint from before views were counted: from 0
        self.simulator.Initialize()

    noise_state = state
    """The episodic runner's checkpoint of the world (:class:`~drake_curio.experiments.base.Experiment`):
    here the whole state, since the toy's pose carries over from one trial to the next."""

    def images(self) -> tuple[np.ndarray, np.ndarray]:
        """The camera's (RGB, depth) now, looked at as :mod:`.appearance`
        has it, from view ``views``'s own generator."""
        rng = np.random.default_rng([self.config.seed, VIEWS, self.views])
        self.views += 1
        return look(self._camera, self.simulator.get_mutable_context(), self.diagram.GetOutputPort("color_image"),
                    self.diagram.GetOutputPort("depth_image"), self.config, rng)

    def toy_pose(self, toy: str):
        plant = self.station.plant
        return plant.EvalBodyPoseInWorld(plant.GetMyContextFromRoot(self.context), plant.GetBodyByName(toy))


TRIAL_PERIOD = 20.0
"""Seconds between two events of the in-Diagram learner: longer than a trial
(a caregiver's switch and its settle, a motion of at most about 6 s and its settle: 16 s with the
default ``settle_limit``; a trial that runs past it is an error)."""


class TrialSensor(LeafSystem):
    """Output ``outcome``: the last :class:`Trial` (in a
    :class:`~drake_curio.systems.maybe.Maybe`, empty before the first), with the view the overhead camera took
    when the trial ended.  The driver writes it then (:meth:`record`, a world
    event) and the learner's next event reads it.  Read at the event
    instead, the view would differ: one second of settling does not bring
    every toy to rest (a bear on its side rolled 20 cm in the next 4 s,
    docs/results/icub-toys.md), and the runner's path looks when the trial ends."""

    def __init__(self):
        super().__init__()
        self._record = self.DeclareAbstractState(AbstractValue.Make(Maybe()))
        self.DeclareAbstractOutputPort("outcome", lambda: AbstractValue.Make(Maybe()), self._outcome,
                                       {self.abstract_state_ticket(self._record)})

    def record(self, context, trial: Trial) -> None:
        """The world event at a trial's end."""
        context.get_mutable_abstract_state(self._record).set_value(Maybe(trial))

    def _outcome(self, context, output) -> None:
        output.set_value(context.get_abstract_state(self._record).get_value())


def _observe(record) -> dict:
    """The learner's task values of the sensor's outcome."""
    return {"object": record.value}


def run_curious_toys(world: IcubToysWorld, trials: int) -> None:
    """The learner inside the Diagram for ``trials`` trials: at each event
    (every TRIAL_PERIOD s) the controller absorbs the last trial's view and
    chooses; just after it, the driver performs the decision as world events
    (the caregiver, the arm's motion, the grasp: :meth:`IcubToysWorld.perform`)
    and records the trial, with the view taken when it ended, in the sensor;
    the world then runs on until the next event.  A last event absorbs the
    last trial."""
    if world.controller is None:
        raise ValueError("run_curious_toys: the world was built without a learner")
    context = world.simulator.get_mutable_context()
    first = int(round(context.get_time() / TRIAL_PERIOD))
    for k in range(first, first + trials):
        world.simulator.AdvanceTo(k * TRIAL_PERIOD + AFTER_EVENT)
        controller_context = world.controller.GetMyContextFromRoot(context)
        decision = world.controller.GetOutputPort("decision").Eval(controller_context)
        trial = world.perform(decision.strategy, decision.goal, decision.theta)
        if context.get_time() > (k + 1) * TRIAL_PERIOD:
            raise RuntimeError(f"icub-toys: trial {k} ran past the learner's period ({context.get_time():.1f} s)")
        world.sensor.record(world.sensor.GetMyMutableContextFromRoot(context), trial)
    world.simulator.AdvanceTo((first + trials) * TRIAL_PERIOD + AFTER_EVENT)


AFTER_EVENT = 0.01
"""How long after each learner event the driver acts (Drake handles an event at t when it advances past t)."""
