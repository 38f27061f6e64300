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
    from pydrake.geometry import Meshcat, MeshcatVisualizer, MeshcatVisualizerParams, Role
    from pydrake.systems.framework import DiagramBuilder

    from drake_curio.atomic import write_atomic
    from drake_curio.scenes.station import build_station

    meshcat = Meshcat()
    station = build_station(SCENE)
    builder = DiagramBuilder()
    plant_station = builder.AddNamedSystem("station", station.diagram)
    visualizer = MeshcatVisualizer.AddToBuilder(
        builder, plant_station.GetOutputPort("query_object"), meshcat, MeshcatVisualizerParams(role=Role.kIllustration)
    )
    diagram = builder.Build()
    context = diagram.CreateDefaultContext()
    plant_context = station.plant.GetMyMutableContextFromRoot(context)
    visualizer_context = visualizer.GetMyContextFromRoot(context)
    visualizer.StartRecording(set_transforms_while_recording=False)
    clock = 0.0
    for theta in thetas:
        for s in np.linspace(0.0, 1.0, 16):
            station.plant.SetPositions(plant_context, s * np.asarray(theta, dtype=float)[:N_JOINTS])
            context.SetTime(clock + s * seconds_each)
            visualizer.ForcedPublish(visualizer_context)
        clock += seconds_each + 0.2
    visualizer.StopRecording()
    visualizer.PublishRecording()
    write_atomic(Path(html), meshcat.StaticHtml())
