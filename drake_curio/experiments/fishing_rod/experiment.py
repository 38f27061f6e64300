"""The fishing-rod experiment of seed 003 on the Experiment interface: the
arm casts with via-point actions a in A = [0, 1]^25 (Sec. IV-A) and learns
where the hook lands, y in Y = [-1, 1]^2
(:mod:`~drake_curio.experiments.fishing_rod.world`); five learners
(:mod:`~drake_curio.experiments.fishing_rod.learner`), five demonstrators
(:mod:`~drake_curio.experiments.fishing_rod.datasets`, chosen by the world
option ``demonstrator``).

Evaluation (Sec. IV-C.1), every ``eval_every`` actions: the goals, one per
tile of the reachable space (``data/evaluation.json``), and the frozen
learner's mean distance from each to the nearest outcome it has reached:
``hook`` in Y's unit square (the learner's own, as in seed 001) and
``distance`` in Y's units (twice that).  Observation's outcomes are the
demonstrations it has seen.
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np

from drake_curio.experiments.base import EpisodicExperiment, ReportFigure, Showcase
from drake_curio.experiments.fishing_rod import datasets
from drake_curio.experiments.fishing_rod.analysis import explored
from drake_curio.experiments.fishing_rod.learner import PRESETS, SCHEDULE, SOCIAL, FishingLearnerConfig
from drake_curio.experiments.fishing_rod.world import DEMONSTRATORS, HOOK, MODES, POLICY, SCENE, Cast, FishingRodConfig
from drake_curio.learning.sgim import Learner
from drake_curio.learning.teacher import Demonstration, Teacher


@functools.lru_cache(maxsize=8)
def load_teacher(demonstrator: int) -> Teacher:
    """Demonstrator ``demonstrator``'s set as a teacher that shows one every
    SCHEDULE actions from the first, in a tile of Y the learner has explored
    least (Sec. IV-B, IV-C.2)."""
    stored = datasets.load(datasets.demonstrator_file(demonstrator))
    demos = [Demonstration(np.asarray(d["theta"]), {"hook": np.asarray(d["hook"])}) for d in stored["demonstrations"]]
    return Teacher(f"demonstrator {demonstrator}", demos, ("hook",), schedule=SCHEDULE, start=0,
                   choice="least-explored", tiles=stored["tiles"])


@functools.lru_cache(maxsize=1)
def evaluation_goals() -> np.ndarray:
    goals = np.asarray(datasets.load("evaluation.json")["goals"], dtype=float)
    goals.flags.writeable = False
    return goals


class FishingRodExperiment(EpisodicExperiment):
    name = "fishing-rod"
    unit = "actions"
    description = "a 6-DOF arm learns to cast a fishing line, with five demonstrators (seed 003: SGIM-D)"
    source_figures = {"error_distance": "seed 003 Figs. 6 and 8"}
    showcase = Showcase(
        "seed 003: SGIM-D", "fishing-rod", "fishing-rod.md", "figures/fishing-rod/fig6_sgim_d_per_demonstrator.png",
        "The distance to the 304 evaluation goals over 3000 actions: SGIM-D with each of the five demonstrators "
        "beside Random and SAGG-RIAC, 5 seeds each (seed 003 Figs. 6 and 8).",
        ("drake-curio compare fishing-rod --algorithms random,saggriac --seeds 5 --actions 5000 --eval-every 1000 "
         "--jobs 2 --out runs/fishing-rod/solo",
         "for d in 1 2 3 4 5; do drake-curio compare fishing-rod --algorithms sgim-d,observation --demonstrator $d "
         "--seeds 5 --actions 3000 --eval-every 1000 --jobs 2 --out runs/fishing-rod/e$d; done",
         "drake-curio analyse runs/fishing-rod/solo runs/fishing-rod/e1 runs/fishing-rod/e2 runs/fishing-rod/e3 "
         "runs/fishing-rod/e4 runs/fishing-rod/e5 --at 3000 --figures report/fishing-rod"),
        replay=("sgim-d", 4))
    config_type = FishingRodConfig
    learner_config_type = FishingLearnerConfig
    modes = MODES
    presets = tuple(PRESETS)

    def spaces(self, config):
        return POLICY, {"hook": HOOK}

    def make_world(self, config):
        from drake_curio.experiments.fishing_rod.world import FishingRodWorld

        return FishingRodWorld(config)

    def make_learner(self, config, learner_config, seed):
        teacher = self.teacher(config) if learner_config.algorithm in SOCIAL else None
        return Learner(learner_config, POLICY, {"hook": HOOK}, teacher, seed=seed)

    def execute(self, world, decision) -> Cast:
        """A cast; an observer's "action" is the demonstration it watches,
        whose outcome the teacher shows (nothing is simulated)."""
        if decision.strategy == "observation":
            hook = self.teacher(world.config).demonstrations[decision.demonstration].outcome["hook"]
            return Cast(np.asarray(hook), None, None)
        return world.execute(decision.theta)

    def task_values(self, outcome: Cast):
        return {"hook": outcome.hook}

    def outcome_json(self, outcome: Cast) -> dict:
        return outcome.to_json()

    def teacher(self, config) -> Teacher:
        return load_teacher(config.demonstrator)

    def run_label(self, config: dict) -> str:
        algorithm = config["learner"]["algorithm"]
        return f"{algorithm} (demonstrator {config['world']['demonstrator']})" if algorithm in SOCIAL else algorithm

    def evaluation_sets(self, config):
        return {"hook": evaluation_goals()}

    def evaluate(self, learner, config, seed) -> dict[str, float]:
        """``distance``: the learner's own ``hook`` in Y's units (Y is twice its unit square)."""
        return {"distance": 2.0 * learner.evaluate({"hook": evaluation_goals()})["hook"]}

    def run_figures(self, records, config, out: Path, label: str) -> list[Path]:
        from drake_curio.experiments.fishing_rod.figures import explored_figure
        from drake_curio.figures import save

        hooks = explored(records)
        title = f"{label}: {len(hooks)} outcomes in Y of {len(records)} actions"
        return [save(explored_figure([(title, hooks)]), Path(out) / "explored.png")]

    def report_figures(self, groups):
        from drake_curio.experiments.fishing_rod.figures import (
            demonstration_sets_figure, demonstrations_figure, explored_figure,
        )

        examples = []
        for label, group in groups.items():
            for run in group[:2]:
                examples.append((f"{label}, seed {run['config']['world']['seed']}", explored(run["episodes"])))
        return [ReportFigure("explored", "Where the hook landed",
                             "Histograms in Y of the hook's landing points over each run, two runs per learner "
                             "(log colour scale).", explored_figure(examples), source="seed 003 Fig. 7"),
                ReportFigure("demonstrations_joint1", "The demonstrators' movements",
                             "Joint 1's trajectories in the casts of each demonstrator (1 and 2: exemplars of a "
                             "SAGG-RIAC learner; 3: monotone structured casts).",
                             demonstrations_figure({n: load_teacher(n) for n in (1, 2, 3)}),
                             source="seed 003 Fig. 9"),
                ReportFigure("goals_and_demonstrations", "The evaluation goals and the demonstrations",
                             "The 304 evaluation goals in Y and where each demonstrator's casts land.",
                             demonstration_sets_figure(evaluation_goals(), {n: load_teacher(n) for n in DEMONSTRATORS}),
                             source="seed 003 Fig. 5")]

    def analysis(self, groups, at=None, figures=None):
        """Sec. V-A and VI-A's comparisons as Welch's t-tests, the tiles of Y
        each run reached, Figs. 6 and 8 (:mod:`drake_curio.experiments.fishing_rod.analysis`)."""
        from drake_curio.experiments.fishing_rod.analysis import analysis

        return analysis(groups, at, figures)

    def replay_station(self, config):
        from drake_curio.scenes.station import build_station

        return build_station(SCENE)  # a station of its own: the world's is in its Diagram

    def replay_frames(self, world, decision, frame_every: float = 1 / 30):
        """The cast simulated, at 30 frames a second of simulated time (an
        observer's decision moves nothing: no frames)."""
        from drake_curio.scenes.viewing import FrameRecorder

        if decision.strategy == "observation":
            return self.execute(world, decision), []
        recorder = FrameRecorder(frame_every)
        return world.execute(decision.theta, record=recorder.add), recorder.frames


EXPERIMENT = FishingRodExperiment()
