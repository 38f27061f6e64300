"""The iCub-cup world as a stepwise environment (sense / act / state) for
the runner, and the external task of seed 002 Sec. 6.3.

``sense()`` is [s^Phi, external reward, x]: the hand's node as an
abstracted state, the external reward the last action earned, and the two
eyes' 15 000 grey values.  ``act([a])`` is one action step
(:func:`~.world.step`) followed by the world events at its end, so that
what is sensed after an action is the world that action made (a hand just
closed holds the cup, a cup let go is dropped).

The external task: the cup dropped -- let go by an opening hand while held
-- at one of the configuration's target nodes
(:data:`~.world.TARGET_NODES`) earns 1: by default the source's five, a
node and its four neighbours, (6, 2), (6, 3), (6, 1), (5, 2), (7, 2) with
their lost digits restored and x counted from this grid's East end (the
cup stands at node (7, 3), the source's (2, 3), so a target is at least
four moves from where the cup is picked up); the source has a cup dropped
near where it was picked up earn nothing.

``state`` holds everything that changes (JSON values): the simulated time,
every discrete state of the Diagram (the plant's q and v, the roadmap
controller's, the experimenter's), the grasp, the grasp event's memory,
the counts and the last reward; setting it makes the world go on exactly as
the one it was read from.
"""

from __future__ import annotations

import numpy as np

from drake_curio.experiments.icub_cup.systems import ACTIONS, TOPPLED
from drake_curio.experiments.icub_cup.world import (TARGET_NODES, IcubCupConfig, build_icub_cup, experimenter_event,
                                                    grasp_event, hand_closed, set_grasp, step)
from drake_curio.systems.discrete_state import discrete_groups, set_discrete_groups

COUNTS = ("topples", "grasp_attempts", "grasps", "drops", "placed")


class IcubCupEnvironment:
    def __init__(self, config: IcubCupConfig = IcubCupConfig()):
        self.world = build_icub_cup(config)
        self.targets = TARGET_NODES[config.targets]
        """The nodes (i, j) where dropping the cup is rewarded (module docstring)."""
        self.events = [grasp_event(self.world), experimenter_event(self.world)]
        self._grasp = self.events[0]
        diagram = self.world.diagram
        self._node, self._state = diagram.GetOutputPort("node"), diagram.GetOutputPort("abstracted_state")
        self._observation = diagram.GetOutputPort("observation")
        self.counts = dict.fromkeys(COUNTS, 0)
        self.reward = 0.0
        self.act([ACTIONS.index("Hand-open")])  # the first period: from home to the start node
        self.counts = dict.fromkeys(COUNTS, 0)

    @property
    def context(self):
        return self.world.simulator.get_context()

    def node(self) -> tuple[int, int]:
        i, j = self._node.Eval(self.context)
        return int(i), int(j)

    def sense(self) -> np.ndarray:
        context = self.context
        return np.r_[self._state.Eval(context)[0], self.reward, self._observation.Eval(context)]

    def act(self, m) -> None:
        action = int(m[0])
        world, context = self.world, self.world.simulator.get_mutable_context()
        held, was_open = world.grasped(), not hand_closed(world, context)
        was_down = world.experimenter.cup_down(world.cup_pose())
        step(world, action, self.events)
        k = int(round(context.get_time() / world.config.action_period))
        for event in self.events:  # at the step's end (they are no-ops when the next step starts)
            event(context, k)
        now_held = world.grasped()
        self.counts["grasp_attempts"] += ACTIONS[action] == "Hand-close" and was_open and not held
        self.counts["grasps"] += now_held and not held
        # a topple: tilted past 45 degrees from a cup the experimenter saw standing at its place (a cup
        # rolled on the table or fallen off it tilts to and fro)
        self.counts["topples"] += world.cup_tilt() > TOPPLED and not was_down
        dropped = held and not now_held
        self.counts["drops"] += dropped
        self.reward = 1.0 if dropped and self.node() in self.targets else 0.0
        self.counts["placed"] += self.reward > 0

    @property
    def state(self) -> dict:
        context = self.context
        return {"time": context.get_time(), "discrete": discrete_groups(context),
                "grasped": self.world.grasped(), "hand_was_closed": bool(self._grasp.was_closed),
                "counts": dict(self.counts), "reward": self.reward}

    @state.setter
    def state(self, values: dict) -> None:
        """Set the world to a state read from one of the same configuration;
        a ValueError (one line) for values that are not such a state."""
        context = self.world.simulator.get_mutable_context()
        groups, time = values["discrete"], float(values["time"])
        period = self.world.config.action_period
        if not (np.isfinite(time) and time >= 0 and abs(time / period - round(time / period)) < 1e-9):
            raise ValueError(f"the world state's time {time!r} is not a whole number of action periods ({period} s)")
        set_discrete_groups(context, groups)
        context.SetTime(time)
        held, closed = bool(values["grasped"]), hand_closed(self.world, context)
        set_grasp(self.world, context, held, closed)
        self._grasp.applied = (held, closed)
        self._grasp.was_closed = bool(values["hand_was_closed"])
        self.counts = {key: int(values["counts"][key]) for key in COUNTS}
        self.reward = float(values["reward"])
        self.world.simulator.Initialize()
