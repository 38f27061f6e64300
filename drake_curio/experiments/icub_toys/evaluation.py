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

The views' elements (what the recogniser extracts before quantising) depend
only on the poses, the scene, the world's physics and appearance settings
(every field of the world's configuration but its mode, seed and teacher:
the database's world has its own seed) and the recogniser's segmentation
and feature settings, so :func:`evaluation_set` keeps them in a cache file
(``$DRAKE_CURIO_CACHE``, else ``~/.cache/drake_curio``), named by the
SHA-256 of all of these and written atomically; an unreadable one is built
again.
"""

from __future__ import annotations

import dataclasses as dc
import hashlib
import io
import json
import os
from pathlib import Path

import numpy as np

from drake_curio.atomic import write_atomic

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

        from tqdm import tqdm

        world = world or IcubToysWorld()
        poses = load_poses() if poses is None else poses
        self.truth, self.elements = [], []
        views = [(toy, pose) for toy in TOYS for pose in poses[toy]]
        # a bar on stderr while the database renders (minutes), shown only on a terminal
        for toy, (x, y, yaw, side) in tqdm(views, desc="icub-toys evaluation database", unit="view", disable=None,
                                           leave=False):
            self.truth.append(toy)
            self.elements.append(recognizer.elements(*world.show(toy, (x, y, yaw, int(side)))))

    def to_bytes(self) -> bytes:
        """The set as one .npz (per view: positions, kinds, and the keypoint
        and colour descriptors in the order of the kinds)."""
        arrays = {"truth": np.array(self.truth)}
        for i, elements in enumerate(self.elements):
            if elements is None:
                continue
            positions, kinds, features = elements
            arrays[f"{i}.positions"] = positions
            arrays[f"{i}.kinds"] = np.array([k == "c" for k in kinds], dtype=bool)
            arrays[f"{i}.k"] = np.array([f for f, k in zip(features, kinds) if k == "k"], dtype=np.float32).reshape(-1, 128)
            arrays[f"{i}.c"] = np.array([f for f, k in zip(features, kinds) if k == "c"], dtype=float).reshape(-1, 3)
        buffer = io.BytesIO()
        np.savez(buffer, **arrays)
        return buffer.getvalue()

    @staticmethod
    def from_file(path: Path) -> "EvaluationSet":
        with np.load(path) as data:
            found = EvaluationSet.__new__(EvaluationSet)
            found.truth = [str(t) for t in data["truth"]]
            found.elements = []
            for i in range(len(found.truth)):
                if f"{i}.positions" not in data:
                    found.elements.append(None)
                    continue
                colour = data[f"{i}.kinds"]
                keypoints, colours = iter(data[f"{i}.k"]), iter(data[f"{i}.c"])
                features = [next(colours) if c else next(keypoints) for c in colour]
                found.elements.append((data[f"{i}.positions"], ["c" if c else "k" for c in colour], features))
        return found

    def evaluate(self, recognizer) -> dict[str, float]:
        """``correct`` (views recognised as their toy) and ``f_<toy>``; the
        recogniser learns nothing."""
        predicted = [None if e is None else recognizer.recognise(recognizer.bag(e, grow=False)).b_m1
                     for e in self.elements]
        scores = f_measures(self.truth, predicted)
        return {"correct": float(sum(t == p for t, p in zip(self.truth, predicted))),
                **{f"f_{toy}": scores[toy] for toy in TOYS}}


def cache_key(recognizer_config, world_config) -> str:
    """The SHA-256 of what the database's elements depend on (module docstring)."""
    from drake_curio.scenes.packages import models_dir

    digest = hashlib.sha256(DATA.read_bytes())
    settings = {k: v for k, v in dc.asdict(recognizer_config).items() if k not in ("novelty", "c1")}
    world = {k: v for k, v in dc.asdict(world_config).items() if k not in ("mode", "seed", "teacher")}
    digest.update(json.dumps([settings, world], sort_keys=True).encode())
    models = [path for path in sorted((models_dir() / "toys").rglob("*")) if path.is_file()]
    for path in models + sorted(models_dir().glob("**/icub[-_]toys*")):
        digest.update(str(path.relative_to(models_dir())).encode() + path.read_bytes())
    return digest.hexdigest()[:16]


def cache_dir() -> Path:
    return Path(os.environ.get("DRAKE_CURIO_CACHE", Path.home() / ".cache" / "drake_curio"))


def evaluation_set(recognizer, world_config) -> EvaluationSet:
    """The database for ``recognizer``'s settings: from the cache, or
    rendered (with a world of ``world_config``'s physics, the unbiased
    teacher's placement rule not used: the poses are the file's) and cached."""
    from drake_curio.experiments.icub_toys.world import IcubToysWorld

    path = cache_dir() / f"icub-toys-evaluation-{cache_key(recognizer.config, world_config)}.npz"
    if path.exists():
        try:
            return EvaluationSet.from_file(path)
        except (OSError, ValueError, KeyError, StopIteration):
            pass  # torn or foreign: built again
    poses = {toy: rows[: world_config.database] for toy, rows in load_poses().items()}
    found = EvaluationSet(recognizer, IcubToysWorld(dc.replace(world_config, seed=SEED)), poses)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(path, found.to_bytes())
    return found


if __name__ == "__main__":
    DATA.parent.mkdir(exist_ok=True)
    DATA.write_text(json.dumps(draw_poses(), indent=0) + "\n")
    print(f"{DATA}: {IMAGES_PER_TOY} poses for each of {', '.join(TOYS)}")
