"""CCSA (seed 002 Sec. 5) on a grid world whose observations show only the cup."""

import copy
import json
import sys
from pathlib import Path

import numpy as np
import pytest

from drake_curio.learning.abstraction import ModuleFactory
from drake_curio.learning.ccsa import CcsaAgent, CcsaConfig, CcsaStepwise
from drake_curio.learning.misfa import MisfaConfig
from drake_curio.learning.options import biased_initial_reward
from drake_curio.learning.snapshot import rebuild, snapshot

sys.path.insert(0, str(Path(__file__).parent))
from test_options import CUP, MOVES, SIZE, CupGrid  # noqa: E402


def observation(world, rng, A, B):
    """What the camera shows: one pattern with the cup upright, another toppled, 1 % noise."""
    return (B if world.toppled else A) + 0.01 * rng.normal(size=A.size)


def run(steps: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    A, B = rng.normal(size=8), rng.normal(size=8)
    world = CupGrid(seed)
    agent = CcsaAgent(SIZE * SIZE, len(MOVES), ModuleFactory(SIZE * SIZE, whitening_components=4, seed=seed),
                      CcsaConfig(misfa=MisfaConfig(tau=50)), seed=seed)
    x = observation(world, rng, A, B)
    toppled = []
    for _ in range(steps):
        s = world.node
        a = agent.act(s, x)
        world.act(a)
        x_next = observation(world, rng, A, B)
        agent.observe(s, x, a, world.node, x_next)
        x = x_next
        toppled.append(world.toppled)
    return agent, world, (A, B, rng)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_ccsa_learns_the_topple_abstraction_and_a_topple_skill(seed):
    """4000 steps: Curious Dr. MISFA freezes an abstraction that tells the
    toppled cup from the upright one, its target option topples the cup
    from every upright node within 12 steps, and the two reuse options
    joined the streams."""
    agent, _, (A, B, rng) = run(4000, seed)
    assert len(agent.misfa.frozen) >= 1 and len(agent.targets) >= 1
    assert len(agent.options) == 1 + 2 * len(agent.targets) and agent.misfa.n == len(agent.options)
    module, _ = agent.misfa.frozen[0]
    up = [agent.features(A + 0.01 * rng.normal(size=8), 0)[0] for _ in range(20)]
    down = [agent.features(B + 0.01 * rng.normal(size=8), 0)[0] for _ in range(20)]
    assert len(set(up)) == 1 and len(set(down)) == 1 and up[0] != down[0]  # the abstraction tells them apart
    target = agent.targets[0]
    for start in range(SIZE * SIZE):
        if start == CUP[0] * SIZE + CUP[1]:
            continue
        world = CupGrid(7)
        world.hand = divmod(start, SIZE)
        for _ in range(12):
            world.act(target.act(target.state(world.node, up[0])))
            if world.toppled:
                break
        assert world.toppled, f"from node {divmod(start, SIZE)} the topple skill did not topple the cup"


def _go_on(agent, world, rng, A, B, steps):
    """Steps more of run(): the actions taken and Curious Dr. MISFA's records."""
    x, actions, records = observation(world, rng, A, B), [], []
    for _ in range(steps):
        s = world.node
        a = agent.act(s, x)
        world.act(a)
        x_next = observation(world, rng, A, B)
        records.append(agent.observe(s, x, a, world.node, x_next))
        actions.append(a)
        x = x_next
    return actions, records


def test_a_rebuilt_agent_goes_on_as_the_original():
    """After 2620 steps (an abstraction frozen, reuse options made, an
    option half run), the agent rebuilt from its snapshot acts and learns
    exactly as the original on the same 400 further steps."""
    agent, world, (A, B, rng) = run(2620, seed=0)
    assert agent.misfa.frozen and agent._steps > 0
    values, arrays = snapshot(agent)
    twin = rebuild(json.loads(json.dumps(values)), arrays)
    assert twin is not agent and twin.options[1].policy.target is twin.targets[0]  # one object, shared, as before
    world_twin, rng_twin = copy.deepcopy(world), copy.deepcopy(rng)
    assert _go_on(agent, world, rng, A, B, 400) == _go_on(twin, world_twin, rng_twin, A, B, 400)
    assert np.array_equal(agent.misfa.R, twin.misfa.R) and agent.misfa.epsilon == twin.misfa.epsilon


def test_snapshot_refuses_what_a_checkpoint_cannot_hold():
    import collections

    agent = CcsaAgent(4, 2, lambda: None)
    with pytest.raises(TypeError, match="root.misfa.make_module is a builtins.function"):
        snapshot(agent)
    with pytest.raises(TypeError, match="root.pair is a .*Pair"):
        agent.misfa.make_module = ModuleFactory(4)
        agent.pair = collections.namedtuple("Pair", "a b")(1, 2)
        snapshot(agent)


@pytest.mark.parametrize("name, says", [
    ("os:system", "outside drake_curio.learning"),
    ("drake_curio.learning.ccsa:pickle._Unpickler", "outside drake_curio.learning"),  # no dotted paths
    ("drake_curio.learning.snapshot:importlib", "not a class defined in"),
    ("drake_curio.learning.ccsa:CuriousDrMisfa", "not a class defined in"),  # imported there, defined elsewhere
    ("drake_curio.learning.nothing:X", "cannot be rebuilt"),
])
def test_rebuild_makes_only_classes_defined_in_the_learning_package(name, says):
    with pytest.raises(ValueError, match=says):
        rebuild({"root": {"object": name, "id": 0, "attributes": {}}}, {})


def test_rebuild_refuses_unknown_generators_and_malformed_values():
    with pytest.raises(ValueError, match="unknown bit generator 'seed'"):
        rebuild({"root": {"generator": {"bit_generator": "seed"}}}, {})
    with pytest.raises(ValueError, match="cannot be rebuilt"):
        rebuild({"root": {"array": "a9"}}, {})
    with pytest.raises(ValueError, match="cannot read"):
        rebuild({"root": {"what": 1}}, {})


def test_the_stepwise_agent_reads_its_sensation_and_round_trips():
    """CcsaStepwise: sensation [s, external reward, x]; the external reward
    reaches the agent; state() / restore() give an agent that acts alike."""
    rng = np.random.default_rng(3)
    stepwise = CcsaStepwise(CcsaAgent(SIZE * SIZE, len(MOVES), ModuleFactory(SIZE * SIZE, whitening_components=4),
                                      CcsaConfig(misfa=MisfaConfig(tau=5))))
    s = np.r_[3, 0.0, rng.normal(size=8)]
    for k in range(12):
        m, predicted = stepwise.act(s)
        assert m.shape == (1,) and predicted.shape == (1,) and 0 <= m[0] < len(MOVES)
        s_next = np.r_[(s[0] + 1) % (SIZE * SIZE), 1.0 if k == 4 else 0.0, rng.normal(size=8)]
        stepwise.observe(s, m, predicted, s_next)
        s = s_next
    assert stepwise.agent.external == 1.0 and stepwise.last is None and len(stepwise.agent.misfa.history) == 2
    values, arrays = stepwise.state()
    assert "pickle" not in json.dumps(values) and all(a.dtype != np.uint8 for a in arrays.values())
    twin = CcsaStepwise(CcsaAgent(SIZE * SIZE, len(MOVES), ModuleFactory(SIZE * SIZE)))
    twin.restore(json.loads(json.dumps(values)), arrays)
    for _ in range(12):  # acting and learning go on alike, Curious Dr. MISFA's iterations included
        s_next = np.r_[(s[0] + 3) % (SIZE * SIZE), 0.0, rng.normal(size=8)]
        for agent in (stepwise, twin):
            m, predicted = agent.act(s)
            agent.observe(s, m, predicted, s_next)
        assert np.array_equal(twin.act(s)[0], stepwise.act(s)[0]) and twin.option == stepwise.option
        s = s_next
    assert len(twin.agent.misfa.history) == 4 and np.array_equal(twin.agent.misfa.R, stepwise.agent.misfa.R)
    with pytest.raises(ValueError, match="not a CcsaAgent"):
        twin.restore(*snapshot((1, 2, 3)))


def test_without_curiosity_the_agent_walks_at_random_until_rewarded_then_seeks_the_reward():
    """curiosity=False: no Curious Dr. MISFA iteration, no abstraction; an
    external reward for North at the centre node makes the policy take
    North there and lead to the centre from its neighbours."""
    centre, north = 12, MOVES.index((0, 1))
    agent = CcsaAgent(SIZE * SIZE, len(MOVES), lambda: None, CcsaConfig(misfa=MisfaConfig(tau=20), curiosity=False))
    world, x = CupGrid(0), np.zeros(2)
    for _ in range(3000):
        s = world.node
        a = agent.act(s, x)
        world.act(a)
        agent.observe(s, x, a, world.node, x, external=1.0 if (s, a) == (centre, north) else 0.0)
    assert agent.misfa.history == [] and agent.misfa.frozen == [] and len(agent.options) == 1
    policy = agent.options[0].policy.policy
    assert policy[centre] == north
    assert agent.external > 50  # once found, sought again


def _until_target(seed: int, config: CcsaConfig, steps: int = 3000):
    """run()'s world until the first target option is made: (agent, the step
    of the freeze, the step the target option was made, MISFA's iterations
    in between)."""
    rng = np.random.default_rng(seed)
    A, B = rng.normal(size=8), rng.normal(size=8)
    world = CupGrid(seed)
    agent = CcsaAgent(SIZE * SIZE, len(MOVES), ModuleFactory(SIZE * SIZE, whitening_components=4, seed=seed), config,
                      seed=seed)
    x, frozen_at, iterations = observation(world, rng, A, B), None, None
    for t in range(steps):
        s = world.node
        a = agent.act(s, x)
        world.act(a)
        x_next = observation(world, rng, A, B)
        record = agent.observe(s, x, a, world.node, x_next)
        x = x_next
        if record and record["frozen"]:
            frozen_at, iterations = t, len(agent.misfa.history)
        if agent.targets:
            return agent, frozen_at, t, len(agent.misfa.history) - iterations
    raise AssertionError("no target option was made")


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_target_option_is_made_once_its_models_are_stable_and_biases_its_reuse_by_what_it_learnt(seed):
    """Seed 002 Alg. 2 l. 10-20: after the freeze Curious Dr. MISFA waits
    (no iteration) while the exploratory options feed the target option's
    models; the target option and its reuse options are made once the
    models are stable, at least one option execution later, so the biased
    option starts from a reward that varies (its largest entry 1, its
    smallest 0).  Made at the freeze instead, from the models so far, the
    biased option's table is all zero in this world (the former bug)."""
    tau = 50
    agent, frozen_at, made_at, iterations = _until_target(seed, CcsaConfig(misfa=MisfaConfig(tau=tau)))
    assert made_at >= frozen_at + 2 * tau - 1 and iterations == 0
    target = agent.targets[0]
    assert target.R.max() > 0 and agent.pending is None
    biased = agent.options[2].policy
    assert biased.R.max() == pytest.approx(1.0) and biased.R.min() == pytest.approx(0.0)
    np.testing.assert_allclose(biased.R, biased_initial_reward(target))  # the target option's value, scaled
    former, frozen_then, made_then, _ = _until_target(seed, CcsaConfig(misfa=MisfaConfig(tau=tau), target_option="at-freeze"))
    assert made_then == frozen_then and not former.options[2].policy.R.any()


@pytest.mark.parametrize("option", ["when-stable", "after-bottleneck"])
def test_after_bottleneck_waits_for_the_target_option_to_see_its_feature_state_change(option):
    """Models stable and a reward held: when-stable makes the target option;
    after-bottleneck waits until a transition changed the feature state."""
    from drake_curio.learning.options import TargetOption

    agent = CcsaAgent(SIZE * SIZE, len(MOVES), ModuleFactory(SIZE * SIZE, whitening_components=4),
                      CcsaConfig(target_option=option))
    target = TargetOption(SIZE * SIZE, 2, len(MOVES))
    target.observe(2, 0, 4, [0.0], [0.5])  # feature state 0 -> 0: no change
    agent.pending, agent._models_before = target, (target.R.copy(), target.transition_model())
    assert target.feature_changes == 0 and agent._stable() == (option == "when-stable")
    target.observe(4, 1, 7, [0.5], [0.5])  # 0 -> 1, unrewarded: R hardly moves
    agent._models_before = (target.R.copy(), target.transition_model())
    assert target.feature_changes == 1 and agent._stable()


@pytest.mark.parametrize("first", ["lspi-exploration", "random-walk"])
def test_the_first_option_read_as_sec_6_walks_at_random_where_the_frozen_abstraction_predicts(first):
    """Sec. 6 defines the experiment's one input option as a random walk;
    Sec. 5.1's LSPI-Exploration acts by its policy wherever a frozen
    abstraction predicts the observations.  After the freeze, at nodes the
    abstraction predicts, the first option's actions vary only as the random
    walk; the agent rebuilt from its snapshot goes on alike."""
    agent, _, _, _ = _until_target(1, CcsaConfig(misfa=MisfaConfig(tau=50), first_option=first))
    rng = np.random.default_rng(1)
    A = rng.normal(size=8)  # _until_target(1)'s upright pattern
    agent.stream = 0
    predicted = [s for s in range(SIZE * SIZE) if agent.predictable(A, s)]
    assert len(predicted) > SIZE * SIZE // 2
    actions = {s: {agent.act(s, A) for _ in range(12)} for s in predicted}
    varied = sum(len(a) > 1 for a in actions.values())
    if first == "random-walk":
        assert varied == len(predicted) and agent.options[0].exploration is None
    else:
        assert varied == 0
    values, arrays = snapshot(agent)
    twin = rebuild(json.loads(json.dumps(values)), arrays)
    assert [twin.act(s, A) for s in predicted] == [agent.act(s, A) for s in predicted]
