"""Options (seed 002 Secs. 5.1, 5.3) on a grid world with a known bottleneck."""

import numpy as np
import pytest

from drake_curio.learning.options import RandomWalk, TargetOption

SIZE, CUP = 5, (3, 3)
MOVES = [(0, 1), (1, 0), (0, -1), (-1, 0), (0, 0)]  # north, east, south, west, stay


class CupGrid:
    """A hand on a 5 x 5 grid; moving onto the cup's node topples the cup
    (the bottleneck); an experimenter stands it up again, with probability
    0.2 a step, once the hand is two nodes away.  The abstraction a frozen
    module would give: y = +1 toppled, -1 upright."""

    def __init__(self, seed=0):
        self.rng = np.random.default_rng(seed)
        self.hand, self.toppled = (0, 0), False

    @property
    def node(self) -> int:
        return self.hand[0] * SIZE + self.hand[1]

    @property
    def y(self) -> np.ndarray:
        return np.array([1.0 if self.toppled else -1.0])

    def act(self, a: int) -> None:
        dx, dy = MOVES[a]
        self.hand = (min(max(self.hand[0] + dx, 0), SIZE - 1), min(max(self.hand[1] + dy, 0), SIZE - 1))
        if self.hand == CUP:
            self.toppled = True
        elif self.toppled and max(abs(self.hand[0] - CUP[0]), abs(self.hand[1] - CUP[1])) >= 2 and self.rng.random() < 0.2:
            self.toppled = False


def explored(steps=6000, seed=0):
    world, walk = CupGrid(seed), RandomWalk(len(MOVES), seed)
    option = TargetOption(SIZE * SIZE, 2, len(MOVES))
    for _ in range(steps):
        s, y_before = option.state(world.node, int(world.toppled)), world.y
        a = walk.act(s)
        world.act(a)
        option.observe(s, a, option.state(world.node, int(world.toppled)), y_before, world.y)
    option.solve()
    return option


@pytest.mark.parametrize("seed", [0, 1])
def test_the_target_options_policy_leads_to_the_bottleneck_from_every_upright_state(seed):
    option = explored(seed=seed)
    for start in range(SIZE * SIZE):
        if start == CUP[0] * SIZE + CUP[1]:
            continue
        world = CupGrid(seed + 100)
        world.hand = divmod(start, SIZE)
        for _ in range(12):
            world.act(option.act(option.state(world.node, 0)))
            if world.toppled:
                break
        assert world.toppled, f"from node {divmod(start, SIZE)} the policy did not topple the cup in 12 steps"


def test_it_terminates_next_to_the_cup_where_the_largest_reward_was_seen():
    option = explored()
    node, feature = divmod(option.termination_state, 2)
    hand = divmod(node, SIZE)
    assert feature == 0 and abs(hand[0] - CUP[0]) + abs(hand[1] - CUP[1]) == 1  # upright, one move from the cup
    assert MOVES[int(np.argmax(option.R[option.termination_state]))] == (CUP[0] - hand[0], CUP[1] - hand[1])


def test_the_models_are_estimated_as_eqs_12_and_13_say():
    option = TargetOption(2, 1, 2, alpha=0.5)
    assert option.observe(0, 1, 1, [-1.0], [1.0]) == 2.0
    assert option.R[0, 1] == 1.0  # (1 - 0.5) 0 + 0.5 x 2
    option.observe(0, 1, 1, [1.0], [1.0])
    assert option.R[0, 1] == 0.5
    P = option.transition_model()
    np.testing.assert_allclose(P[0, 1], [0.0, 1.0])
    np.testing.assert_allclose(P[1, 0], [0.0, 1.0])  # untried: stays
    with pytest.raises(ValueError, match="alpha"):
        TargetOption(2, 1, 2, alpha=0.0)


NOVEL = (1, 3)
"""The node where closing the hand (action 4, 'stay') surprises the learned abstraction."""


def novelty_explored(steps=4000, seed=0):
    from drake_curio.learning.options import LspiExploration

    rng = np.random.default_rng(seed)
    world = CupGrid(seed)
    explorer = LspiExploration(SIZE * SIZE, len(MOVES), seed=seed)
    for _ in range(steps):
        s, a = world.node, int(rng.integers(len(MOVES)))
        world.act(a)
        error = 1.0 if (world.hand == NOVEL and a == 4) else 0.05
        explorer.observe(s, a, world.node, error)
    explorer.solve()
    return explorer


def test_lspi_exploration_seeks_high_estimation_error_where_the_world_is_predictable():
    explorer = novelty_explored()
    for start in range(SIZE * SIZE):
        world = CupGrid()
        world.hand = divmod(start, SIZE)
        surprised = False
        for _ in range(12):
            a = explorer.act(world.node, predictable=True)
            world.act(a)
            surprised = surprised or (world.hand == NOVEL and a == 4)
        assert surprised, f"from {divmod(start, SIZE)} the explorer never closed the hand at {NOVEL}"
    # Where the world is unpredictable it walks at random instead.
    actions = [explorer.act(0, predictable=False) for _ in range(500)]
    assert len(set(actions)) == len(MOVES) and max(np.bincount(actions)) < 150


def test_the_reuse_options_start_from_the_target_option():
    from drake_curio.learning.options import LspiExploration, PolicyChunkAndExplore, biased_initial_reward

    target = explored()
    initial = biased_initial_reward(target)
    assert initial.shape == target.R.shape and initial.min() == 0.0 and initial.max() == 1.0
    biased = LspiExploration(*target.R.shape, initial_reward=initial)
    term = target.termination_state
    assert biased.policy[term] == int(np.argmax(target.R[term]))  # before any sample, it goes for the topple
    chunk = PolicyChunkAndExplore(target, LspiExploration(*target.R.shape, seed=3))
    world, used = CupGrid(), []
    chunk.begin()
    for _ in range(20):
        s = target.state(world.node, int(world.toppled))
        a = chunk.act(s, predictable=False)
        used.append(chunk.chunk_done)
        world.act(a)
    assert world.toppled or used[-1]  # the chunk ran to its termination state
    first = used.index(True)
    assert first > 0 and all(used[first:])  # the target policy first, then exploration only
