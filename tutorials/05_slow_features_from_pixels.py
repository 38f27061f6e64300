# %% [markdown]
# # Slow features from the iCub's eye pixels
#
# Seed 002's robot learns from raw camera images. This tutorial builds the
# iCub-cup world (the roadmap controller, the eyes, the experimenter, the
# light cup) with a `SlowFeatureSystem` (IncSFA + ROC) fed both eye images,
# walks the hand over the roadmap for a few steps, knocks the cup over on
# purpose, and reads the slow feature and the ROC error as the learner
# would. Runs as a script (`python tutorials/05_slow_features_from_pixels.py`);
# every `assert` is a check a test would make.

# %%
import numpy as np

from drake_curio.experiments.icub_cup.perception import perception_module
from drake_curio.experiments.icub_cup.world import (
    IcubCupConfig, build_icub_cup, experimenter_event, grasp_event, palm_position, step)

# %% [markdown]
# ## The world with its perception
# Small eye images keep this quick: 20 x 15 per eye, rendered at that size
# (`block=1`), and the fast mode (the plant at 10 ms steps, validated
# against the 2 ms dynamic mode in `benchmarks/icub_cup_fast.py`). The
# eyes are held still, aimed at the cup. The SlowFeatureSystem trains at
# every action step on both images; its ROC node is the hand's roadmap node
# (the abstracted state).

# %%
config = IcubCupConfig(eye_size=(15, 20), block=1, mode="fast")
perception = perception_module(config, n_states=50)
world = build_icub_cup(config, perception)
events = [grasp_event(world), experimenter_event(world)]
context = world.simulator.get_context()

# %% [markdown]
# ## Walk to the far row, then along it through the cup
# The first step goes from home to the roadmap's start node (its action is
# not read). The hand closes to a fist -- an open hand arriving from the
# North would close around the cup (`open_hand`) -- and North twice reaches
# the row beyond the cup; West along it hits the cup, which topples:
# nothing scripts that, it is the plant's contact.

# %%
for action in ["Hand-open", "Hand-close", "North", "North"] + ["West"] * 5:
    step(world, action, events)
    node = world.diagram.GetOutputPort("node").Eval(context)
    y = world.diagram.GetOutputPort("slow_features").Eval(context)[0]
    xi = world.diagram.GetOutputPort("estimation_error").Eval(context)[0]
    print(f"{action:10s} node {node.astype(int)}  palm {palm_position(world).round(3)}  "
          f"cup tilt {np.degrees(world.cup_tilt()):5.1f} deg  y {y:+.3f}  xi {xi:.2f}")
assert np.degrees(world.cup_tilt()) > 45, "the hand knocked the cup over"

# %% [markdown]
# ## What the learner holds
# The module in the SlowFeatureSystem's abstract state: IncSFA's whitening
# (how many components it keeps of the 99 % variance) and the ROC nodes the
# hand has visited.

# %%
module = perception.module(perception.GetMyContextFromRoot(context))
visited = [i for i, node in enumerate(module.roc.nodes) if len(node)]
print(f"IncSFA has seen {module.sfa.n_samples_seen_} samples and whitens {module.sfa.whitening_dimension_} "
      f"components; ROC nodes visited: {visited}")
assert module.sfa.n_samples_seen_ == 9 and len(visited) == 0  # one image a step; ROC starts after 200
