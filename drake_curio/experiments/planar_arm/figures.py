"""The planar arm's figure and Meshcat replay."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from drake_curio.experiments.planar_arm.arm import HAND_LOWER, HAND_UPPER, N_JOINTS, SCENE
from drake_curio.figures import plt


def reached_figure(hands: np.ndarray, goals: np.ndarray, title: str):
    """The hand positions reached (dots) and the test goals (crosses) in the task space's box."""
    figure, axes = plt.subplots(figsize=(5.6, 6.4))
    axes.plot(hands[:, 0], hands[:, 1], ".", ms=2, alpha=0.4, color="tab:blue", label="reached")
    axes.plot(goals[:, 0], goals[:, 1], "x", ms=3, color="tab:red", label="test goals")
    axes.set_xlim(HAND_LOWER[0], HAND_UPPER[0])
    axes.set_ylim(HAND_LOWER[1], HAND_UPPER[1])
    axes.set_aspect("equal")
    axes.set_xlabel("hand x")
    axes.set_ylabel("hand y")
    axes.legend(fontsize=8, loc="lower left")
    axes.set_title(title, fontsize=9)
    return figure


def write_replay(thetas, html: Path, seconds_each: float = 0.6) -> None:
    """A self-contained Meshcat page moving the arm from zero to each policy's
    angles in turn (linear in joint space)."""
    from drake_curio.scenes.station import build_station
    from drake_curio.scenes.viewing import write_pose_replay

    station = build_station(SCENE)
    frames, clock = [], 0.0
    for theta in thetas:
        for s in np.linspace(0.0, 1.0, 16):
            angles = s * np.asarray(theta, dtype=float)[:N_JOINTS]
            frames.append((clock + s * seconds_each, dict(zip(station.controlled_joints, angles))))
        clock += seconds_each + 0.2
    write_pose_replay(station, frames, html)
