"""The icub-cup experiment (seed 002, CCSA) on the Experiment interface.

This issue's part is the world and its perception: the only policy is the
random walk over the roadmap (:mod:`.perception`); the learner (Curious Dr.
MISFA, LSPI, options) comes with the next part, so there are no presets yet.
"""

from __future__ import annotations

from drake_curio.experiments.base import Experiment
from drake_curio.experiments.icub_cup.world import IcubCupConfig


class IcubCup(Experiment):
    name = "icub-cup"
    description = "iCub, table and a light cup the hand topples; slow features from the eye cameras (seed 002)"
    style = "stepwise"
    config_type = IcubCupConfig
    modes = ("dynamic",)
    presets = ()
    policies = ("random-walk",)

    def build_roadmap(self, out=None) -> str:
        """``drake-curio trm build``: solve the roadmap, store it (default:
        the experiment's data file) and say what was done."""
        import time

        from drake_curio.experiments.icub_cup.roadmap import DATA, build_roadmap, save_roadmap

        began = time.perf_counter()
        roadmap = build_roadmap()
        save_roadmap(roadmap, out or DATA)
        spec = roadmap.spec
        return (f"{out or DATA}: {spec.columns} x {spec.rows} nodes solved by {roadmap.solver} in "
                f"{time.perf_counter() - began:.1f} s, every constraint checked by forward kinematics")

    def run_policy(self, policy, config, steps, out, html=False):
        from drake_curio.experiments.icub_cup.perception import run_random_walk

        return run_random_walk(config, steps, out, html=html)


EXPERIMENT = IcubCup()
