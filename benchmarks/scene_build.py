"""Time to build each scene's station, to render its first image, and the
real-time factor of holding the home pose (2 s at the scene's 1 ms step).

    python benchmarks/scene_build.py
"""

import time

from pydrake.systems.analysis import Simulator

from drake_curio.scenes.scenario import scene_names
from drake_curio.scenes.viewing import hold_home, snapshot


def main() -> None:
    print(f"{'scene':14s} {'build s':>8s} {'first image s':>14s} {'real-time factor':>17s}")
    for scene in scene_names():
        start = time.perf_counter()
        held = hold_home(scene)
        built = time.perf_counter() - start
        shot = snapshot(held, held.station.cameras[0])
        simulator = Simulator(held.diagram)
        start = time.perf_counter()
        simulator.AdvanceTo(2.0)
        factor = 2.0 / (time.perf_counter() - start)
        print(f"{scene:14s} {built:8.2f} {shot.seconds_to_render:14.3f} {factor:17.2f}")


if __name__ == "__main__":
    main()
