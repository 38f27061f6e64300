"""The `icub-cup` station: `python diagrams/icub_cup.py [--out out/diagrams] [--meshcat]`."""

from _common import main

if __name__ == "__main__":
    main("icub-cup")
