"""Seed 000's evaluation database and measures (Sec. V-C)."""

import numpy as np
import pytest

from drake_curio.experiments.icub_toys.evaluation import (DATA, IMAGES_PER_TOY, EvaluationSet, draw_poses, f_measures,
                                                          load_poses)
from drake_curio.experiments.icub_toys.views import AREA, AREA_IN_IMAGE, TOYS
from drake_curio.experiments.icub_toys.world import SIDES, IcubToysWorld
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
    toy put down on a side and simulated to rest."""
    world = IcubToysWorld()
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
