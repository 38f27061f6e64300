"""The playroom's rules, shared by the Drake world and the kinematic one
(seed 004 Sec. 4.2): the room, the robot's moves, the distance sensor and
the living toy.

* The room: "a finite, walled room", the source environment's size 2: x
  and y in [0, 2] m.  The robot is a disc of radius 0.1 m, so its centre
  stays in [0.1, 1.9]; the walls stop it.
* A move: M's (delta x, delta y), each clipped to the source's
  ``max_step_size`` 0.3; the robot goes to where it was plus the move, as
  far as the walls let it.
* The "infrared sensor": d, the distance between the robot's and the toy's
  centres on the floor (0 when the toy is at the robot).
* The living toy (Sec. 4.2.2): the robot whistles a frequency f in [0, 1];
  the toy "responds to the frequency by either moving randomly, staying in
  one place, or jumping towards the robot (making the distance 0)".  Which
  behaviour answers which band of f is a parameter (``behaviours``, one per
  band, the bands cut at ``band_edges``; the source gives neither).  A
  random move puts the toy at a position drawn uniformly in the room; a
  jump keeps the toy at the robot for the whole step, so that d is 0 where
  the robot ends; staying keeps it where it is (at the robot, after a
  jump).  The random positions are drawn from (seed, step index), so both
  worlds draw the same ones and a world's state needs no generator.
"""

from __future__ import annotations

import numpy as np

ROOM = 2.0
ROBOT_RADIUS = 0.1
LOW, HIGH = ROBOT_RADIUS, ROOM - ROBOT_RADIUS
"""Where the robot's (and a random toy's) centre can be."""
MAX_STEP = 0.3
BEHAVIOURS = ("random", "still", "jump")
BAND_EDGES = (1 / 3, 2 / 3)


def check_bands(behaviours, band_edges) -> None:
    """One line naming what is wrong with a band layout, as a ValueError."""
    if not behaviours or not set(behaviours) <= set(BEHAVIOURS):
        raise ValueError(f"behaviours={tuple(behaviours)!r}; each must be one of {', '.join(BEHAVIOURS)}")
    if len(band_edges) != len(behaviours) - 1:
        raise ValueError(f"band_edges={tuple(band_edges)!r}: {len(behaviours)} behaviours need "
                         f"{len(behaviours) - 1} edges")
    edges = np.asarray(band_edges, dtype=float)
    if not (np.all(np.isfinite(edges)) and np.all(np.diff(np.r_[0.0, edges, 1.0]) > 0)):
        raise ValueError(f"band_edges={tuple(band_edges)!r}; must rise strictly inside (0, 1)")


def band(f: float, band_edges=BAND_EDGES) -> int:
    """The band of frequency ``f`` (edges belong to the upper band)."""
    return int(np.searchsorted(np.asarray(band_edges, dtype=float), float(f), side="right"))


def answer(f: float, behaviours=BEHAVIOURS, band_edges=BAND_EDGES) -> str:
    """The behaviour that answers a whistle of frequency ``f``."""
    return behaviours[band(f, band_edges)]


def move(position, delta) -> np.ndarray:
    """Where a move of ``delta`` (clipped to MAX_STEP) takes the robot in the kinematic world."""
    return np.clip(np.asarray(position, dtype=float) + np.clip(delta, -MAX_STEP, MAX_STEP), LOW, HIGH)


def distance(robot, toy) -> float:
    return float(np.hypot(*(np.asarray(robot, dtype=float)[:2] - np.asarray(toy, dtype=float)[:2])))


def random_position(seed: int, step: int) -> np.ndarray:
    """The random toy's position at step ``step`` of a world of ``seed``."""
    return np.random.default_rng([int(seed), int(step), 4]).uniform(LOW, HIGH, size=2)


def react(behaviour: str, target, follows: bool, robot_now, seed: int, step: int) -> tuple[np.ndarray, bool]:
    """The toy's (target, follows) for a step, from the last step's and the
    robot's position at the step's start (module docstring).  Where the toy
    is: at the robot while it ``follows``, else at ``target``."""
    here = np.array(robot_now[:2] if follows else target, dtype=float)
    if behaviour == "random":
        return random_position(seed, step), False
    return here, behaviour == "jump"
