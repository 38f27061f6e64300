"""The iCub-cup world of seed 002 with its perception: RoadmapController ->
icub-cup station (eye cameras) -> EyeObservation -> SlowFeatureSystem, and
the Experimenter watching the cup.

    python diagrams/icub_cup_world.py [--out out/diagrams]
"""

from _common import arguments, write_graphviz

from drake_curio.experiments.icub_cup.perception import perception_module
from drake_curio.experiments.icub_cup.world import IcubCupConfig, build_icub_cup

if __name__ == "__main__":
    args = arguments("Draw the iCub-cup world Diagram with its SlowFeatureSystem.")
    config = IcubCupConfig()
    world = build_icub_cup(config, perception_module(config, 50))
    print(write_graphviz(world.diagram, args.out, "icub_cup_world", max_depth=2))
