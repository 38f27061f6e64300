"""The stored teacher and evaluation sets of seed 001 (drake_curio/data)."""

import numpy as np
import pytest

from drake_curio.experiments.poppy_tablet import datasets as data
from drake_curio.experiments.poppy_tablet.world import PoppyTablet, PoppyTabletConfig
from drake_curio.experiments.poppy_tablet.tablet import Outcome


@pytest.fixture(scope="module")
def teacher():
    return data.load(data.TEACHER_FILE)


def test_the_teacher_holds_24_taps_spread_over_the_tablet(teacher):
    demos = teacher["demonstrations"]
    assert len(demos) == 24
    outcomes = [Outcome.from_json(d["outcome"]) for d in demos]
    assert all(o.touched for o in outcomes)
    starts = np.array([o.m_start for o in outcomes])
    ends = np.array([o.m_end for o in outcomes])
    assert np.abs(starts - ends).max() < 0.03  # taps: M_start = M_end up to a little slide
    # From the rest pose 13-17 of each demonstration's 30 DMP weights are
    # clipped to the policy space's range (datasets.py), so the taps land
    # near their targets, not on them; they still spread over the tablet.
    deviation = np.linalg.norm(starts - np.array([d["target"] for d in demos]), axis=1)
    assert np.median(deviation) < 0.1 and deviation.max() < 0.5
    assert np.ptp(starts[:, 0]) > 0.7 and np.ptp(starts[:, 1]) > 0.6


def test_the_stored_teacher_is_what_the_generator_makes(teacher):
    again = data.make_teacher(teacher["seed"])
    np.testing.assert_allclose([d["theta"] for d in again["demonstrations"]],
                               [d["theta"] for d in teacher["demonstrations"]], atol=1e-6)


def test_the_learner_re_executing_a_demonstration_lands_near_but_not_on_it(teacher):
    learner = PoppyTablet(PoppyTabletConfig(mode="kinematic", noise=None))
    shifts = []
    for demo in teacher["demonstrations"]:
        repeated = learner.execute(demo["theta"])
        if repeated.touched:
            shifts.append(np.linalg.norm(repeated.m_start - Outcome.from_json(demo["outcome"]).m_start))
    print(f"correspondence shift (normalised): mean {np.mean(shifts):.3f}, max {np.max(shifts):.3f}, {len(shifts)}/24 touch")
    assert len(shifts) >= 20
    assert 0.01 < np.mean(shifts) < 0.15


def test_the_evaluation_sets(teacher):
    evaluation = data.load(data.EVALUATION_FILE)
    sizes = {space: np.asarray(evaluation[space]).shape for space in ("omega1", "omega2", "omega3")}
    assert sizes == {"omega1": (441, 2), "omega2": (625, 4), "omega3": (625, 5)}
    omega2, omega3 = np.asarray(evaluation["omega2"]), np.asarray(evaluation["omega3"])
    np.testing.assert_array_equal(omega3[:, :4], omega2)
    assert omega3[:, 4].min() > 0 and omega3[:, 4].max() <= 1
    assert np.all((np.asarray(evaluation["omega1"]) >= 0) & (np.asarray(evaluation["omega1"]) <= 1))
    data.check_disjoint(evaluation, teacher)
    demonstrated = Outcome.from_json(teacher["demonstrations"][0]["outcome"]).task("omega1").tolist()
    spoiled = dict(evaluation, omega1=evaluation["omega1"] + [demonstrated])
    with pytest.raises(ValueError, match="omega1 contains"):
        data.check_disjoint(spoiled, teacher)
