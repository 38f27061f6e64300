"""Build the `poppy-tablet` station, draw its Diagram (Graphviz), optionally open Meshcat.

    python diagrams/poppy_tablet.py [--out out/diagrams] [--meshcat]
"""

from _common import arguments, show, write_graphviz

from drake_curio.scenes.viewing import hold_home

if __name__ == "__main__":
    args = arguments(__doc__.splitlines()[0])
    held = hold_home("poppy-tablet")
    print(write_graphviz(held.diagram, args.out, "poppy-tablet"))
    if args.meshcat:
        show("poppy-tablet")
