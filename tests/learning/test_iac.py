"""IAC's measures (seed 004 Secs. 2.2.4-2.2.5) on hand-made data."""

import numpy as np
import pytest

from drake_curio.learning.iac import best_cut, learning_progress, split_cost


def test_split_cost_is_the_childrens_total_squared_deviation():
    left, right = np.array([[0.0], [2.0]]), np.array([[1.0, ], [1.0], [4.0]])
    # |G1| sigma(G1) = 2 * 1 = 2; |G2| sigma(G2) = 3 * ((1 - 2)^2 * 2 + 2^2) / 3 = 6
    assert split_cost(left, right) == pytest.approx(8.0)
    assert split_cost(np.zeros((0, 2)), np.array([[1.0, 1.0], [3.0, 1.0]])) == pytest.approx(2.0)


def test_the_variance_minimising_cut_is_found():
    """S(t + 1) steps from 0 to 5 where SM's dimension 2 passes 0.3; the other
    dimensions are noise.  On 20 exemplars, 400 random cuts cover every gap
    between observed values: the cut found is the exact one, on dimension 2
    between the last SM_2 below 0.3 and the first above.  On 300, it is a
    quasi-optimal cut near 0.3 (the source's word)."""
    rng = np.random.default_rng(0)
    for n, exact in ((20, True), (300, False)):
        sm = rng.uniform(size=(n, 4))
        targets = np.where(sm[:, [2]] < 0.3, 0.0, 5.0) + 0.05 * rng.normal(size=(n, 2))
        j, value, cost = best_cut(sm, targets, np.random.default_rng(1), samples=400)
        assert j == 2
        assert cost == pytest.approx(split_cost(targets[sm[:, 2] < value], targets[sm[:, 2] >= value]))
        assert cost < 0.05 * split_cost(targets, np.zeros((0, 2)))
        if exact:
            below, above = sm[sm[:, 2] < 0.3, 2].max(), sm[sm[:, 2] >= 0.3, 2].min()
            assert below < value <= above
        else:
            assert abs(value - 0.3) < 0.03


def test_every_cut_leaves_both_children_non_empty_and_constant_inputs_give_none():
    sm = np.array([[0.0, 1.0], [0.0, 2.0]])
    j, value, _ = best_cut(sm, np.array([[0.0], [1.0]]), np.random.default_rng(0), samples=50)
    assert j == 1 and 1.0 < value <= 2.0
    assert best_cut(np.ones((5, 3)), np.zeros((5, 1)), np.random.default_rng(0)) is None
    with pytest.raises(ValueError, match="as many SM rows as targets"):
        best_cut(np.ones((5, 3)), np.zeros((4, 1)), np.random.default_rng(0))


def test_learning_progress_of_a_falling_error_is_its_fall_over_tau():
    errors = 10.0 - 0.5 * np.arange(40)  # falls by 0.5 a step
    assert learning_progress(errors, tau=10, theta=4) == pytest.approx(5.0)
    assert learning_progress(errors[::-1], tau=10, theta=4) == pytest.approx(-5.0)  # rising error: negative
    assert learning_progress(np.full(40, 3.0), tau=10, theta=4) == 0.0
    # means over theta + 1 errors: a single outlier counts 1 / (theta + 1)
    spike = np.zeros(40)
    spike[-1] = 5.0
    assert learning_progress(spike, tau=10, theta=4) == pytest.approx(-1.0)
    assert learning_progress(errors[:14], tau=10, theta=4) == 0.0  # fewer than tau + theta + 1


def test_bad_windows_are_refused():
    with pytest.raises(ValueError, match="tau >= 1"):
        learning_progress([1.0] * 5, tau=0, theta=1)
