"""The planar arm's figure and Meshcat replay."""

from __future__ import annotations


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


def movement_frames(theta, seconds: float = 0.6) -> list:
    """The arm from zero to ``theta``'s angles, linear in joint space, as
    (time, {joint: angle}) frames of a replay."""
    from drake_curio.scenes.scenario import load_scenario

    angles = np.asarray(theta, dtype=float)[:N_JOINTS]
    names = load_scenario(SCENE).robot.controlled_joints
    return [(s * seconds, dict(zip(names, s * angles))) for s in np.linspace(0.0, 1.0, 16)]
