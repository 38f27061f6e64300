"""SlowFeatureSystem (seed 002 Sec. 5.2) driven through FixValue."""

import copy

import numpy as np
import pytest
from pydrake.systems.analysis import Simulator

from drake_curio.learning.roc import RocEstimator
from drake_curio.learning.sfa import IncSFA
from drake_curio.systems.slow_feature import SlowFeatureSystem

H, W = 12, 16


def bar_stream(n: int, seed: int = 0):
    """Noisy 12 x 16 images; a bright vertical bar is there for 40 frames,
    gone for 40, and so on: the slow cause of the stream.  The pixel noise
    holds under 1 % of the variance, so the 99 % rule keeps the bar's three
    components (with more noise CCIPCA's whitening fails: docs/results/icub-cup.md)."""
    rng = np.random.default_rng(seed)
    present = (np.arange(n) // 40) % 2 == 1
    images = 0.02 * rng.uniform(size=(n, H, W))
    columns = 5 + rng.integers(0, 3, size=n)  # the bar jitters by up to two pixels
    for k in np.flatnonzero(present):
        images[k, :, columns[k]:columns[k] + 2] += 1.0
    return images.reshape(n, -1), present


def run(system, images, states, gates):
    simulator = Simulator(system)
    context = simulator.get_mutable_context()
    outputs = []
    for k, (x, s, g) in enumerate(zip(images, states, gates)):
        system.GetInputPort("observation").FixValue(context, x)
        system.GetInputPort("abstracted_state").FixValue(context, [s])
        system.GetInputPort("gate").FixValue(context, [g])
        simulator.AdvanceTo(k * system.period + 1e-9)
        outputs.append((system.GetOutputPort("slow_features").Eval(context)[0],
                        system.GetOutputPort("estimation_error").Eval(context)[0],
                        system.GetOutputPort("abstraction").Eval(context)[0]))
    return np.array(outputs), context


def test_a_bar_that_comes_and_goes_becomes_a_step_like_feature():
    images, present = bar_stream(2400)
    system = SlowFeatureSystem(H * W, n_states=1, period=0.1,
                               sfa=IncSFA(whitening_components=10, random_state=0))
    outputs, context = run(system, images, np.zeros(len(images)), np.ones(len(images)))
    assert system.module(context).sfa.whitening_dimension_ == 3
    late = slice(1600, None)
    y, sign = outputs[late, 0], outputs[late, 2]
    assert abs(np.corrcoef(y, present[late])[0, 1]) > 0.6  # the online output: its scale drifts as the model adapts
    agree = np.mean((sign > 0) == present[late])
    assert max(agree, 1 - agree) > 0.95  # the discretised feature tells bar from no bar
    assert set(np.unique(sign)) <= {-1.0, 1.0}


def test_the_gate_holds_the_module_and_the_error_follows_the_roc_node():
    images, _ = bar_stream(300)
    system = SlowFeatureSystem(H * W, n_states=2, period=0.1, sfa=IncSFA(whitening_components=6, random_state=0),
                               roc=RocEstimator(2, 1, initial_error=1.0))
    states = np.arange(300) % 2
    gates = np.r_[np.ones(200), np.zeros(100)]
    outputs, context = run(system, images, states, gates)
    module = system.module(context)
    assert module.sfa.n_samples_seen_ == 200  # nothing learnt with the gate closed
    assert sum(len(node) for node in module.roc.nodes) <= 6
    errors = module.roc.errors.copy()
    frozen = copy.deepcopy(module)
    assert np.array_equal(frozen.sfa.pca_vectors_, module.sfa.pca_vectors_)
    assert frozen.sfa.pca_vectors_ is not module.sfa.pca_vectors_
    # The last gated output: this node's error replaced by its estimate, the stored ones unchanged.
    last_state = int(states[-1])
    estimate = module.roc.estimate(last_state, [outputs[-1, 0]])
    assert outputs[-1, 1] == pytest.approx(errors.sum() - errors[last_state] + estimate)


def test_bad_abstracted_state_is_refused_in_one_line():
    system = SlowFeatureSystem(4, n_states=3, period=0.1, sfa=IncSFA(whitening_components=2, random_state=0))
    simulator = Simulator(system)
    context = simulator.get_mutable_context()
    system.GetInputPort("observation").FixValue(context, np.ones(4))
    system.GetInputPort("abstracted_state").FixValue(context, [3])
    system.GetInputPort("gate").FixValue(context, [1])
    with pytest.raises(ValueError, match="abstracted_state=3.0; must be an integer in 0..2"):
        simulator.AdvanceTo(0.0)
    with pytest.raises(ValueError, match="ROC estimator has 2 nodes"):
        SlowFeatureSystem(4, n_states=3, period=0.1, roc=RocEstimator(2, 1))
