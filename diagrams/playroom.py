"""The IAC loop of seed 004 as one Diagram: the playroom with the living toy
(station with the mobile robot's and the toy's PD actuation, MoveCommand,
LivingToy, InfraredSensor) and the IAC agent in a StepwiseController, its
sensation d, its motor (delta x, delta y, f).

    python diagrams/playroom.py [--out out/diagrams]
"""

from _common import arguments, write_graphviz

from drake_curio.experiments import get
from drake_curio.experiments.playroom.world import PlayroomConfig, build_playroom
from drake_curio.learning.iac import IacConfig

if __name__ == "__main__":
    args = arguments("Draw the IAC loop in the playroom with the living toy.")
    config = PlayroomConfig()
    agent = get("playroom-toy").make_learner(config, IacConfig(), seed=0)
    world = build_playroom(config, living=True, agent=agent)
    print(write_graphviz(world.diagram, args.out, "playroom", max_depth=2))
