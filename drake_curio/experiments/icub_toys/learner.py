"""SGIM-ACTS of seed 000 (Sec. IV-C, Alg. IV.1-IV.3) and its Random
learner as presets of the shared learner (:mod:`drake_curio.learning.sgim`).

* The task space is the objects (a :class:`~drake_curio.learning.spaces.Discrete`
  space, one region per object); a goal episode is seed 000's episode: an
  object b_g and a strategy sigma, then ``executions_per_goal`` trials of
  that strategy on that object (Alg. IV.1's "until end of trials for the
  same object").
* The strategies are push, take-lift-drop and ask (:data:`STRATEGIES`),
  each with a cost kappa (``costs``: the source's are "arbitrary constant
  values", not given).  Each trial's policy theta = (x, y, s) is drawn
  uniformly (the state space exploration level "generates different
  samples"; :mod:`.manipulation` says what theta does); ask ignores it (the
  caregiver chooses the pose, :mod:`~drake_curio.experiments.icub_toys.world`).
* The competence is the recogniser's gamma (Sec. IV-B, c1 = -1) of the view
  after each trial for the object b_g, computed before the view is learnt
  (:class:`RecognitionModel`, the learner's task model of the object space);
  a goal episode's competence in the region tree is the best of its trials'.
* ``sgim-acts``: Alg. IV.3's choice, with probability p1 (``p_random``) a
  random object and strategy, otherwise the (object, strategy) of greatest
  interest: eq. 2, |sum of the older half - sum of the newer half| of the
  object's last delta (``window``) competences with that strategy / (delta
  kappa) (the choice ``greatest-interest`` of the shared learner).
* ``random``: "at each episode a random object and a random strategy" (Sec. VI).
* The start of a run, for both: "the human first presents and labels each
  of the objects one by one and lets the iCub manipulate them" (Sec. V-B):
  the opening is one ask episode per object, in the objects' order
  (``opening``), and from the next episode on the choice follows interest
  (``min_tries`` 0).  The text has no sweep of every (object, strategy)
  before interest is used, nor an initial interest; eq. 2 over fewer than
  delta competences is read as the shared learner reads it (0 with fewer
  than 2), so an option never tried waits for the random mode (p1) or for
  every tried one to stop progressing.
"""

from __future__ import annotations

import dataclasses as dc
from typing import ClassVar

from drake_curio.experiments.icub_toys.views import AREA_IN_IMAGE
from drake_curio.learning.recognition import Recognizer, RecognizerConfig
from drake_curio.learning.strategies import STRATEGIES as REGISTERED
from drake_curio.learning.strategies import Preset, RandomPolicy, register_strategy
from drake_curio.learning.sgim import LearnerConfig

STRATEGIES = ("push", "take-lift-drop", "ask")
"""Seed 000 Sec. V-B's three strategies; ``ask`` the social one."""


def _strategy(strategy_name: str) -> type:
    """A strategy of seed 000: a goal (the object) and a uniform policy per trial."""
    return type(strategy_name.title().replace("-", ""), (RandomPolicy,), {"name": strategy_name, "needs_goal": True})


for _name in STRATEGIES:
    if _name not in REGISTERED:
        register_strategy(_strategy(_name))

PRESETS = {
    "sgim-acts": Preset("sgim-acts", STRATEGIES, "greatest-interest",
                        "SGIM-ACTS: the object and the strategy of greatest competence progress / cost (seed 000)"),
    "random": Preset("random", STRATEGIES, "random-goal", "a random object and a random strategy per episode (seed 000)"),
}


@dc.dataclass(frozen=True)
class IcubToysLearnerConfig(LearnerConfig):
    """Seed 000's learner; values the source does not give are ours:
    ``executions_per_goal`` 2 trials per episode, ``window`` delta = 6
    competences per (object, strategy), ``p_random`` p1 = 0.1, the costs
    kappa push 1, take-lift-drop 1.5, ask 3 (the caregiver's effort counted
    highest), and the recogniser's configuration; the opening and
    ``min_tries`` are the source's protocol (module docstring)."""

    presets: ClassVar[dict[str, Preset]] = PRESETS
    algorithm: str = "sgim-acts"
    executions_per_goal: int = 2
    window: int = 6
    costs: tuple[tuple[str, float], ...] = (("push", 1.0), ("take-lift-drop", 1.5), ("ask", 3.0))
    min_tries: int = 0
    opening: str = "ask"
    recognizer: RecognizerConfig = RecognizerConfig(area=AREA_IN_IMAGE)
    """The recogniser, looking for proto-objects in the manipulation area of the image."""


class RecognitionModel:
    """The learner's task model of the objects (:class:`~drake_curio.learning.sgim.TaskModel`):
    the recogniser.  ``observe(goal, view)`` recognises the view, computes
    gamma for the goal object, then learns the view under that label (the
    robot knows which object it manipulates: Sec. V-B); no object in view:
    gamma = c1 and nothing reached.  ``last`` is the latest
    :class:`~drake_curio.learning.recognition.Recognition`, also left on the
    view (``recognition``) for the log."""

    def __init__(self, config: RecognizerConfig):
        self.recognizer = Recognizer(config)
        self.last = None

    def observe(self, goal, view):
        seen = None if view is None else self.recognizer.observe(view.colour, view.depth, goal)
        if seen is None:
            self.last = None
            return self.recognizer.config.c1, None
        self.last, gamma = seen
        view.recognition = self.last
        return gamma, goal

    def state(self):
        return self.recognizer.state()

    def restore(self, values, arrays) -> None:
        self.recognizer.restore(values, arrays)
        self.last = None
