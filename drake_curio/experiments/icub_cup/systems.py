"""The iCub-cup world's own systems (seed 002 Sec. 6).

:class:`RoadmapController`
    the six actions North, East, South, West, Hand-close, Hand-open turned
    into joint targets on the roadmap grid: every ``period`` s it reads the
    action, moves one node (or closes / opens the hand) and drives the
    joints from the node's pose to the next one's along a minimum-jerk
    profile over the period.  North is away from the robot (j + 1), South
    towards it, East is the robot's right (i - 1), West its left (i + 1); a
    move off the grid leaves the hand where it is.
:class:`Experimenter`
    watches the cup; some seedable random time after it has toppled or
    fallen, and once the hand is away from the cup's place, it asks for the
    cup to be put back upright at its place (its ``restore`` output; the
    world event :func:`~.world.experimenter_event` does it, seed 002 Sec. 6:
    "the experimenter replaced the cup only when the icub's hand has moved
    away").
:class:`EyeObservation`
    both eye cameras' colour images as one grayscale vector: each image
    averaged over ``block`` x ``block`` pixel blocks (the source used 75 x
    100 per eye), the two concatenated, values in [0, 1].
"""

from __future__ import annotations

import numpy as np
from pydrake.common.value import Value
from pydrake.math import RigidTransform
from pydrake.systems.framework import BasicVector, LeafSystem
from pydrake.systems.sensors import ImageRgba8U

ACTIONS = ("North", "East", "South", "West", "Hand-close", "Hand-open")
"""The six actions of seed 002 Sec. 7: moves on the roadmap's grid and the hand's."""
STEPS = {"North": (0, 1), "East": (-1, 0), "South": (0, -1), "West": (1, 0)}


def minimum_jerk(s: float) -> tuple[float, float]:
    """Position and derivative of 10 s^3 - 15 s^4 + 6 s^5 on [0, 1]."""
    s = min(max(s, 0.0), 1.0)
    return 10 * s**3 - 15 * s**4 + 6 * s**5, 30 * s**2 - 60 * s**3 + 30 * s**4


class RoadmapController(LeafSystem):
    """Ports: input ``action`` (the index of one of :data:`ACTIONS`); outputs
    ``desired_state`` ([q, v] of the controlled joints), ``node`` (i, j),
    ``abstracted_state`` (i * rows + j) and ``hand_closed`` (0 or 1).

    ``poses`` (columns, rows, J) are the roadmap's poses in the order of
    the controlled joints; the first period moves from ``home`` (J,) to
    ``start``."""

    def __init__(self, poses: np.ndarray, home: np.ndarray, start: tuple[int, int], period: float):
        super().__init__()
        if not period > 0:
            raise ValueError(f"RoadmapController: period={period}; must be > 0")
        self.poses, self.period = np.asarray(poses, dtype=float), period
        self.columns, self.rows, joints = self.poses.shape
        if np.asarray(home).shape != (joints,):
            raise ValueError(f"RoadmapController: home has shape {np.shape(home)}; expected ({joints},)")
        self._action = self.DeclareVectorInputPort("action", 1)
        # [i, j, hand closed, move start time, q_from (J), q_to (J)]
        initial = np.r_[start, 0.0, 0.0, home, self.poses[start]]
        self._state = self.DeclareDiscreteState(initial)
        self._joints = joints
        self.DeclareVectorOutputPort("desired_state", 2 * joints, self._calc_desired)
        state_only = {self.xd_ticket()}
        self.DeclareVectorOutputPort("node", 2, self._calc_node, prerequisites_of_calc=state_only)
        self.DeclareVectorOutputPort("abstracted_state", 1, self._calc_index, prerequisites_of_calc=state_only)
        self.DeclareVectorOutputPort("hand_closed", 1, self._calc_hand, prerequisites_of_calc=state_only)
        self.DeclarePeriodicDiscreteUpdateEvent(period, period, self._act)

    def _act(self, context, discrete_state) -> None:
        x = context.get_discrete_state_vector().value().copy()
        action = float(self._action.Eval(context)[0])
        if not (action == int(action) and 0 <= action < len(ACTIONS)):
            raise ValueError(f"RoadmapController: action={action}; must be an integer in 0..{len(ACTIONS) - 1} "
                             f"({', '.join(ACTIONS)})")
        name = ACTIONS[int(action)]
        i, j = int(x[0]), int(x[1])
        if name in STEPS:
            di, dj = STEPS[name]
            i, j = min(max(i + di, 0), self.columns - 1), min(max(j + dj, 0), self.rows - 1)
        else:
            x[2] = 1.0 if name == "Hand-close" else 0.0
        J = self._joints
        x[4:4 + J] = x[4 + J:]  # the move that ended is where the next one starts
        x[4 + J:] = self.poses[i, j]
        x[0], x[1], x[3] = i, j, context.get_time()
        discrete_state.set_value(x)

    def _calc_desired(self, context, output: BasicVector) -> None:
        x = context.get_discrete_state_vector().value()
        J = self._joints
        q_from, q_to = x[4:4 + J], x[4 + J:]
        s, ds = minimum_jerk((context.get_time() - x[3]) / self.period)
        output.SetFromVector(np.r_[q_from + s * (q_to - q_from), ds / self.period * (q_to - q_from)])

    def _calc_node(self, context, output) -> None:
        output.SetFromVector(context.get_discrete_state_vector().value()[:2])

    def _calc_index(self, context, output) -> None:
        x = context.get_discrete_state_vector().value()
        output.SetFromVector([x[0] * self.rows + x[1]])

    def _calc_hand(self, context, output) -> None:
        output.SetFromVector([context.get_discrete_state_vector().value()[2]])


TOPPLED = float(np.radians(45.0))
"""The tilt (rad) past which the cup counts as toppled: for the
experimenter, the world's counts and every measure of a run."""


def tilt(X_WC: RigidTransform) -> float:
    """Angle (rad) between the cup's axis and the vertical."""
    return float(np.arccos(np.clip(X_WC.rotation().matrix()[2, 2], -1.0, 1.0)))


class Experimenter(LeafSystem):
    """Ports: input ``body_poses`` (the plant's); output ``restore`` (1 when
    the cup should be put back now).  State: [toppled at (s, -1 if not),
    restore at (s), restorations so far].  The cup counts as toppled when
    it tilts more than ``topple_tilt`` or has left its place by more than
    ``displaced`` m; the delay is uniform in ``delay`` s, drawn from
    default_rng((seed, restorations)) so that a run's delays repeat."""

    def __init__(self, cup_body: int, hand_body: int, place, seed: int = 0, delay=(2.0, 6.0),
                 topple_tilt: float = TOPPLED, displaced: float = 0.10, hand_clearance: float = 0.12,
                 period: float = 0.1):
        super().__init__()
        if not 0 <= delay[0] <= delay[1]:
            raise ValueError(f"Experimenter: delay={delay}; need 0 <= low <= high")
        self._cup, self._hand, self.place = cup_body, hand_body, np.asarray(place, dtype=float)
        self.seed, self.delay, self.topple_tilt, self.displaced = seed, tuple(delay), topple_tilt, displaced
        self.hand_clearance = hand_clearance
        self._poses = self.DeclareAbstractInputPort("body_poses", Value([RigidTransform()]))
        self._state = self.DeclareDiscreteState(np.array([-1.0, -1.0, 0.0]))
        self.DeclareVectorOutputPort("restore", 1, self._calc_restore)
        self.DeclarePeriodicDiscreteUpdateEvent(period, 0.0, self._watch)

    def cup_down(self, X_WC: RigidTransform) -> bool:
        away = np.linalg.norm(X_WC.translation()[:2] - self.place[:2])
        return tilt(X_WC) > self.topple_tilt or away > self.displaced or X_WC.translation()[2] < self.place[2] - 0.05

    def _watch(self, context, discrete_state) -> None:
        toppled_at, restore_at, count = context.get_discrete_state_vector().value()
        poses = self._poses.Eval(context)
        if toppled_at < 0 and self.cup_down(poses[self._cup]):
            rng = np.random.default_rng((self.seed, int(count)))
            toppled_at = context.get_time()
            restore_at = toppled_at + rng.uniform(*self.delay)
        discrete_state.set_value([toppled_at, restore_at, count])

    def _calc_restore(self, context, output) -> None:
        toppled_at, restore_at, _ = context.get_discrete_state_vector().value()
        hand = self._poses.Eval(context)[self._hand].translation()
        clear = np.linalg.norm(hand[:2] - self.place[:2]) > self.hand_clearance
        output.SetFromVector([1.0 if toppled_at >= 0 and context.get_time() >= restore_at and clear else 0.0])

    def restored(self, context) -> None:
        """Called by the world event once the cup is back: count it, watch again."""
        state = context.get_mutable_discrete_state(self._state)
        count = state.get_value()[2]
        state.set_value([-1.0, -1.0, count + 1])

    def restorations(self, context) -> int:
        return int(context.get_discrete_state(self._state).get_value()[2])


class EyeObservation(LeafSystem):
    """Ports: inputs ``left_image``, ``right_image`` (ImageRgba8U of height
    H, width W); output ``observation`` (2 (H / block) (W / block))."""

    def __init__(self, height: int, width: int, block: int = 1):
        super().__init__()
        if block < 1 or height % block or width % block:
            raise ValueError(f"EyeObservation: block={block} must divide the image size {height} x {width}")
        self.block, self.shape = block, (height // block, width // block)
        self._eyes = [self.DeclareAbstractInputPort(f"{side}_image", Value(ImageRgba8U(width, height)))
                      for side in ("left", "right")]
        self.DeclareVectorOutputPort("observation", 2 * self.shape[0] * self.shape[1], self._calc)

    def grayscale(self, image: ImageRgba8U) -> np.ndarray:
        """Luma (ITU-R 601) of the image averaged over blocks, in [0, 1]."""
        rgb = np.asarray(image.data, dtype=float)[..., :3] / 255.0
        gray = rgb @ np.array([0.299, 0.587, 0.114])
        b = self.block
        return gray.reshape(self.shape[0], b, self.shape[1], b).mean(axis=(1, 3))

    def _calc(self, context, output) -> None:
        output.SetFromVector(np.concatenate([self.grayscale(port.Eval(context)).ravel() for port in self._eyes]))
