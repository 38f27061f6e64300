"""Seed 003's five learners as presets of the shared learner
(:mod:`drake_curio.learning.sgim`, Sec. IV-B):

``random``       actions drawn uniformly in A;
``saggriac``     SAGG-RIAC (Sec. III-A): goals by the interest of eq. 1 over
                 the zeta most recent goals of a region (``window``), reached
                 by Goal-Directed Action Optimisation (Sec. III-B.2: with
                 probability ``p_global`` a random action, otherwise
                 Nelder-Mead on a locally weighted linear model with a
                 Gaussian kernel around the nearest stored action);
``imitation``    every demonstration shown is repeated as a_d + a_rand
                 until the next one (``last-demonstration``);
``observation``  never acts: stores each demonstration's (a_d, y_d) when
                 it is shown, nothing else;
``sgim-d``       Alg. II.1: SAGG-RIAC, and after each demonstration a
                 short social episode imitating it (``executions_per_goal``
                 actions), then autonomous again; its memory and its
                 region tree hold both, and a region's interest counts the
                 goals of both (``pooled``).

The teacher (:func:`~drake_curio.experiments.fishing_rod.experiment.load_teacher`)
demonstrates every 30 actions from the first (Sec. IV-B, Fig. 4), choosing
a tile of Y among those the learner has explored least (Sec. IV-C.2); only
the three social learners see it.
"""

from __future__ import annotations

import dataclasses as dc
from typing import ClassVar

from drake_curio.learning.sgim import LearnerConfig
from drake_curio.learning.strategies import Preset

PRESETS = {
    preset.name: preset
    for preset in (
        Preset("random", ("random",), "none", "Random: actions drawn uniformly in A"),
        Preset("saggriac", ("autonomous",), "interest", "SAGG-RIAC: goals by competence progress (eq. 1), Nelder-Mead"),
        Preset("imitation", ("imitation",), "last-demonstration", "Imitation: a_d + a_rand until the next demonstration"),
        Preset("observation", ("observation",), "last-demonstration",
               "Observation: never acts, learns from the demonstrations only", social="observation"),
        Preset("sgim-d", ("autonomous",), "interest", "SGIM-D: SAGG-RIAC, imitating each demonstration briefly",
               pooled=True),
    )
}
SOCIAL = ("imitation", "observation", "sgim-d")
"""The presets that see the teacher."""
SCHEDULE = 30
"""Actions between two demonstrations (seed 003 Sec. IV-B)."""


@dc.dataclass(frozen=True)
class FishingLearnerConfig(LearnerConfig):
    """Seed 003's learners; what the source does not give is ours:
    ``executions_per_goal`` 5 (a goal's Goal-Directed Action Optimisation,
    and SGIM-D's imitation after a demonstration, last 5 actions: 1/6 of
    the 30 between demonstrations), ``window`` zeta = 20 goals,
    ``optimiser`` Nelder-Mead (the source's), ``imitation_std`` 0.02 (a_rand
    per coordinate of A)."""

    presets: ClassVar[dict[str, Preset]] = PRESETS
    algorithm: str = "sgim-d"
    optimiser: str = "nelder-mead"
