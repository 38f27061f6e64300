"""docs/results/figures/icub_toys_toys.png: each toy of the plain and the
textured set as the overhead camera sees it in the middle of the
manipulation area, upright at two turns and turned over (side 1), cropped
to the area.

    python docs/results/icub_toys_picture.py
"""

from pathlib import Path

import numpy as np

from drake_curio.experiments.icub_toys.toy_models import write_png
from drake_curio.experiments.icub_toys.views import AREA, TOY_SETS, TOYS
from drake_curio.experiments.icub_toys.world import IcubToysConfig, IcubToysWorld

OUT = Path(__file__).parent / "figures" / "icub_toys_toys.png"


def main() -> None:
    (x0, x1), (y0, y1) = AREA
    rows = []
    for toys in TOY_SETS:
        world = IcubToysWorld(IcubToysConfig(toys=toys))
        for toy in TOYS:
            views = [world.show(toy, ((x0 + x1) / 2, (y0 + y1) / 2, yaw, side))[0][150:370, 200:440]
                     for yaw, side in ((0.3, 0), (1.9, 0), (0.3, 1))]
            rows.append(np.concatenate(views, axis=1))
    columns = [np.concatenate(rows[k * len(TOYS):(k + 1) * len(TOYS)], axis=0) for k in range(len(TOY_SETS))]
    write_png(OUT, np.concatenate([columns[0], np.full((columns[0].shape[0], 12, 3), 255, np.uint8), columns[1]], 1))
    print(OUT)


if __name__ == "__main__":
    main()
