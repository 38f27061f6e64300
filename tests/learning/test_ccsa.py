"""CCSA (seed 002 Sec. 5) on a grid world whose observations show only the cup."""

import sys
from pathlib import Path

import numpy as np
import pytest

from drake_curio.learning.abstraction import AbstractionModule
from drake_curio.learning.ccsa import CcsaAgent, CcsaConfig
from drake_curio.learning.misfa import MisfaConfig
from drake_curio.learning.roc import RocEstimator
from drake_curio.learning.sfa import IncSFA

sys.path.insert(0, str(Path(__file__).parent))
from test_options import CUP, MOVES, SIZE, CupGrid  # noqa: E402


def observation(world, rng, A, B):
    """What the camera shows: one pattern with the cup upright, another toppled, 1 % noise."""
    return (B if world.toppled else A) + 0.01 * rng.normal(size=A.size)


def run(steps: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    A, B = rng.normal(size=8), rng.normal(size=8)
    world = CupGrid(seed)
    agent = CcsaAgent(SIZE * SIZE, len(MOVES),
                      lambda: AbstractionModule(IncSFA(whitening_components=4, random_state=seed),
                                                RocEstimator(SIZE * SIZE, 1)),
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
