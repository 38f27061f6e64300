"""The `poppy-tablet` station: `python diagrams/poppy_tablet.py [--out out/diagrams] [--meshcat]`."""

from _common import main

if __name__ == "__main__":
    main("poppy-tablet")
