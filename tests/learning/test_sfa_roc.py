"""IncSFA and ROC (seed 002 Sec. 5.2) against known answers."""

import numpy as np
import pytest

from drake_curio.learning.roc import RobustOnlineClustering, RocEstimator
from drake_curio.learning.sfa import IncSFA


def batch_sfa(X: np.ndarray) -> np.ndarray:
    """The batch solution: whiten with the covariance's eigenvectors, then the
    slowest direction of the whitened derivative (the test's own solver)."""
    centred = X - X.mean(axis=0)
    eigenvalues, vectors = np.linalg.eigh(np.cov(centred.T))
    keep = eigenvalues > 1e-10 * eigenvalues.max()
    z = centred @ (vectors[:, keep] / np.sqrt(eigenvalues[keep]))
    _, minor = np.linalg.eigh(np.cov(np.diff(z, axis=0).T))
    return z @ minor[:, 0]


def correlation(a, b) -> float:
    return abs(float(np.corrcoef(a, b)[0, 1]))


def quadratic(X: np.ndarray) -> np.ndarray:
    columns = [X] + [(X[:, i] * X[:, j])[:, None] for i in range(X.shape[1]) for j in range(i, X.shape[1])]
    return np.hstack(columns)


def curve(sfa: IncSFA, X: np.ndarray, slow: np.ndarray, chunk: int) -> list[float]:
    """|r| of the first output with the slow source after each chunk of training."""
    values = []
    for start in range(0, len(X), chunk):
        sfa.partial_fit(X[start:start + chunk])
        values.append(correlation(sfa.transform(X)[:, 0], slow))
    return values


def test_the_classic_nonlinear_example_gives_the_slow_sine_after_4000_samples():
    """x1 = sin t + cos^2 11t, x2 = cos 11t, quadratic expansion: the slowest
    feature is sin t (Wiskott and Sejnowski's example, which IncSFA's paper uses)."""
    t = np.linspace(0, 40 * np.pi, 20_000)
    X = quadratic(np.c_[np.sin(t) + np.cos(11 * t) ** 2, np.cos(11 * t)])
    assert correlation(batch_sfa(X), np.sin(t)) > 0.99
    for dtype in ("float64", "float32"):
        values = curve(IncSFA(whitening_components=5, dtype=dtype, random_state=0), X, np.sin(t), 2000)
        assert values[1] > 0.9 and values[-1] > 0.99  # after 4000 and after 20 000 samples


def test_a_slow_sine_linearly_mixed_with_faster_ones_is_unmixed():
    rng = np.random.default_rng(1)
    t = np.linspace(0, 200 * np.pi, 10_000)  # 100 samples per period of the slow source
    sources = np.c_[np.sin(t), np.sin(7 * t + 1), np.sin(13 * t + 2), np.cos(17 * t)]
    X = sources @ rng.normal(size=(4, 4)) + 5.0
    assert correlation(batch_sfa(X), sources[:, 0]) > 0.99
    values = curve(IncSFA(whitening_components=4, random_state=0), X, sources[:, 0], 1000)
    assert values[1] > 0.9 and values[-1] > 0.99  # after 2000 and after 10 000 samples


def test_independent_sources_in_many_inputs_with_fewer_whitened_components():
    """Five sources (one slow) mixed into 40 inputs plus noise, whitened to 8
    components: the whitening finds the sources' subspace, MCA the slow one."""
    rng = np.random.default_rng(2)
    t = np.linspace(0, 200 * np.pi, 12_000)
    sources = np.c_[np.sin(t), np.sin(5 * t), np.sin(9 * t + 1), np.sign(np.sin(23 * t)), rng.normal(size=len(t))]
    X = sources @ rng.normal(size=(5, 40)) + 0.01 * rng.normal(size=(len(t), 40))
    sfa = IncSFA(whitening_components=8, random_state=0)
    values = curve(sfa, X, sources[:, 0], 1500)
    # While the eigenvalues settle the whitening keeps noise directions too (K_eff > 5): 4500 samples.
    assert values[2] > 0.98 and values[-1] > 0.98  # after 4500 and after 12 000 samples
    assert sfa.whitening_dimension_ <= 6  # 99 % of the variance lies in the five sources' directions


def test_the_whitening_learns_the_covariances_eigenvalues_and_whitens():
    rng = np.random.default_rng(3)
    basis, _ = np.linalg.qr(rng.normal(size=(30, 30)))
    variances = np.r_[10, 5, 3, 2, 1, 0.5, 0.1 * np.ones(24)]
    X = (rng.normal(size=(20_000, 30)) * np.sqrt(variances)) @ basis.T + 3.0
    sfa = IncSFA(whitening_components=6, amnesic=0.0, random_state=0).partial_fit(X)
    np.testing.assert_allclose(sfa.eigenvalues_, variances[:6], rtol=0.08)
    directions = sfa.pca_vectors_ / sfa.eigenvalues_[:, None]
    np.testing.assert_allclose(np.abs(np.sum(directions * basis[:, :6].T, axis=1)), 1.0, atol=0.01)
    z = np.array([sfa._whiten(x - sfa.mean_) for x in X[-4000:]])
    np.testing.assert_allclose(np.diag(np.cov(z.T)), 1.0, atol=0.1)
    # Off the diagonal a direction's error e is magnified by sqrt(lambda_i / lambda_j) (up to 4.5 here).
    np.testing.assert_allclose(np.cov(z.T), np.eye(6), atol=0.2)


def test_the_whitening_dimension_keeps_99_percent_of_the_variance():
    rng = np.random.default_rng(4)
    variances = np.r_[50.0, 30.0, 19.5, 0.2, 0.2, 0.1]  # the first three hold 99.5 %
    X = rng.normal(size=(10_000, 6)) * np.sqrt(variances)
    sfa = IncSFA(whitening_components=6, random_state=0).partial_fit(X)
    assert sfa.whitening_dimension_ == 3
    assert IncSFA(whitening_components=6, variance_kept=0.999, random_state=0).partial_fit(X).whitening_dimension_ > 3


def test_incsfa_is_deterministic_has_sklearn_parameters_and_refuses_bad_input():
    X = np.random.default_rng(5).normal(size=(300, 7))
    a = IncSFA(whitening_components=4, random_state=3).partial_fit(X)
    b = IncSFA(whitening_components=4, random_state=3)
    for row in X:
        b.partial_fit(row[None])
    np.testing.assert_allclose(a.transform(X), b.transform(X), atol=1e-9)
    assert a.get_params()["whitening_components"] == 4
    with pytest.raises(ValueError, match="features"):
        a.partial_fit(np.zeros((2, 8)))
    with pytest.raises(ValueError, match="NaN"):
        a.partial_fit(np.full((1, 7), np.nan))
    with pytest.raises(ValueError, match="n_components"):
        IncSFA(n_components=5, whitening_components=4).partial_fit(X)
    with pytest.raises(ValueError, match="not fitted"):
        IncSFA().transform(X)


def test_roc_finds_two_separated_clusters_and_its_error_is_small_inside_them():
    rng = np.random.default_rng(6)
    node = RobustOnlineClustering(1, max_clusters=3)
    for k in range(2000):
        node.update([(-1.0 if k % 50 < 25 else 1.0) + 0.05 * rng.normal()])
    centres = np.sort(node.centres[:, 0])
    assert len(node) == 3
    assert np.min(np.abs(centres + 1)) < 0.1 and np.min(np.abs(centres - 1)) < 0.1
    assert node.distance([-1.0]) < 0.1 and node.distance([1.0]) < 0.1 and node.distance([0.0]) > 0.5


def test_roc_tracks_a_cluster_that_moves():
    """A cluster travelling round a circle of radius 3: some centre stays on
    it all the way (the old centres stay where the cluster was)."""
    rng = np.random.default_rng(7)
    node = RobustOnlineClustering(2, max_clusters=3, amnesic=0.05)
    lags = []
    for k in range(3000):
        centre = np.array([np.cos(k / 500), np.sin(k / 500)]) * 3.0
        node.update(centre + 0.05 * rng.normal(size=2))
        lags.append(node.distance(centre))
    assert max(lags[10:]) < 0.3


def test_roc_merges_the_two_closest_weighted_by_their_counts_at_capacity():
    """By hand: 0 -> [0]; 10: the winner 0 moves half-way (its 2nd input),
    then a centre at 10 -> [5, 10]; 10.2 -> [5, 10.1, 10.2], counts [2, 2, 1];
    20: the winner 10.2 moves to 15.1 (count 2), the closest pair (10.1 and
    15.1, 5.0 apart against 5.1) merges into 12.6 (count 4), a centre at 20."""
    node = RobustOnlineClustering(1, max_clusters=3, amnesic=0.01)
    for y in (0.0, 10.0, 10.2):
        node.update([y])
    np.testing.assert_allclose(node.centres[:, 0], [5.0, 10.1, 10.2])
    np.testing.assert_allclose(node.counts, [2, 2, 1])
    node.update([20.0])
    np.testing.assert_allclose(node.centres[:, 0], [5.0, 12.6, 20.0])
    np.testing.assert_allclose(node.counts, [2, 4, 1])


def test_the_estimator_stores_an_error_per_node_and_sums_them():
    estimator = RocEstimator(n_states=3, dim=1, initial_error=1.0)
    assert estimator.error == 3.0
    estimator.update(0, [0.5])  # no centre yet: the error stays the initial one
    assert estimator.error == 3.0
    estimator.update(0, [0.7])
    assert estimator.errors[0] == pytest.approx(0.2) and estimator.error == pytest.approx(2.2)
    assert estimator.estimate(0, [1.7]) == pytest.approx(1.0) and estimator.error == pytest.approx(2.2)
    with pytest.raises(ValueError, match="state 3"):
        estimator.update(3, [0.0])


def test_a_heavy_winner_still_moves_at_the_amnesic_rate_and_merges_by_weight():
    """Centres 0 (1000 inputs), 10 and 20 (one each); input 1: the winner
    moves by max(1/1001, 0.05) of the gap, to 0.05; the pair whose merge
    adds least squared error is 10 and 20 (0.5 x 100 = 50 against 1001/1002
    x 99.0 = 98.9 for 0.05 and 10, though these are closer), merged into
    their count-weighted mean 15; a centre at 1."""
    node = RobustOnlineClustering(1, max_clusters=3, amnesic=0.05)
    node.centres, node.counts = np.array([[0.0], [10.0], [20.0]]), np.array([1000.0, 1.0, 1.0])
    node.update([1.0])
    np.testing.assert_allclose(node.centres[:, 0], [0.05, 15.0, 1.0])
    np.testing.assert_allclose(node.counts, [1001, 2, 1])
    node.centres, node.counts = np.array([[0.0], [10.0], [20.0]]), np.array([1000.0, 3.0, 1.0])
    node.update([-30.0])  # the winner to -1.5; then 10 (3 inputs) and 20 (1): 0.75 x 100 = 75, merged by weight
    np.testing.assert_allclose(node.centres[:, 0], [-1.5, 12.5, -30.0])


def test_a_stream_whose_variance_lies_in_one_direction_gives_that_direction_not_a_null_one():
    """Two patterns in turn (25 samples each) plus 1 % noise: 99 % of the
    variance lies along one direction, K_eff = 1 of 4, and the slow feature
    must be the step -- not one of the unused whitened dimensions, whose
    derivative is zero."""
    rng = np.random.default_rng(9)
    A, B = rng.normal(size=8), rng.normal(size=8)
    t = np.arange(3000)
    step = (t // 25) % 2
    X = np.where(step[:, None] == 0, A, B) + 0.01 * rng.normal(size=(3000, 8))
    sfa = IncSFA(whitening_components=4, random_state=0).partial_fit(X)
    assert sfa.whitening_dimension_ == 1
    y = sfa.transform(X)[:, 0]
    assert correlation(y, step) > 0.99 and y.std() > 0.5
