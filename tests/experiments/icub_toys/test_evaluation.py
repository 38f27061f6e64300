"""Seed 000's evaluation database and measures (Sec. V-C)."""

import numpy as np
import pytest

from drake_curio.experiments.icub_toys.evaluation import (DATA, IMAGES_PER_TOY, EvaluationSet, draw_poses, f_measures,
                                                          load_poses)
from drake_curio.experiments.icub_toys.views import AREA, AREA_IN_IMAGE, TOYS
from drake_curio.experiments.icub_toys.world import PLAIN_WORLD, SIDES, IcubToysConfig, IcubToysWorld
from drake_curio.learning.recognition import Recognizer, RecognizerConfig


def test_the_f_measure_is_the_harmonic_mean_of_precision_and_recall():
    truth = ["dog", "dog", "dog", "ball", "ball", "car"]
    predicted = ["dog", "dog", "ball", "ball", None, "ball"]
    scores = f_measures(truth, predicted, ("dog", "ball", "car"))
    # dog: precision 1, recall 2/3; ball: precision 1/3, recall 1/2; car: never right
    assert scores == pytest.approx({"dog": 0.8, "ball": 0.4, "car": 0.0})
    assert f_measures(["dog"], ["dog"], ("dog", "bear")) == {"dog": 1.0, "bear": 0.0}


def test_the_stored_database_is_the_drawn_one_inside_the_manipulation_area():
    poses = load_poses(DATA)
    drawn = draw_poses()
    (x0, x1), (y0, y1) = AREA
    for toy in TOYS:
        assert poses[toy].shape == (IMAGES_PER_TOY, 4) and set(poses[toy][:, 3]) == set(range(len(SIDES)))
        np.testing.assert_allclose(poses[toy], drawn[toy])
        assert np.all((x0 <= poses[toy][:, 0]) & (poses[toy][:, 0] <= x1) & (y0 <= poses[toy][:, 1])
                      & (poses[toy][:, 1] <= y1))


def test_a_trained_recogniser_scores_on_rendered_views_and_learns_nothing_from_them():
    """Trained on four views of each toy as the unbiased caregiver shows
    them (random sides), the recogniser names most of 20 new views, each
    toy put down on a side and simulated to rest (the plain world's exact images)."""
    world = IcubToysWorld(IcubToysConfig(**PLAIN_WORLD))
    recognizer = Recognizer(RecognizerConfig(area=AREA_IN_IMAGE))
    fresh = EvaluationSet(recognizer, world, {toy: np.asarray(draw_poses(4, seed=5)[toy]) for toy in TOYS})
    before = fresh.evaluate(recognizer)
    assert before["correct"] == 0 and all(before[f"f_{toy}"] == 0 for toy in TOYS)
    for _ in range(4):
        for toy in TOYS:
            recognizer.observe(*world.show(toy), toy)
    known = (len(recognizer.views), len(recognizer.mid_words))
    after = fresh.evaluate(recognizer)
    assert after["correct"] >= 17, after  # 19 when written
    assert (len(recognizer.views), len(recognizer.mid_words)) == known


def test_the_database_cache_round_trips_and_is_used_instead_of_rendering(tmp_path, monkeypatch):
    from drake_curio.experiments.icub_toys import evaluation, world
    from drake_curio.experiments.icub_toys.world import IcubToysConfig

    rng = np.random.default_rng(0)
    found = EvaluationSet.__new__(EvaluationSet)
    found.truth = ["dog", "ball", "car"]
    kinds = ["k", "c", "k", "c", "c"]
    features = [rng.normal(size=128).astype(np.float32) if k == "k" else rng.uniform(size=3) for k in kinds]
    found.elements = [(rng.uniform(size=(5, 2)), kinds, features), None, (rng.uniform(size=(1, 2)), ["c"], [features[1]])]
    path = tmp_path / "db.npz"
    path.write_bytes(found.to_bytes())
    back = EvaluationSet.from_file(path)
    assert back.truth == found.truth and back.elements[1] is None
    for mine, theirs in zip(found.elements[::2], back.elements[::2]):
        np.testing.assert_allclose(theirs[0], mine[0])
        assert theirs[1] == mine[1]
        for a, b in zip(mine[2], theirs[2]):
            np.testing.assert_allclose(b, a)
    monkeypatch.setenv("DRAKE_CURIO_CACHE", str(tmp_path))
    config, recognizer = IcubToysConfig(database=1), Recognizer()
    (tmp_path / f"icub-toys-evaluation-{evaluation.cache_key(recognizer.config, config)}.npz").write_bytes(found.to_bytes())

    def no_rendering(*args, **kwargs):
        raise AssertionError("the cached database was rendered again")

    monkeypatch.setattr(world, "IcubToysWorld", no_rendering)
    assert evaluation.evaluation_set(recognizer, config).truth == found.truth
    other = evaluation.cache_key(recognizer.config, IcubToysConfig(database=2))
    assert other != evaluation.cache_key(recognizer.config, config)
    assert evaluation.cache_key(RecognizerConfig(novelty=0.9), config) == evaluation.cache_key(recognizer.config, config)
    assert evaluation.cache_key(RecognizerConfig(keypoints=50), config) != evaluation.cache_key(recognizer.config, config)
