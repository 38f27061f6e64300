"""The `icub-toys` station: `python diagrams/icub_toys.py [--out out/diagrams] [--meshcat]`."""

from _common import main

if __name__ == "__main__":
    main("icub-toys")
