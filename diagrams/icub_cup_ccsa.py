"""The CCSA loop of seed 002 as one Diagram: the iCub-cup world (roadmap
controller, station with the eye cameras, experimenter, eye observation)
with the CCSA agent in a StepwiseController, its sensation [s^Phi, 0,
observation], its motor the roadmap's action.

    python diagrams/icub_cup_ccsa.py [--out out/diagrams]
"""

from _common import arguments, write_graphviz

from drake_curio.experiments import get
from drake_curio.experiments.icub_cup.experiment import CcsaLearnerConfig
from drake_curio.experiments.icub_cup.world import IcubCupConfig, build_icub_cup

if __name__ == "__main__":
    args = arguments("Draw the CCSA loop on the iCub-cup world.")
    config = IcubCupConfig()
    agent = get("icub-cup").make_learner(config, CcsaLearnerConfig(), seed=0)
    world = build_icub_cup(config, agent=agent)
    print(write_graphviz(world.diagram, args.out, "icub_cup_ccsa", max_depth=2))
