import numpy as np
import pytest

from drake_curio.experiments.poppy_tablet.tablet import (
    NO_TOUCH,
    TASK_SPACES,
    ActiveArea,
    Outcome,
    TabletNoise,
    agreement,
    outcome_of,
    stroke_numbers,
    touching,
)

AREA = ActiveArea()


def test_stroke_numbers_count_touch_onsets():
    touched = np.array([0, 1, 1, 0, 0, 1, 0, 1, 1], dtype=bool)
    assert list(stroke_numbers(touched)) == [0, 0, 1, 2, 2]
    assert stroke_numbers(np.zeros(4, dtype=bool)).size == 0


def test_touching_needs_the_ball_on_the_surface_inside_the_area():
    tips = np.array([[0.1, 0.05, 0.004], [0.1, 0.05, 0.0041], [0.1, 0.05, -0.01], [0.3, 0.05, 0.0], [0.1, -0.001, 0.0]])
    assert list(touching(tips, AREA, 0.004)) == [True, False, True, False, False]


def test_task_space_vectors_are_nested():
    outcome = outcome_of([[0.0, 0.0], [0.217, 0.136]], [0, 0], AREA)
    assert outcome.task("omega1").tolist() == [0.0, 0.0]
    assert outcome.task("omega2").tolist() == [0.0, 0.0, 1.0, 1.0]
    np.testing.assert_allclose(outcome.task("omega3"), [0, 0, 1, 1, 1])
    assert {space: outcome.task(space).size for space in TASK_SPACES} == TASK_SPACES
    with pytest.raises(ValueError, match="omega4"):
        outcome.task("omega4")


def test_long_drawings_saturate_and_json_round_trips():
    zigzag = [[0.0, 0.0], [0.217, 0.136]] * 3
    outcome = outcome_of(zigzag, [0] * 6, AREA)
    assert outcome.length == 1.0
    again = Outcome.from_json(outcome.to_json())
    np.testing.assert_allclose(again.points, outcome.points)
    assert again.length == outcome.length
    assert NO_TOUCH.to_json()["omega1"] is None and not Outcome.from_json(NO_TOUCH.to_json()).touched


def test_noise_is_seeded():
    noise = TabletNoise(execution_std=0.002)
    a, b = noise.tip_offset(np.random.default_rng(3)), noise.tip_offset(np.random.default_rng(3))
    np.testing.assert_array_equal(a, b)
    assert a.shape == (3,) and np.all(a != 0)
    assert np.all(TabletNoise(0.0).tip_offset(np.random.default_rng(0)) == 0)
    with pytest.raises(ValueError, match="execution_std"):
        TabletNoise(execution_std=-1.0)


def test_agreement_compares_touches_and_where_both_touch_the_points_and_lengths_in_metres():
    line = outcome_of([[0.0, 0.0], [0.1, 0.0]], [0, 0], AREA)
    shifted = outcome_of([[0.0, 0.03], [0.1, 0.04]], [0, 0], AREA)
    tap = outcome_of([[0.05, 0.05]], [0], AREA)
    found = agreement([line, tap, NO_TOUCH], [shifted, NO_TOUCH, NO_TOUCH], AREA)
    assert found.touch == pytest.approx(2 / 3) and found.both == 1
    np.testing.assert_allclose([found.start[0], found.end[0]], [0.03, 0.04])
    assert found.length[0] == pytest.approx(abs(line.length - shifted.length)) and found.length[0] > 0
    with pytest.raises(ValueError):
        agreement([line], [line, tap], AREA)
