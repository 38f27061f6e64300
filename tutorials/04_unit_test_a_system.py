# %% [markdown]
# # Unit-test a system the way Drake's own tests do
#
# A LeafSystem is tested alone: make its default Context, fix its input
# ports with `FixValue`, evaluate its outputs, and run its event handlers
# as forced events, then read the state and the outputs.  Here: the
# `EpisodeNoise` system (the world's per-episode noise inside a Diagram) and
# the `DmpTrajectorySource` (seed 001's DMP policies as a trajectory).  Runs
# as a script (`python tutorials/04_unit_test_a_system.py`); every `assert`
# is a check a test would make.

# %%
import numpy as np
from drake_curio.learning.dmp import DmpConfig, PolicySpace, rollout
from drake_curio.systems.dmp_source import NO_EPISODE, DmpTrajectorySource
from drake_curio.systems.episode_noise import EpisodeNoise

# %% [markdown]
# ## EpisodeNoise: one draw per episode
# Fix `episode_start`, run the update handler as a forced event
# (`ExecuteForcedEvents`: the system declares its periodic handler as a
# forced unrestricted update too), and compare the output with the same
# generator's draws.  No Simulator is needed.

# %%
noise = EpisodeNoise(lambda rng: rng.normal(0.0, 1.0, 2), size=2, seed=5, period=0.01)
context = noise.CreateDefaultContext()
start = noise.GetInputPort("episode_start")
start.FixValue(context, [NO_EPISODE])
noise.ExecuteForcedEvents(context)
assert np.all(noise.GetOutputPort("value").Eval(context) == 0)  # no episode yet, no draw

expected = np.random.default_rng(5)
start.FixValue(context, [0.5])  # an episode is announced
noise.ExecuteForcedEvents(context)
first = noise.GetOutputPort("value").Eval(context).copy()
np.testing.assert_array_equal(first, expected.normal(0.0, 1.0, 2))
noise.ExecuteForcedEvents(context)  # the same episode: the same value
np.testing.assert_array_equal(noise.GetOutputPort("value").Eval(context), first)
start.FixValue(context, [1.5])
noise.ExecuteForcedEvents(context)
np.testing.assert_array_equal(noise.GetOutputPort("value").Eval(context), expected.normal(0.0, 1.0, 2))
print("EpisodeNoise: one draw per announced episode, from its own seeded generator")

# %% [markdown]
# ## A system without events: evaluate it
# The DMP source has no state and no event; its output is a function of the
# time and its inputs, so setting the Context's time is enough.

# %%
space = PolicySpace(lower=(-1.0,) * 6, upper=(1.0,) * 6)
x0 = np.zeros(6)
source = DmpTrajectorySource(space, x0, dt=0.001)
context = source.CreateDefaultContext()
theta = np.random.default_rng(0).uniform(size=space.dim)
source.GetInputPort("theta").FixValue(context, theta)
source.GetInputPort("episode_start").FixValue(context, [0.2])
_, x, xdot = rollout(DmpConfig(), space.to_parameters(theta), x0, 1.0, 0.001)
for k in (0, 10, 300):
    context.SetTime(0.2 + k * 0.001)
    np.testing.assert_allclose(source.GetOutputPort("desired_state").Eval(context), np.r_[x[k], xdot[k]], atol=1e-12)
context.SetTime(0.1)  # before its start the source holds home
np.testing.assert_allclose(source.GetOutputPort("desired_state").Eval(context), np.r_[x0, np.zeros(6)])
print("DmpTrajectorySource: its samples are the learning layer's rollout, home before the start")
