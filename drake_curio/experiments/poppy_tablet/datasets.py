"""The teacher's demonstrations and the evaluation sets of seed 001, as data files.

Regenerate both files (deterministic for a given seed) with

    python -m drake_curio.experiments.poppy_tablet.datasets [--seed 0] [--out DIR]

Teacher (seed 001 Sec. III-D): 24 demonstrations that touch points regularly
spread over the tablet (a 6 x 4 grid at 1/12..11/12 x 1/8..7/8 of the
area), each a tap, M_start = M_end, so the teacher is an expert of Omega_1
only.  Each one is made the honest way:

1. Drake ``InverseKinematics`` finds joint poses that put the stylus ball
   5 mm into the tablet at the target (``press``) and 3 cm above it, close to
   a pose over the tablet (``OVER_THE_TABLET``); the demonstrator is a different robot (``joint_offsets``
   ~ N(0, 0.03 rad) per joint, ``base_offset`` ~ N(0, 1 cm) in x and y, drawn
   from the seed), so the poses are solved for that robot;
2. a tap trajectory: minimum-jerk home -> above (0.9 s), above -> press
   (0.4 s), rest (0.3 s);
3. the DMP learner fits it (:func:`~drake_curio.learning.dmp.fit`, LWR) and
   maps it into the policy space, theta_d;
4. theta_d is executed on the demonstrator (kinematic mode, no noise) and
   what its tablet sensed is omega_d.

The learner's robot is the nominal model: re-executing theta_d lands near
omega_d but not on it (the source's correspondence problem, its Fig. 2).

Evaluation sets (seed 001 Sec. III-E, Fig. 3): Omega_1, 441 points on a
21 x 21 grid over [0,1]^2; Omega_2, 625 lines from each of 25 starts (5 x 5
grid at 0.1..0.9) to each of 25 ends (5 x 5 grid, x at 0.2..0.8, y at
0.15..0.95, so no end is a start and no line has zero length); Omega_3, the same lines with their length l (straight line,
normalised as the tablet normalises drawings).  None equals a demonstration
outcome (checked when generating).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
from pydrake.multibody.inverse_kinematics import InverseKinematics
from pydrake.solvers import Solve

from drake_curio.experiments.base import load_data
from drake_curio.experiments.poppy_tablet.world import TIP_FRAME, TIP_RADIUS, PoppyTablet, PoppyTabletConfig
from drake_curio.learning.dmp import DmpConfig, fit
from drake_curio.experiments.poppy_tablet.tablet import ActiveArea, Outcome
from drake_curio.atomic import write_atomic

DATA_DIR = Path(__file__).resolve().parent / "data"
TEACHER_FILE, EVALUATION_FILE = "teacher.json", "evaluation.json"
SCHEMA = 1
PRESS, ABOVE = 0.005, 0.03
"""Metres: the ball centre is PRESS below touching height at the target, ABOVE over it."""
JOINT_OFFSET_STD, BASE_OFFSET_STD = 0.03, 0.01
OVER_THE_TABLET = (0.132, -0.233, -1.297, 0.638, -0.658, 1.842)
"""Joint angles (the six learning joints) putting the stylus tip 5 cm over
the active area's centre: where InverseKinematics starts, and the pose it
stays close to, for every press and above pose (from the rest pose at
home, far from the tablet, the solver does not always find one)."""


def targets() -> np.ndarray:
    """The 24 tap targets, normalised: a 6 x 4 grid."""
    xs, ys = (np.arange(6) + 0.5) / 6, (np.arange(4) + 0.5) / 4
    return np.array([[x, y] for y in ys for x in xs])


def demonstrator_config(seed: int) -> PoppyTabletConfig:
    rng = np.random.default_rng([seed, 1])
    joints = rng.normal(0.0, JOINT_OFFSET_STD, size=6)
    base = np.r_[rng.normal(0.0, BASE_OFFSET_STD, size=2), 0.0]
    return PoppyTabletConfig(mode="kinematic", noise=None, joint_offsets=tuple(joints), base_offset=tuple(base))


def _solve_pose(world: PoppyTablet, point_in_area, q_guess, q_near) -> np.ndarray:
    """Joint angles (nominal model) putting the ball centre at ``point_in_area``."""
    plant = world.world.station.plant
    ik = InverseKinematics(plant)
    p = np.asarray(point_in_area, dtype=float)
    ik.AddPositionConstraint(
        plant.GetFrameByName(TIP_FRAME), np.zeros(3), plant.GetFrameByName("active_area"), p - 1e-4, p + 1e-4
    )
    q = ik.q()
    ik.get_mutable_prog().AddQuadraticErrorCost(np.eye(len(q)), q_near, q)
    result = Solve(ik.prog(), q_guess)
    if not result.is_success():
        raise RuntimeError(f"InverseKinematics found no pose for the tip at {np.round(p, 4)} (area frame)")
    return result.GetSolution(q)


def _minimum_jerk(a, b, n):
    s = np.linspace(0.0, 1.0, n)[:, None]
    return a + (b - a) * (10 * s**3 - 15 * s**4 + 6 * s**5)


def tap_trajectory(home, above, press, dt=0.001):
    """Times and joint positions of one tap (module docstring, step 2)."""
    q = np.vstack([
        _minimum_jerk(home, above, int(0.9 / dt)),
        _minimum_jerk(above, press, int(0.4 / dt)),
        np.repeat(press[None], int(0.3 / dt), axis=0),
    ])
    return np.arange(len(q)) * dt, q


def make_teacher(seed: int = 0) -> dict:
    nominal = PoppyTablet(PoppyTabletConfig(mode="kinematic", noise=None))
    demonstrator_cfg = demonstrator_config(seed)
    demonstrator = PoppyTablet(demonstrator_cfg)
    area, space = nominal.area, nominal.space
    joint_offsets, base_offset = np.array(demonstrator_cfg.joint_offsets), np.array(demonstrator_cfg.base_offset)
    R_AW = nominal.world.X_WA.rotation().inverse().matrix()
    home = nominal.home
    demonstrations = []
    for target in targets():
        # The demonstrator's tip at p is the nominal tip at p - base offset, with joints q + offsets.
        on_tablet = np.r_[target * area.size, TIP_RADIUS - PRESS] - R_AW @ base_offset
        seed_pose = np.asarray(OVER_THE_TABLET)
        press = _solve_pose(nominal, on_tablet, seed_pose, seed_pose) - joint_offsets
        above = _solve_pose(nominal, on_tablet + [0, 0, ABOVE], press + joint_offsets, press + joint_offsets) - joint_offsets
        t, q = tap_trajectory(home, above, press)
        theta = space.to_theta(fit(DmpConfig(), t, q, method="lwr"))
        outcome = demonstrator.execute(theta)
        if not outcome.touched:
            raise RuntimeError(f"the demonstration for target {target} does not touch the tablet")
        demonstrations.append({"target": target.round(6).tolist(), "theta": theta.round(9).tolist(),
                               "outcome": outcome.to_json()})
    return {
        "schema": SCHEMA,
        "what": "seed 001 teacher: 24 tap demonstrations recorded on a different robot",
        "regenerate": f"python -m drake_curio.experiments.poppy_tablet.datasets --seed {seed}",
        "seed": seed,
        "joint_offsets": joint_offsets.round(9).tolist(),
        "base_offset": base_offset.round(9).tolist(),
        "demonstrations": demonstrations,
    }


def make_evaluation(area: ActiveArea = ActiveArea()) -> dict:
    grid = np.linspace(0.0, 1.0, 21)
    omega1 = np.array([[x, y] for y in grid for x in grid])
    starts = np.array([[x, y] for y in np.linspace(0.1, 0.9, 5) for x in np.linspace(0.1, 0.9, 5)])
    ends = np.array([[x, y] for y in np.linspace(0.15, 0.95, 5) for x in np.linspace(0.2, 0.8, 5)])
    lines = np.array([np.r_[a, b] for a in starts for b in ends])
    metres = (lines[:, 2:] - lines[:, :2]) * np.asarray(area.size)
    lengths = np.minimum(np.linalg.norm(metres, axis=1) / area.length_scale, 1.0)
    return {
        "schema": SCHEMA,
        "what": "seed 001 evaluation sets (Sec. III-E, Fig. 3)",
        "regenerate": "python -m drake_curio.experiments.poppy_tablet.datasets",
        "omega1": omega1.round(9).tolist(),
        "omega2": lines.round(9).tolist(),
        "omega3": np.column_stack([lines, lengths]).round(9).tolist(),
    }


def check_disjoint(evaluation: dict, teacher: dict) -> None:
    """Raise if an evaluation outcome equals a demonstration outcome."""
    for demo in teacher["demonstrations"]:
        outcome = Outcome.from_json(demo["outcome"])
        for space, rows in evaluation.items():
            if space.startswith("omega") and np.any(np.all(np.isclose(np.asarray(rows), outcome.task(space)), axis=1)):
                raise ValueError(f"evaluation set {space} contains the demonstration outcome {outcome.task(space)}")


def load(name: str) -> dict:
    return load_data(DATA_DIR / name, SCHEMA)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=0, help="seed of the demonstrator robot's offsets")
    parser.add_argument("--out", type=Path, default=DATA_DIR, help="directory to write the two files into")
    args = parser.parse_args(argv)
    teacher, evaluation = make_teacher(args.seed), make_evaluation()
    check_disjoint(evaluation, teacher)
    write_atomic(args.out / TEACHER_FILE, json.dumps(teacher, indent=1) + "\n")
    write_atomic(args.out / EVALUATION_FILE, json.dumps(evaluation, indent=1) + "\n")
    print(f"wrote {args.out / TEACHER_FILE} and {args.out / EVALUATION_FILE}")


if __name__ == "__main__":
    main()
