"""Build the `icub-toys` station, draw its Diagram (Graphviz), optionally open Meshcat.

    python diagrams/icub_toys.py [--out out/diagrams] [--meshcat]
"""

from _common import arguments, show, write_graphviz

from drake_curio.scenes.viewing import hold_home

if __name__ == "__main__":
    args = arguments(__doc__.splitlines()[0])
    held = hold_home("icub-toys")
    print(write_graphviz(held.diagram, args.out, "icub-toys"))
    if args.meshcat:
        show("icub-toys")
