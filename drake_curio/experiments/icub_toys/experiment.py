"""The icub-toys experiment (seed 000): the iCub learns to recognise five
toys, choosing which to manipulate and how (push, take-lift-drop, ask the
caregiver).

``drake-curio run icub-toys --algorithm sgim-acts|random --teacher
unbiased|biased --episodes N --eval-every K --seed S --out DIR``: N is the
number of trials (executions), two per episode by default
(:class:`~.learner.IcubToysLearnerConfig`), so ``--eval-every 2`` evaluates
after each episode as Sec. V-C does.

A trial is :meth:`~.world.IcubToysWorld.perform`; its outcome is the
:class:`~.world.Trial` (the settled view and what happened), which the
learner's recogniser judges and learns (:mod:`~drake_curio.experiments.icub_toys.learner`).  Its log line's
``outcome``: the toy, the strategy's effect (``moved``, ``held``,
``switched``, ``lost``), the toy's settled pose, and the recognition of the
view before it was learnt (``b_m1``, ``p_m1``, ``b_m2``, ``p_m2``).

Evaluation (Sec. V-C), after every ``eval_every`` trials: the frozen
recogniser classifies the 64 x 5 views of the database (:mod:`.evaluation`;
``--database K``: the first K per toy): ``correct`` (of 320) and ``f_<toy>``
(the f-measure per toy).
"""

from __future__ import annotations

from drake_curio.experiments.base import EpisodicExperiment, Showcase
from drake_curio.experiments.icub_toys.learner import IcubToysLearnerConfig, RecognitionModel
from drake_curio.experiments.icub_toys.views import AREA, TOYS
from drake_curio.experiments.icub_toys.world import IcubToysConfig
from drake_curio.learning.sgim import Learner
from drake_curio.learning.spaces import Box, Discrete


class IcubToys(EpisodicExperiment):
    name = "icub-toys"
    unit = "trials"
    description = "seed 000: SGIM-ACTS learns to recognise five toys by pushing, dropping and asking (iCub, RGB-D)"
    source_figures = {"strategy_over_time": "seed 000 Fig. 7 (bottom: what is manipulated)"}
    ranked_by = ("correct", "higher")
    showcase = Showcase(
        "seed 000: SGIM-ACTS", "icub-toys", "icub-toys.md", "figures/icub_toys_recognised.png",
        "Views of the 320-view evaluation database recognised over 150 trials, SGIM-ACTS against random choices, "
        "with the unbiased and the biased caregiver (seed 000 Fig. 6).",
        ("for s in 0 1 2 3 4; do for a in sgim-acts random; do for t in unbiased biased; do "
         "drake-curio run icub-toys --algorithm $a --teacher $t --episodes 150 --eval-every 2 --seed $s "
         "--out runs/icub-toys/$a-$t-s$s; done; done; done",
         "drake-curio report runs/icub-toys/*-s* --out report/icub-toys"),
        replay=("sgim-acts", 3))
    config_type = IcubToysConfig
    learner_config_type = IcubToysLearnerConfig
    modes = ("dynamic",)
    presets = ("sgim-acts", "random")
    policies = ()

    def __init__(self):
        self._databases = {}

    def spaces(self, config):
        (x0, x1), (y0, y1) = AREA
        return Box((x0, y0, 0.0), (x1, y1, 1.0), names=("x", "y", "s")), {"object": Discrete(TOYS)}

    def make_world(self, config):
        from drake_curio.experiments.icub_toys.world import IcubToysWorld

        return IcubToysWorld(config)

    def make_learner(self, config, learner_config, seed):
        policy_space, task_spaces = self.spaces(config)
        return Learner(learner_config, policy_space, task_spaces, None, seed=seed,
                       models={"object": RecognitionModel(learner_config.recognizer)})

    def execute(self, world, decision):
        return world.perform(decision.strategy, decision.goal, decision.theta)

    def replay_station(self, config):
        from drake_curio.experiments.icub_toys.world import toys_station

        return toys_station(config)

    def replay_frames(self, world, decision, frame_every: float = 1 / 30):
        """The trial simulated again (the caregiver's switch, the strategy,
        the settling), the plant's positions at 30 frames a simulated second."""
        from drake_curio.scenes.viewing import FrameRecorder

        with FrameRecorder(frame_every).monitoring(world.simulator, world.station.plant) as frames:
            trial = self.execute(world, decision)
        start = frames[0][0] if frames else 0.0
        return trial, [(t - start, q) for t, q in frames]

    def task_values(self, outcome):
        return {"object": outcome}

    def outcome_json(self, outcome) -> dict:
        seen = outcome.recognition
        recognition = {} if seen is None else {"b_m1": seen.b_m1, "p_m1": round(seen.p_m1, 6), "b_m2": seen.b_m2,
                                               "p_m2": round(seen.p_m2, 6)}
        return {"toy": outcome.toy, "moved": outcome.moved, "held": outcome.held, "switched": outcome.switched,
                "lost": outcome.lost, "pose": outcome.pose, **recognition}

    def evaluation_sets(self, config):
        return {}

    def database(self, learner, config):
        from drake_curio.experiments.icub_toys.evaluation import cache_key, evaluation_set

        recognizer = learner.models["object"].recognizer
        key = cache_key(recognizer.config, config)
        if key not in self._databases:
            self._databases[key] = evaluation_set(recognizer, config)
        return self._databases[key]

    def evaluate(self, learner, config, seed) -> dict[str, float]:
        """``correct`` and ``f_<toy>`` of the frozen recogniser on the database (module docstring)."""
        return self.database(learner, config).evaluate(learner.models["object"].recognizer)

    def run_figures(self, records, config, out, label):
        from drake_curio.experiments.icub_toys.figures import run_figures

        return run_figures(records, out, label)

    def report_figures(self, groups):
        from drake_curio.experiments.icub_toys.figures import report_figures

        return report_figures(groups)


EXPERIMENT = IcubToys()

