"""The IncSFA-ROC abstraction module (seed 002 Fig. 5 (b))."""

import numpy as np

from drake_curio.learning.abstraction import AbstractionModule
from drake_curio.learning.roc import RocEstimator
from drake_curio.learning.sfa import IncSFA


def step_stream(n: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    A, B = rng.normal(size=8), rng.normal(size=8)
    level = (np.arange(n) // 25) % 2
    return np.where(level[:, None] == 0, A, B) + 0.01 * rng.normal(size=(n, 8))


def test_roc_starts_after_the_warmup_so_its_centres_are_the_learnt_levels():
    """Two levels in turn: after warm-up the ROC centres sit at the slow
    feature's two values (about +-1) and a frozen module's error on fresh
    samples of the stream is small; with no warm-up an early output keeps a
    centre far out and that error is about 1."""
    X = step_stream(900)
    errors = {}
    for warmup in (200, 0):
        module = AbstractionModule(IncSFA(whitening_components=4, random_state=0), RocEstimator(1, 1), warmup=warmup)
        for x in X[:600]:
            module.step(x, 0, True)
        centres = module.roc.nodes[0].centres[:, 0]
        errors[warmup] = np.mean([module.step(x, 0, False) for x in X[600:]])
        if warmup:
            assert np.all(np.abs(centres) < 1.3) and centres.max() > 0.8 and centres.min() < -0.8
            assert module.sfa.n_samples_seen_ == 600  # estimating learns nothing
    assert errors[200] < 0.1 < 0.5 < errors[0]
