"""Seed 000 Sec. V-B's two autonomous strategies as arm motions of the
simulated iCub: "push the object" and "take the object, lift it, and let it
fall on the table".

A motion is planned when the strategy starts, from the toy's pose then, as
a few palm positions (*waypoints*), each one an InverseKinematics problem
over :data:`ARM_JOINTS` (palm horizontal within ``PALM_TILT``, warm-started
from the previous waypoint's joints, with the cost ||q - q_previous||^2 so
that consecutive poses stay close), joined in joint space by a cubic
Hermite spline with zero velocity at each waypoint
(``PiecewisePolynomial.CubicHermite``).  The robot starts and ends in its
looking pose (:data:`~.views.LOOKING`), and passes ``HOVER`` above the
table on its way to and from the toy; where the joint-space line between
the looking pose and that first or last waypoint would cross the toys'
ground lower than ``PASS_OVER``, waypoints are put in above it
(:meth:`ArmPlanner.detour`).  The policy theta of both is
(x, y, s): a point of the table, the ``target``, and a share s in [0, 1]:

push            the hand comes down behind the toy (on the line from the
                target through the toy, ``BEHIND`` beyond the toy's reach
                radius, the line shifted sideways by (2 s - 1) ``OFFSET``
                of that radius, so that an off-centre push turns the toy),
                moves low through the toy's place to the point the toy's
                reach radius short of the target, and rises; the toy
                slides, turns or rolls by contact with the hand's
                collision hull;
take-lift-drop  the hand comes down over the toy, the toy is held, the hand
                lifts it by ``LIFT`` (s = 0) to ``LIFT[1]`` (s = 1), moves
                over the target, the toy is let go and falls onto the
                table.

The grasp: icub-models has no fingers.  The held toy is attached by a
Drake ball constraint (MultibodyPlant.AddBallConstraint, one per toy,
inactive by default) between a point on the palm's normal at the toy's
reach radius below the palm and the toy's centre of mass: the toy hangs
from its centre, so it keeps the orientation it had on the table (no
torque of gravity about the pivot).  It is switched on only when the
closing hand is where the grasp needs it (the constraint's two points
within ``GRASP_TOLERANCE``); otherwise the hand closes on nothing and the
toy stays.  During take-lift-drop contact between the hand and the toy is
filtered out (the hull stands for fingers that would open around it).

A waypoint the arm cannot reach (its IK fails) ends the plan before it
starts: the robot does not move, and the scene stays as it was.
"""

from __future__ import annotations

import dataclasses as dc

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import BasicVector, LeafSystem

from drake_curio.experiments.icub_toys.views import AREA
from drake_curio.scenes.icub_body import PALM, PALM_NORMAL
from drake_curio.systems.maybe import Maybe

ARM_JOINTS = ("torso_pitch", "torso_yaw", "r_shoulder_pitch", "r_shoulder_roll", "r_shoulder_yaw", "r_elbow",
              "r_wrist_prosup", "r_wrist_pitch", "r_wrist_yaw")
"""The joints the two motions move besides the looking pose's (the legs, the neck and the rest welded)."""
PALM_TILT = np.radians(30.0)
"""Largest angle between the palm's normal and the downward vertical at a waypoint."""
POSITION_TOLERANCE = 0.004
PUSH_HEIGHT = 0.06
"""The palm centre's height above the table while pushing (m)."""
APPROACH = 0.10
"""Height (m) above a low waypoint from which the hand comes down and to which it rises."""
HOVER = 0.20
"""Height (m) above the table of the first and last waypoints, over the first and last low ones: the
arm's moves from and to the looking pose pass above the toys."""
BEHIND = 0.05
"""Where a push starts: this far (m) beyond the toy's reach radius, behind the toy."""
LIFT = (0.08, 0.20)
"""How high (m) take-lift-drop lifts the held toy, at s = 0 and s = 1."""
OFFSET = 0.8
"""The largest sideways shift of a push's line, as a share of the toy's reach radius."""
GRASP_TOLERANCE = 0.025
"""A grasp holds when the palm's hold point lies within this (m) of the toy's centre of mass."""
SPEED = 0.25
"""The palm's mean speed (m/s) between two waypoints; each segment takes at least ``MIN_SEGMENT``."""
MIN_SEGMENT = 0.4
RETURN = 1.0
"""Seconds to move between the looking pose and the first or last waypoint."""
TABLE_HEIGHT = 0.5
"""The table top's height (m; models/directives/icub_toys.dmd.yaml)."""
PASS_OVER = 0.18
"""The lowest height (m) above the table at which the palm centre may cross the toys' ground (the
manipulation area widened by ``NEAR``) on the moves from and to the looking pose: a joint-space line
that dips lower (it did, to 11 cm, and struck the 16 cm bear) gets a waypoint ``HOVER`` above the
table halfway between its ends, up to ``DETOURS`` times."""
NEAR = 0.10
DETOURS = 2
LEG_SAMPLES = 24
"""Points along a leg at which the palm's height is checked."""


@dc.dataclass(frozen=True)
class Motion:
    """A planned motion: ``trajectory`` (the controlled joints over absolute
    time, a PiecewisePolynomial), and for take-lift-drop the times the hand
    closes and opens (``grip``)."""

    strategy: str
    toy: str
    trajectory: object
    grip: tuple[float, float] | None = None

    @property
    def end(self) -> float:
        return self.trajectory.end_time()


def reach_radius(plant, inspector, toy: str) -> float:
    """The largest distance from the toy's centre of mass to a point of its
    collision geometry (spheres, boxes and convex polyhedra: the toys' shapes)."""
    from pydrake.geometry import Box, Convex, Sphere

    body = plant.GetBodyByName(toy)
    com = body.default_com()
    radius = 0.0
    for geometry in plant.GetCollisionGeometriesForBody(body):
        shape, X_BG = inspector.GetShape(geometry), inspector.GetPoseInFrame(geometry)
        centre = np.linalg.norm(X_BG.translation() - com)
        if isinstance(shape, Sphere):
            radius = max(radius, centre + shape.radius())
        elif isinstance(shape, Box):
            radius = max(radius, centre + 0.5 * np.linalg.norm(shape.size()))
        elif isinstance(shape, Convex):
            hull = shape.GetConvexHull()
            corners = np.array([X_BG @ hull.vertex(i) for i in range(hull.num_vertices())])
            radius = max(radius, float(np.linalg.norm(corners - com, axis=1).max()))
        else:
            raise ValueError(f"reach_radius: {toy} has a {type(shape).__name__}; only spheres, boxes and convex "
                             "polyhedra are measured")
    return float(radius)


def hold_point(radius: float) -> np.ndarray:
    """The hand-frame point a toy of reach radius ``radius`` is held by: on
    the palm's normal, ``radius`` + 1 cm from the palm centre."""
    return np.asarray(PALM) + (radius + 0.01) * np.asarray(PALM_NORMAL)


class ArmPlanner:
    """Plans :class:`Motion` s: IK per waypoint (module docstring) on a plant
    of the robot and the table alone (:func:`~drake_curio.scenes.icub_body.upper_body_world`:
    the same iCub at the same place; InverseKinematics would otherwise
    take the world plant's grasp constraints and its toys' quaternions as
    constraints).  ``posture``: every joint's position (the scene's home
    and the looking pose) but the controlled ones, which each plan starts
    from as they are."""

    def __init__(self, controlled_joints: list[str], posture: dict[str, float], radii: dict[str, float]):
        from drake_curio.scenes.icub_body import upper_body_world

        world = upper_body_world()
        self.plant, self.context, self.radii = world.plant, world.context, radii
        plant = self.plant
        self.rest = world.home.copy()
        for name, value in posture.items():
            if plant.HasJointNamed(name):
                self.rest[plant.GetJointByName(name).position_start()] = value
        # within the limits (the scene's home has l_shoulder_yaw 2e-4 rad beyond its own)
        self.rest = np.clip(self.rest, plant.GetPositionLowerLimits(), plant.GetPositionUpperLimits())
        self.arm = np.array([plant.GetJointByName(j).position_start() for j in ARM_JOINTS])
        self.controlled = np.array([plant.GetJointByName(j).position_start() for j in controlled_joints])
        self.hand = plant.GetFrameByName("r_hand")

    def solve(self, q_start: np.ndarray, palm, point=PALM) -> np.ndarray | None:
        """The positions with the hand's ``point`` (hand frame; the palm
        centre by default) at ``palm`` (world), only the arm joints free,
        closest to ``q_start``; None when IK fails."""
        from pydrake.multibody.inverse_kinematics import InverseKinematics
        from pydrake.solvers import Solve

        plant = self.plant
        ik = InverseKinematics(plant, self.context, with_joint_limits=True)
        q = ik.q()
        prog = ik.get_mutable_prog()
        fixed = np.setdiff1d(np.arange(plant.num_positions()), self.arm)
        prog.AddBoundingBoxConstraint(q_start[fixed], q_start[fixed], q[fixed])
        target = np.asarray(palm, dtype=float)
        half = POSITION_TOLERANCE / np.sqrt(3)
        ik.AddPositionConstraint(self.hand, point, plant.world_frame(), target - half, target + half)
        ik.AddAngleBetweenVectorsConstraint(self.hand, PALM_NORMAL, plant.world_frame(), [0.0, 0.0, -1.0], 0.0,
                                            PALM_TILT)
        prog.AddQuadraticErrorCost(np.eye(len(self.arm)), q_start[self.arm], q[self.arm])
        result = Solve(prog, q_start)
        return result.GetSolution(q) if result.is_success() else None

    def _motion(self, strategy, toy, q_now: np.ndarray, t0: float, palms: list, grip_at: tuple[int, int] | None,
                point=PALM):
        """The motion from ``q_now`` (the controlled joints) through ``palms``
        and back (the hand's ``point`` at each); the grip closes on arriving
        at waypoint ``grip_at[0]`` and opens on arriving at ``grip_at[1]``.
        None when a waypoint is out of reach."""
        from pydrake.trajectories import PiecewisePolynomial

        q = self.rest.copy()
        q[self.controlled] = np.clip(q_now, self.plant.GetPositionLowerLimits()[self.controlled],
                                     self.plant.GetPositionUpperLimits()[self.controlled])
        poses = [np.asarray(q_now, dtype=float)]
        for palm in palms:
            q = self.solve(q, palm, point)
            if q is None:
                return None
            poses.append(q[self.controlled])
        out, back = self.detour(poses[0], poses[1]), self.detour(poses[-1], poses[0])
        if out is None or back is None:
            return None
        poses = [poses[0], *out, *poses[1:], *back, poses[0]]
        times = [t0 + k * RETURN / (len(out) + 1) for k in range(len(out) + 2)]
        for a, b in zip(palms[:-1], palms[1:]):
            times.append(times[-1] + max(MIN_SEGMENT, np.linalg.norm(np.subtract(b, a)) / SPEED))
        times += [times[-1] + k * RETURN / (len(back) + 1) for k in range(1, len(back) + 2)]
        knots = np.array(poses).T
        trajectory = PiecewisePolynomial.CubicHermite(times, knots, np.zeros_like(knots))
        first = 1 + len(out)
        grip = None if grip_at is None else (times[first + grip_at[0]], times[first + grip_at[1]])
        return Motion(strategy, toy, trajectory, grip)

    def _full(self, q_controlled: np.ndarray) -> np.ndarray:
        """Every joint's position: the controlled ones at ``q_controlled``, the rest at the posture."""
        q = self.rest.copy()
        q[self.controlled] = q_controlled
        return q

    def palm(self, q_controlled: np.ndarray) -> np.ndarray:
        """The palm centre (world) with the controlled joints at ``q_controlled``, the rest at the posture."""
        self.plant.SetPositions(self.context, self._full(q_controlled))
        return self.plant.CalcPointsPositions(self.context, self.hand, np.reshape(PALM, (3, 1)),
                                              self.plant.world_frame())[:, 0]

    def lowest_pass(self, q_a: np.ndarray, q_b: np.ndarray) -> float:
        """The palm centre's lowest height above the table over the toys' ground (``PASS_OVER``) along
        the leg from ``q_a`` to ``q_b``; infinity if it does not cross it.  Between two knots of zero
        velocity the cubic Hermite spline runs along the joint-space line, so the line is the path."""
        (x0, x1), (y0, y1) = AREA
        lowest = np.inf
        for s in np.linspace(0.0, 1.0, LEG_SAMPLES):
            x, y, z = self.palm(q_a + s * (q_b - q_a))
            if x0 - NEAR <= x <= x1 + NEAR and y0 - NEAR <= y <= y1 + NEAR:
                lowest = min(lowest, z - TABLE_HEIGHT)
        return lowest

    def detour(self, q_a: np.ndarray, q_b: np.ndarray, depth: int | None = None) -> list[np.ndarray] | None:
        """The controlled joints' waypoints to put between ``q_a`` and ``q_b`` so that no leg passes
        lower than ``PASS_OVER`` over the toys' ground: none if the line clears it, else the pose with the
        palm ``HOVER`` above the table halfway between the ends' palms, and the detours of the two
        halves (``depth`` more times, ``DETOURS`` at first); None when such a pose is out of reach."""
        depth = DETOURS if depth is None else depth
        if depth == 0 or self.lowest_pass(q_a, q_b) >= PASS_OVER:
            return []
        q = self.solve(self._full(q_a), _hover((self.palm(q_a) + self.palm(q_b)) / 2))
        if q is None:
            return None
        q_m = q[self.controlled]
        before, after = self.detour(q_a, q_m, depth - 1), self.detour(q_m, q_b, depth - 1)
        if before is None or after is None:
            return None
        return [*before, q_m, *after]

    def push(self, toy: str, centre, target, share: float, q_now: np.ndarray, t0: float) -> Motion | None:
        """Push (module docstring): ``centre`` the toy's centre of mass, ``target`` (x, y), ``share`` s."""
        centre, target = np.asarray(centre, dtype=float), np.asarray(target, dtype=float)
        radius = self.radii[toy]
        direction = target - centre[:2]
        length = np.linalg.norm(direction)
        direction = direction / length if length > 1e-6 else np.array([1.0, 0.0])
        side = (2 * share - 1) * OFFSET * radius * np.array([-direction[1], direction[0]])
        z = TABLE_HEIGHT + PUSH_HEIGHT
        start = centre[:2] - (radius + BEHIND) * direction + side
        end = target - radius * direction + side
        if (end - start) @ direction <= 0:  # the target lies behind the hand's start: push through the toy's place
            end = centre[:2] + radius * direction + side
        low = [np.r_[start + s * (end - start), z] for s in np.linspace(0.0, 1.0, 4)]
        palms = [_hover(low[0]), low[0] + [0, 0, APPROACH], *low, low[-1] + [0, 0, APPROACH], _hover(low[-1])]
        return self._motion("push", toy, q_now, t0, palms, None)

    def take_lift_drop(self, toy: str, centre, target, share: float, q_now: np.ndarray, t0: float) -> Motion | None:
        """Take, lift, drop (module docstring): the waypoints place the hold
        point (:func:`hold_point`), which the toy's centre follows once held."""
        centre, target = np.asarray(centre, dtype=float), np.asarray(target, dtype=float)
        lifted = centre + [0.0, 0.0, LIFT[0] + share * (LIFT[1] - LIFT[0])]
        points = [_hover(centre), centre + [0, 0, APPROACH], centre, lifted, np.r_[target, lifted[2]],
                  _hover(np.r_[target, lifted[2]])]
        return self._motion("take-lift-drop", toy, q_now, t0, points, (2, 4), hold_point(self.radii[toy]))


def _hover(point) -> np.ndarray:
    return np.r_[point[:2], TABLE_HEIGHT + HOVER]


class ArmController(LeafSystem):
    """Output ``desired_state`` ([q, v] of the controlled joints): the
    current :class:`Motion`'s trajectory (held at its end), ``home`` at rest
    before any; output ``grip`` (1 between the motion's grip times).  The
    motion is abstract state (a :class:`~drake_curio.systems.maybe.Maybe`), set by the driver between two ``AdvanceTo``
    calls (:meth:`start`, a world event: :mod:`drake_curio.systems.world_events`)."""

    def __init__(self, size: int, home: np.ndarray):
        super().__init__()
        self._home = np.asarray(home, dtype=float).copy()
        if self._home.shape != (size,):
            raise ValueError(f"ArmController: home has shape {self._home.shape}, expected ({size},)")
        self._motion = self.DeclareAbstractState(AbstractValue.Make(Maybe()))
        self.DeclareVectorOutputPort("desired_state", BasicVector(2 * size), self._desired,
                                     {self.abstract_state_ticket(self._motion), self.time_ticket()})
        self.DeclareVectorOutputPort("grip", BasicVector(1), self._grip,
                                     {self.abstract_state_ticket(self._motion), self.time_ticket()})

    def motion(self, context) -> Motion | None:
        return context.get_abstract_state(self._motion).get_value().value

    def start(self, context, motion: Motion | None) -> None:
        """The world event that gives the arm its next motion (None: rest at home)."""
        context.get_mutable_abstract_state(self._motion).set_value(Maybe(motion))

    def _desired(self, context, output) -> None:
        motion = self.motion(context)
        if motion is None:
            output.SetFromVector(np.r_[self._home, np.zeros_like(self._home)])
            return
        t = min(max(context.get_time(), motion.trajectory.start_time()), motion.end)
        q = motion.trajectory.value(t).ravel()
        v = motion.trajectory.EvalDerivative(t, 1).ravel() if t < motion.end else np.zeros_like(q)
        output.SetFromVector(np.r_[q, v])

    def _grip(self, context, output) -> None:
        motion = self.motion(context)
        held = motion is not None and motion.grip is not None and motion.grip[0] <= context.get_time() < motion.grip[1]
        output.SetFromVector([float(held)])
