"""Seed 000 Sec. V-C's evaluation: "an image database, made up of 64 images
of each object in different positions and orientations built independently
from the learning process", classified by the frozen recogniser.

The database is stored as poses (``data/evaluation_poses.json``: per toy,
64 (x, y, yaw, side) drawn uniformly in the manipulation area and among the
caregiver's ``SIDES`` by a generator of its own, seed 64), and rendered
when it is first needed: each toy is put down as the caregiver does and
simulated to rest (:class:`~.world.IcubToysWorld`), so the images are a
function of the scene and the poses.

``python -m drake_curio.experiments.icub_toys.evaluation`` writes the file again.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from drake_curio.experiments.icub_toys.views import AREA, TOYS

DATA = Path(__file__).resolve().parent / "data" / "evaluation_poses.json"
IMAGES_PER_TOY = 64
SEED = 64


def draw_poses(n: int = IMAGES_PER_TOY, seed: int = SEED) -> dict[str, list[list[float]]]:
    from drake_curio.experiments.icub_toys.world import SIDES

    rng = np.random.default_rng(seed)
    (x0, x1), (y0, y1) = AREA
    return {toy: np.round(np.c_[rng.uniform(x0, x1, n), rng.uniform(y0, y1, n), rng.uniform(-np.pi, np.pi, n),
                                rng.integers(len(SIDES), size=n)], 6).tolist() for toy in TOYS}


def load_poses(path: Path = DATA) -> dict[str, np.ndarray]:
    data = json.loads(Path(path).read_text())
    if sorted(data) != sorted(TOYS):
        raise ValueError(f"{path}: the poses of {sorted(data)}, not of the toys {sorted(TOYS)}")
    return {toy: np.asarray(data[toy], dtype=float).reshape(-1, 4) for toy in TOYS}


def f_measures(truth, predicted, labels=TOYS) -> dict[str, float]:
    """Per label, the harmonic mean of precision and recall of ``predicted``
    against ``truth`` (0 where the label was never predicted right); a
    prediction of None counts against recall only."""
    truth, predicted = list(truth), list(predicted)
    out = {}
    for label in labels:
        hits = sum(t == p == label for t, p in zip(truth, predicted))
        claimed, actual = sum(p == label for p in predicted), sum(t == label for t in truth)
        precision = hits / claimed if claimed else 0.0
        recall = hits / actual if actual else 0.0
        out[label] = 2 * precision * recall / (precision + recall) if hits else 0.0
    return out


class EvaluationSet:
    """The database's views as the recogniser's elements (features before
    quantisation: they do not depend on what was learnt), computed once."""

    def __init__(self, recognizer, world=None, poses: dict[str, np.ndarray] | None = None):
        from drake_curio.experiments.icub_toys.world import IcubToysWorld

        world = world or IcubToysWorld()
        poses = load_poses() if poses is None else poses
        self.truth, self.elements = [], []
        for toy in TOYS:
            for x, y, yaw, side in poses[toy]:
                self.truth.append(toy)
                self.elements.append(recognizer.elements(*world.show(toy, (x, y, yaw, int(side)))))

    def evaluate(self, recognizer) -> dict[str, float]:
        """``correct`` (views recognised as their toy) and ``f_<toy>``; the
        recogniser learns nothing."""
        predicted = [None if e is None else recognizer.recognise(recognizer.bag(e, grow=False)).b_m1
                     for e in self.elements]
        scores = f_measures(self.truth, predicted)
        return {"correct": float(sum(t == p for t, p in zip(self.truth, predicted))),
                **{f"f_{toy}": scores[toy] for toy in TOYS}}


if __name__ == "__main__":
    DATA.parent.mkdir(exist_ok=True)
    DATA.write_text(json.dumps(draw_poses(), indent=0) + "\n")
    print(f"{DATA}: {IMAGES_PER_TOY} poses for each of {', '.join(TOYS)}")
