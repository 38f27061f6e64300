"""World events: what happens to the world between or inside episodes that
no system of the robot causes -- the episode's reset to the home pose, the
experimenter putting the cup back (seed 002), the caregiver placing a toy
(seed 000).  One mechanism for all of them.

A Drake system may write only its own state, so a change to the plant's
state from outside is made by whoever drives the Simulator, between two
``AdvanceTo`` calls.  :func:`run_episodes` is that driver: it advances one
episode period at a time and, ``at`` seconds into each period, applies every
:data:`WorldEvent` to the root Context, then lets the Simulator go on (its
events at that instant see the changed world).  An event is a callable
``event(context, episode)``; :func:`set_positions` makes the common one.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

WorldEvent = Callable[[object, int], None]
"""event(root context, episode index): changes the world in the context."""


def run_episodes(simulator, period: float, episodes: int, events: list[WorldEvent], at: float = 0.0,
                 after_each: Callable[[object, int], None] | None = None) -> None:
    """Advance ``simulator`` through ``episodes`` periods of ``period`` s from
    its current time (a multiple of the period), applying ``events`` ``at``
    s into each; ``after_each(context, episode)`` at the end of each period
    (before the next period's first event)."""
    if not 0 <= at < period:
        raise ValueError(f"run_episodes: need 0 <= at < period, got at={at}, period={period}")
    context = simulator.get_mutable_context()
    first = int(round(context.get_time() / period))
    for episode in range(first, first + episodes):
        simulator.AdvanceTo(episode * period + at)
        for event in events:
            event(context, episode)
        simulator.AdvanceTo((episode + 1) * period)
        if after_each is not None:
            after_each(context, episode)


def set_positions(plant, positions, velocities=None, model_instance=None) -> WorldEvent:
    """An event that puts the plant (or one model instance of it) at
    ``positions`` with ``velocities`` (default at rest)."""
    positions = np.asarray(positions, dtype=float)

    def event(context, episode) -> None:
        plant_context = plant.GetMyMutableContextFromRoot(context)
        v = np.zeros(len(positions) if model_instance is not None else plant.num_velocities()) \
            if velocities is None else velocities
        if model_instance is None:
            plant.SetPositions(plant_context, positions)
            plant.SetVelocities(plant_context, v)
        else:
            plant.SetPositions(plant_context, model_instance, positions)
            plant.SetVelocities(plant_context, model_instance, v)

    return event
