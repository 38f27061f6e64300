"""The playroom experiments (seed 004, IAC) on the Experiment interface.

``playroom-static``  S = (x, y, d), M = (delta x, delta y): the room and an
                     inanimate toy (Sec. 4.2.1);
``playroom-toy``     S = (d), M = (delta x, delta y, f): the living toy
                     (Sec. 4.2.2).

Algorithms (``drake-curio run playroom-toy --algorithm A --steps N``; without
``--algorithm``, ``iac``): the IAC agent (:mod:`drake_curio.learning.iac`)
choosing by learning progress (``iac``), and the baselines of the same agent
choosing at random (``random``), by the highest expected prediction error
(``max-error``) or by the lowest (``min-error``).  The learner section of
``--config`` holds :class:`~drake_curio.learning.iac.IacConfig`'s parameters.

A step's log line: s, m, the prediction, the observation, ``error`` (IAC's
e = ||S(t + 1) - S^(t + 1)||^2, Sec. 2.2.5), ``region`` (the path of the
region the exemplar went into, :meth:`RegionTree.path`), ``split`` ([axis,
value] when that region split, else None), ``regions`` (their number after
the step), the robot's and the toy's positions after it, and with the
living toy the ``behaviour`` that answered the whistle.
"""

from __future__ import annotations

import numpy as np

from drake_curio.experiments.base import Experiment
from drake_curio.experiments.playroom.world import MODES, PlayroomConfig
from drake_curio.learning.iac import ALGORITHMS, IacConfig


class Playroom(Experiment):
    style = "stepwise"
    config_type = PlayroomConfig
    learner_config_type = IacConfig
    modes = MODES
    presets = ALGORITHMS
    policies = ()

    def __init__(self, name: str, living: bool, description: str):
        self.name, self.living, self.description = name, living, description

    def make_world(self, config):
        from drake_curio.experiments.playroom.world import make_environment

        return make_environment(config, self.living)

    def make_learner(self, config, learner_config, seed):
        from drake_curio.experiments.playroom.world import motor_bounds, sensory_bounds
        from drake_curio.learning.iac import IacAgent

        return IacAgent(learner_config, *sensory_bounds(self.living), *motor_bounds(self.living), seed=seed)

    def step_record(self, agent, world, s, m, predicted, observed) -> dict:
        record = super().step_record(agent, world, s, m, predicted, observed)
        last = agent.last
        record.update(error=round(last["error"], 12), region=last["region"], split=last["split"],
                      regions=len(agent.tree.leaves()), robot=np.round(world.robot(), 9).tolist(),
                      toy=np.round(world.toy(), 9).tolist())
        if self.living:
            record["behaviour"] = world.behaviour
        return record

    def evaluate(self, agent, config, seed) -> dict[str, float]:
        leaves = agent.tree.leaves()
        return {"regions": float(len(leaves)),
                "largest_learning_progress": max(agent.progress(region) for region in leaves)}

    def run_figures(self, records, config, out, label):
        from drake_curio.experiments.playroom.figures import run_figures

        return run_figures(records, config, out, label, self.living)

    def report_figures(self, groups):
        from drake_curio.experiments.playroom.figures import report_figures

        return report_figures(groups, self.living)


STATIC = Playroom("playroom-static", False,
                  "a mobile robot in a walled room senses x, y and the distance to a toy (seed 004, IAC)")
TOY = Playroom("playroom-toy", True,
               "the robot whistles; a living toy moves randomly, stays or jumps to it (seed 004, IAC)")
