"""The in-simulator learning loop of seed 001: CuriosityController -> DMP source
-> poppy-tablet station -> tablet sensor -> CuriosityController.

    python diagrams/curious_poppy.py [--out out/diagrams]
"""

from _common import arguments, write_graphviz

from drake_curio.experiments.poppy_tablet.world import PoppyTabletConfig, build_curious_poppy
from drake_curio.learning.sgim import Learner, LearnerConfig
from drake_curio.experiments.poppy_tablet.tablet import TASK_SPACES
from drake_curio.experiments.poppy_tablet.experiment import load_teacher

if __name__ == "__main__":
    args = arguments("Draw the curious-Poppy learning loop Diagram.")
    learner = Learner(LearnerConfig(algorithm="sgim-actscl"), 37, TASK_SPACES, load_teacher())
    diagram, _, _ = build_curious_poppy(learner, PoppyTabletConfig(mode="dynamic"))
    print(write_graphviz(diagram, args.out, "curious_poppy", max_depth=3))
