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

The plant is the iCub's upper body at the table with collision shapes added
on its trunk and upper arms (:mod:`drake_curio.scenes.icub_body`), so
MinimumDistanceLowerBoundConstraint keeps the arms off the body and off the
table.

Grid indices: ``(i, j)`` with i = 0..9 across the table from the robot's
right to its left (S^Phi_x) and j = 0..4 away from the robot (S^Phi_y).
"""

from __future__ import annotations

import dataclasses as dc
import json
from pathlib import Path

import numpy as np

from drake_curio.atomic import write_atomic
from drake_curio.scenes.icub_body import (PALM, PALM_NORMAL, UPPER_BODY_JOINTS, UpperBodyWorld, palm_in_world,
                                          upper_body_world)

DATA = Path(__file__).with_name("data") / "roadmap.json"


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


def _frames(world: UpperBodyWorld):
    plant = world.plant
    return plant.GetFrameByName("r_hand"), plant.GetFrameByName("l_hand"), plant.GetFrameByName("head")


EYES_IN_HEAD = (0.0, 0.10, 0.065)
"""The point between the two eye cameras in the head frame (models/scenes/icub-cup.yaml)."""
VIEW_AXIS_IN_HEAD = (0.0, 0.0, 1.0)
"""The eye cameras' optical axis in the head frame."""


def violations(world: UpperBodyWorld, spec: RoadmapSpec, q: np.ndarray, target) -> dict[str, float]:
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
    lo = np.array([plant.get_joint(plant.GetJointByName(n).index()).position_lower_limits()[0] for n in UPPER_BODY_JOINTS])
    hi = np.array([plant.get_joint(plant.GetJointByName(n).index()).position_upper_limits()[0] for n in UPPER_BODY_JOINTS])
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


def solve_node(world: UpperBodyWorld, spec: RoadmapSpec, target, guess: np.ndarray, neighbours: np.ndarray | None):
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
    :data:`~drake_curio.scenes.icub_body.UPPER_BODY_JOINTS`, the node ``positions`` (columns, rows, 3)."""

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
        return {"schema": "drake-curio-roadmap/1", "spec": dc.asdict(self.spec), "joints": list(UPPER_BODY_JOINTS),
                "solver": self.solver, "positions": self.positions.tolist(), "poses": self.poses.tolist()}

    @staticmethod
    def from_json(data: dict) -> "Roadmap":
        if data.get("schema") != "drake-curio-roadmap/1":
            raise ValueError(f"roadmap: schema {data.get('schema')!r}; expected drake-curio-roadmap/1")
        if data.get("joints") != list(UPPER_BODY_JOINTS):
            raise ValueError("roadmap: its joints are not drake_curio's UPPER_BODY_JOINTS")
        spec = RoadmapSpec(**{k: tuple(tuple(x) if isinstance(x, list) else x for x in v) if isinstance(v, list) else v
                              for k, v in data["spec"].items()})
        poses, positions = np.asarray(data["poses"], dtype=float), np.asarray(data["positions"], dtype=float)
        if poses.shape != (spec.columns, spec.rows, len(UPPER_BODY_JOINTS)) or positions.shape != (spec.columns, spec.rows, 3):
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


def build_roadmap(spec: RoadmapSpec = RoadmapSpec(), world: UpperBodyWorld | None = None, log=None) -> Roadmap:
    """Solve every node (module docstring); a node whose solve fails or
    whose pose violates a constraint (checked by :func:`violations`) raises."""
    world = world or upper_body_world()
    positions = spec.nodes()
    home_palm = _palm_at(world, world.home[world.indices])
    start = min(np.ndindex(spec.columns, spec.rows), key=lambda n: np.linalg.norm(positions[n] - home_palm))
    poses = np.full((spec.columns, spec.rows, len(UPPER_BODY_JOINTS)), np.nan)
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


def _palm_at(world: UpperBodyWorld, q: np.ndarray) -> np.ndarray:
    full = world.home.copy()
    full[world.indices] = q
    world.plant.SetPositions(world.context, full)
    return palm_in_world(world.plant, world.context)


def save_roadmap(roadmap: Roadmap, path: Path = DATA) -> None:
    write_atomic(Path(path), json.dumps(roadmap.to_json(), indent=1) + "\n")


def load_roadmap(path: Path = DATA) -> Roadmap:
    return Roadmap.from_json(json.loads(Path(path).read_text()))
