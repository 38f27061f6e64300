"""The fishing world of seed 003: TrajectorySource (via-point movement) ->
fishing-rod station (the arm's PD actuators, the line's passive joints).

    python diagrams/fishing_rod.py [--out out/diagrams]
"""

from _common import arguments, write_graphviz

from drake_curio.experiments.fishing_rod.world import build_fishing_rod

if __name__ == "__main__":
    args = arguments("Draw the fishing-rod world Diagram.")
    diagram, _, _ = build_fishing_rod()
    print(write_graphviz(diagram, args.out, "fishing_rod", max_depth=2))
