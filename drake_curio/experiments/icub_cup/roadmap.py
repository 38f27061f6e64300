"""The Task-Relevant Roadmap (TRM) of the iCub-cup world, grown with Drake's
optimisation.

Seed 002 Sec. 6 ("Task-Relevant Roadmap"): the robot's initial abstracted
states are a 10 x 5 grid of right-hand positions on a plane parallel to the
table; each node is a pose of the upper body under the constraints

(a) the right hand at the node on that plane, its palm horizontal;
(b) the left hand inside a region that keeps it out of the way;
(c) the head pointed towards the table;

within the joint limits and without collision.  The source grew these
poses with a natural evolution strategy; here each node is one
InverseKinematics problem (a MathematicalProgram solved by SNOPT, which the
pip wheel provides; IPOPT where SNOPT is not available) over the 20 joints
of the torso, the neck and both arms (the legs held at home; the model has
no eye joints, so the eyes move with the head).  Smoothness between
neighbouring nodes: the nodes are solved outwards from the one nearest the
home pose, each warm-started from the solved neighbours' mean and with the
cost w ||q - q_neighbours||^2, so a move between adjacent nodes is a short
joint-space move.

The iCub asset keeps collision geometry on the forearms and hands only (the
links that touch objects, drake_curio.scenes.icub_assets).  For the roadmap,
spheres and capsules approximating the chest, the torso, the head and the
upper arms are added, so MinimumDistanceLowerBoundConstraint keeps the arms
off the body and off the table.

Grid indices: ``(i, j)`` with i = 0..9 across the table from the robot's
right to its left (S^Phi_x) and j = 0..4 away from the robot (S^Phi_y).
"""

from __future__ import annotations

import dataclasses as dc
import json
from pathlib import Path

import numpy as np

from drake_curio.atomic import write_atomic

DATA = Path(__file__).with_name("data") / "roadmap.json"
LEARNING_JOINTS = (
    "torso_pitch", "torso_roll", "torso_yaw", "neck_pitch", "neck_roll", "neck_yaw",
    "r_shoulder_pitch", "r_shoulder_roll", "r_shoulder_yaw", "r_elbow", "r_wrist_prosup", "r_wrist_pitch",
    "r_wrist_yaw", "l_shoulder_pitch", "l_shoulder_roll", "l_shoulder_yaw", "l_elbow", "l_wrist_prosup",
    "l_wrist_pitch", "l_wrist_yaw")
"""The 20 joints of the upper body the roadmap moves."""
PALM = (-0.06, 0.0, 0.02)
"""The palm centre in the r_hand frame (m): the middle of the hand's hull."""
PALM_NORMAL = (0.0, 1.0, 0.0)
"""The hand's thin axis in the r_hand frame: the palm faces along it."""


@dc.dataclass(frozen=True)
class RoadmapSpec:
    """Where the roadmap's nodes lie and how closely their constraints hold.
    Positions are in the world frame (m): the robot faces +x, the table top
    is at z = 0.50, the cup stands at (0.38, 0.05)."""

    columns: int = 10
    rows: int = 5
    y_range: tuple[float, float] = (-0.30, 0.15)
    """Across the table (robot's right to left), the columns."""
    x_range: tuple[float, float] = (0.22, 0.42)
    """Away from the robot, the rows."""
    height: float = 0.585
    """The hand plane: the palm centre 8.5 cm above the table, at the
    height of the cup's upper half, so the hand meets the cup."""
    position_tolerance: float = 0.005
    palm_tilt: float = np.radians(10.0)
    """Largest angle between the palm's normal and the vertical (pointing down)."""
    left_hand_box: tuple[tuple[float, float, float], tuple[float, float, float]] = ((-0.05, 0.22, 0.55), (0.20, 0.45, 0.85))
    """The region the left hand is kept in: beside the robot, off the table's middle."""
    gaze_target: tuple[float, float, float] = (0.32, -0.07, 0.50)
    """The table point the head looks at (the middle of the grid, on the table)."""
    gaze_cone: float = np.radians(20.0)
    """Largest angle between the head's view axis and the line to the gaze target."""
    minimum_distance: float = 0.01
    """Clearance between any two collision geometries (self and table), m."""
    smoothness: float = 1.0
    """Weight w of the cost w ||q - q_neighbours||^2."""

    def nodes(self) -> np.ndarray:
        """The node positions (columns, rows, 3)."""
        y = np.linspace(*self.y_range, self.columns)
        x = np.linspace(*self.x_range, self.rows)
        grid = np.zeros((self.columns, self.rows, 3))
        grid[..., 0] = x[None, :]
        grid[..., 1] = y[:, None]
        grid[..., 2] = self.height
        return grid


BODY_SHAPES = (
    # (body, kind, radius, world point a, world point b) at the home pose
    ("chest", "capsule", 0.065, (0.03, 0.0, 0.67), (0.07, 0.0, 0.79)),
    ("root_link", "sphere", 0.075, (0.0, 0.0, 0.62), None),
    ("head", "sphere", 0.065, (0.13, 0.0, 0.90), None),
    ("r_upper_arm", "capsule", 0.03, (0.088, -0.113, 0.749), (0.115, -0.114, 0.613)),
    ("l_upper_arm", "capsule", 0.03, (0.09, 0.16, 0.75), (0.076, 0.215, 0.648)),
)
"""Collision shapes added for the roadmap where the asset has none: the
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
class RoadmapWorld:
    """The plant the roadmap is solved on, with its diagram context."""

    diagram: object
    plant: object
    context: object
    """The plant's context inside the diagram's (collision queries need the SceneGraph)."""
    indices: np.ndarray
    """Position indices of :data:`LEARNING_JOINTS`."""
    home: np.ndarray
    """The full home position vector."""


def roadmap_world() -> RoadmapWorld:
    """The iCub and the table (no cup: the roadmap is the robot's own) with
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
    indices = np.array([plant.GetJointByName(name, robot).position_start() for name in LEARNING_JOINTS])
    return RoadmapWorld(diagram, plant, plant_context, indices, plant.GetPositions(plant_context).copy())


def _frames(world: RoadmapWorld):
    plant = world.plant
    return plant.GetFrameByName("r_hand"), plant.GetFrameByName("l_hand"), plant.GetFrameByName("head")


EYES_IN_HEAD = (0.0, 0.10, 0.065)
"""The point between the two eye cameras in the head frame (models/scenes/icub-cup.yaml)."""
VIEW_AXIS_IN_HEAD = (0.0, 0.0, 1.0)
"""The eye cameras' optical axis in the head frame."""


def violations(world: RoadmapWorld, spec: RoadmapSpec, q: np.ndarray, target) -> dict[str, float]:
    """How far the pose q (the 20 learning joints) is from each constraint
    of the node at ``target``, measured by forward kinematics and distance
    queries (0 where it holds; metres or radians)."""
    plant, context = world.plant, world.context
    full = world.home.copy()
    full[world.indices] = q
    plant.SetPositions(context, full)
    hand, left, head = _frames(world)
    X_WH = hand.CalcPoseInWorld(context)
    palm = X_WH @ np.asarray(PALM)
    normal = X_WH.rotation().matrix() @ np.asarray(PALM_NORMAL)
    tilt = float(np.arccos(np.clip(-normal[2], -1.0, 1.0)))
    p_left = left.CalcPoseInWorld(context).translation()
    lower, upper = map(np.asarray, spec.left_hand_box)
    X_WHead = head.CalcPoseInWorld(context)
    eyes = X_WHead @ np.asarray(EYES_IN_HEAD)
    view = X_WHead.rotation().matrix() @ np.asarray(VIEW_AXIS_IN_HEAD)
    to_target = np.asarray(spec.gaze_target) - eyes
    gaze = float(np.arccos(np.clip(view @ to_target / np.linalg.norm(to_target), -1.0, 1.0)))
    lo = np.array([plant.get_joint(plant.GetJointByName(n).index()).position_lower_limits()[0] for n in LEARNING_JOINTS])
    hi = np.array([plant.get_joint(plant.GetJointByName(n).index()).position_upper_limits()[0] for n in LEARNING_JOINTS])
    query = plant.get_geometry_query_input_port().Eval(context)
    pairs = query.ComputeSignedDistancePairwiseClosestPoints(spec.minimum_distance + 0.05)
    closest = min((pair.distance for pair in pairs), default=np.inf)
    return {
        "hand position": max(float(np.linalg.norm(palm - np.asarray(target))) - spec.position_tolerance, 0.0),
        "palm tilt": max(tilt - spec.palm_tilt, 0.0),
        "left hand region": float(np.linalg.norm(np.maximum(lower - p_left, 0) + np.maximum(p_left - upper, 0))),
        "gaze": max(gaze - spec.gaze_cone, 0.0),
        "joint limits": float(np.max(np.maximum(lo - q, 0) + np.maximum(q - hi, 0))),
        "clearance": max(spec.minimum_distance - closest, 0.0),
    }


def solve_node(world: RoadmapWorld, spec: RoadmapSpec, target, guess: np.ndarray, neighbours: np.ndarray | None):
    """One node's pose: InverseKinematics under (a)-(c), the joint limits
    and the clearance, with the smoothness cost towards ``neighbours`` (the
    mean of the solved neighbours' poses); returns (q, solver name, success)."""
    from pydrake.multibody.inverse_kinematics import InverseKinematics, MinimumDistanceLowerBoundConstraint
    from pydrake.solvers import IpoptSolver, SnoptSolver

    plant = world.plant
    hand, left, head = _frames(world)
    ik = InverseKinematics(plant, world.context, with_joint_limits=True)
    q = ik.q()
    prog = ik.get_mutable_prog()
    fixed = np.setdiff1d(np.arange(len(world.home)), world.indices)
    prog.AddBoundingBoxConstraint(world.home[fixed], world.home[fixed], q[fixed])
    tolerance = spec.position_tolerance / np.sqrt(3)
    ik.AddPositionConstraint(hand, PALM, plant.world_frame(), np.asarray(target) - tolerance,
                             np.asarray(target) + tolerance)
    ik.AddAngleBetweenVectorsConstraint(hand, PALM_NORMAL, plant.world_frame(), [0.0, 0.0, -1.0], 0.0, spec.palm_tilt)
    ik.AddPositionConstraint(left, [0.0, 0.0, 0.0], plant.world_frame(), *map(np.asarray, spec.left_hand_box))
    ik.AddGazeTargetConstraint(head, EYES_IN_HEAD, VIEW_AXIS_IN_HEAD, plant.world_frame(), spec.gaze_target,
                               spec.gaze_cone)
    prog.AddConstraint(MinimumDistanceLowerBoundConstraint(plant, spec.minimum_distance, world.context, None,
                                                           spec.minimum_distance + 0.05), q)
    reference = world.home.copy()
    reference[world.indices] = neighbours if neighbours is not None else guess
    weight = spec.smoothness if neighbours is not None else 0.01
    prog.AddQuadraticErrorCost(weight * np.eye(len(world.indices)), reference[world.indices], q[world.indices])
    start = world.home.copy()
    start[world.indices] = guess
    solver = SnoptSolver() if SnoptSolver().available() and SnoptSolver().enabled() else IpoptSolver()
    result = solver.Solve(prog, start, None)
    return result.GetSolution(q)[world.indices], solver.solver_id().name(), result.is_success()


TOLERANCE = 1e-6
RESTARTS = 8
"""Perturbed starts tried for a node after the warm start and home fail."""
"""A constraint counts as met when its violation is at most this (m or rad)."""


@dc.dataclass
class Roadmap:
    """The solved roadmap: ``poses`` (columns, rows, 20) over
    :data:`LEARNING_JOINTS`, the node ``positions`` (columns, rows, 3)."""

    spec: RoadmapSpec
    positions: np.ndarray
    poses: np.ndarray
    solver: str

    def neighbour(self, node: tuple[int, int], step: tuple[int, int]) -> tuple[int, int]:
        """The node one step away (clamped at the grid's edges)."""
        i = min(max(node[0] + step[0], 0), self.spec.columns - 1)
        j = min(max(node[1] + step[1], 0), self.spec.rows - 1)
        return i, j

    def to_json(self) -> dict:
        return {"schema": "drake-curio-roadmap/1", "spec": dc.asdict(self.spec), "joints": list(LEARNING_JOINTS),
                "solver": self.solver, "positions": self.positions.tolist(), "poses": self.poses.tolist()}

    @staticmethod
    def from_json(data: dict) -> "Roadmap":
        if data.get("schema") != "drake-curio-roadmap/1":
            raise ValueError(f"roadmap: schema {data.get('schema')!r}; expected drake-curio-roadmap/1")
        if data.get("joints") != list(LEARNING_JOINTS):
            raise ValueError("roadmap: its joints are not drake_curio's LEARNING_JOINTS")
        spec = RoadmapSpec(**{k: tuple(tuple(x) if isinstance(x, list) else x for x in v) if isinstance(v, list) else v
                              for k, v in data["spec"].items()})
        poses, positions = np.asarray(data["poses"], dtype=float), np.asarray(data["positions"], dtype=float)
        if poses.shape != (spec.columns, spec.rows, len(LEARNING_JOINTS)) or positions.shape != (spec.columns, spec.rows, 3):
            raise ValueError(f"roadmap: poses {poses.shape} and positions {positions.shape} do not fit a "
                             f"{spec.columns} x {spec.rows} grid")
        return Roadmap(spec, positions, poses, data["solver"])


def solve_order(spec: RoadmapSpec, start: tuple[int, int]) -> list[tuple[int, int]]:
    """Breadth-first over the grid from ``start`` (4-neighbours, fixed order)."""
    order, seen, frontier = [], {start}, [start]
    while frontier:
        node = frontier.pop(0)
        order.append(node)
        for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            nxt = (node[0] + di, node[1] + dj)
            if 0 <= nxt[0] < spec.columns and 0 <= nxt[1] < spec.rows and nxt not in seen:
                seen.add(nxt)
                frontier.append(nxt)
    return order


def build_roadmap(spec: RoadmapSpec = RoadmapSpec(), world: RoadmapWorld | None = None, log=None) -> Roadmap:
    """Solve every node (module docstring); a node whose solve fails or
    whose pose violates a constraint (checked by :func:`violations`) raises."""
    world = world or roadmap_world()
    positions = spec.nodes()
    home_palm = _palm_at(world, world.home[world.indices])
    start = min(np.ndindex(spec.columns, spec.rows), key=lambda n: np.linalg.norm(positions[n] - home_palm))
    poses = np.full((spec.columns, spec.rows, len(LEARNING_JOINTS)), np.nan)
    solver = ""
    for node in solve_order(spec, start):
        solved = [poses[n] for n in _adjacent(spec, node) if not np.isnan(poses[n][0])]
        guess = np.mean(solved, axis=0) if solved else world.home[world.indices]
        reference = guess if solved else None
        q, solver, success = solve_node(world, spec, positions[node], guess, reference)
        # SNOPT is local: from a bad basin, restart from home and then from
        # seeded perturbations of the guess (the same ones at every build).
        rng = np.random.default_rng(node[0] * spec.rows + node[1])
        starts = [world.home[world.indices]] + [guess + rng.normal(0.0, 0.2, guess.size) for _ in range(RESTARTS)]
        for start_pose in starts:
            if success:
                break
            q, solver, success = solve_node(world, spec, positions[node], start_pose, reference)
        broken = {k: v for k, v in violations(world, spec, q, positions[node]).items() if v > TOLERANCE}
        if not success or broken:
            raise RuntimeError(f"roadmap node {node} at {positions[node].round(3).tolist()}: {solver} "
                               f"{'failed' if not success else 'returned a pose that violates'} {broken or ''}")
        poses[node] = q
        if log:
            log(f"node {node}: solved by {solver}")
    return Roadmap(spec, positions, poses, solver)


def _adjacent(spec: RoadmapSpec, node):
    i, j = node
    return [(a, b) for a, b in ((i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)) if 0 <= a < spec.columns and 0 <= b < spec.rows]


def palm_in_world(plant, plant_context) -> np.ndarray:
    """The palm centre (PALM on the right hand) in the world, at the plant context's pose."""
    return plant.GetFrameByName("r_hand").CalcPoseInWorld(plant_context) @ np.asarray(PALM)


def _palm_at(world: RoadmapWorld, q: np.ndarray) -> np.ndarray:
    full = world.home.copy()
    full[world.indices] = q
    world.plant.SetPositions(world.context, full)
    return palm_in_world(world.plant, world.context)


def save_roadmap(roadmap: Roadmap, path: Path = DATA) -> None:
    write_atomic(Path(path), json.dumps(roadmap.to_json(), indent=1) + "\n")


def load_roadmap(path: Path = DATA) -> Roadmap:
    return Roadmap.from_json(json.loads(Path(path).read_text()))
