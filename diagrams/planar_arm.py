"""The `planar-arm` station: `python diagrams/planar_arm.py [--out out/diagrams] [--meshcat]`."""

from _common import main

if __name__ == "__main__":
    main("planar-arm")
