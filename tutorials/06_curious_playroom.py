# %% [markdown]
# # A curious robot in the playroom (IAC, seed 004)
#
# A mobile robot in a walled room whistles a frequency f and moves; a living
# toy answers each band of f: it moves at random (nothing to learn), stays
# (learnable), or jumps to the robot (learnt at once).  The robot senses only
# its distance d to the toy.  Intelligent Adaptive Curiosity splits the
# sensorimotor space into regions, predicts d in each with a k-NN expert and
# acts where its prediction error falls fastest.  Runs as a script
# (`python tutorials/06_curious_playroom.py`).

# %%
import os
from pathlib import Path

import numpy as np
from pydrake.geometry import Meshcat

from drake_curio.experiments import get
from drake_curio.experiments.playroom.world import KinematicPlayroom, PlayroomConfig, build_playroom
from drake_curio.learning import agents
from drake_curio.learning.iac import IacConfig

out = Path(os.environ.get("DRAKE_CURIO_OUT", "out/tutorials"))
out.mkdir(parents=True, exist_ok=True)
experiment = get("playroom-toy")

# %% [markdown]
# ## The agent inside the Diagram
# `build_playroom(agent=...)` puts the agent in a StepwiseController whose
# event, once a simulated second, observes the step that ended and chooses
# the next (dx, dy, f).  Simulating is running the experiment; Meshcat
# records it as a page that replays without a server.

# %%
config = PlayroomConfig()
meshcat = Meshcat()
world = build_playroom(config, living=True, agent=experiment.make_learner(config, IacConfig(), seed=0),
                       meshcat=meshcat)
world.visualizer.StartRecording(set_transforms_while_recording=False)
world.simulator.AdvanceTo(120.5)  # 120 steps observed
world.visualizer.PublishRecording()
(out / "playroom.html").write_text(meshcat.StaticHtml())
controller = world.diagram.GetSubsystemByName("agent")
agent = controller.agent(controller.GetMyContextFromRoot(world.simulator.get_context()))
print(f"in the Diagram: {agent.steps} steps, {len(agent.tree.leaves())} region(s)")

# %% [markdown]
# ## Faster: the kinematic world
# The same rules without simulation (validated step by step against the
# Drake world in docs/results/playroom.md).  Record which band each whistle
# fell in and watch the shares change once regions split (the source's
# Fig. 4.3).

# %%
agent = experiment.make_learner(config, IacConfig(), seed=0)
world = KinematicPlayroom(PlayroomConfig(mode="kinematic"), living=True)
answers, splits = [], []
agents.run_stepwise(agent, world, 1500, record=lambda k, s, m, p, o: (
    answers.append(world.behaviour), agent.last["split"] and splits.append(k + 1)))
print("first split at step", splits[0], "; regions:", len(agent.tree.leaves()))
answers = np.array(answers)
for start in range(0, 1500, 250):
    window = answers[start:start + 250]
    shares = {b: round(float(np.mean(window == b)), 2) for b in ("random", "still", "jump")}
    print(f"steps {start + 1:4d}-{start + 250:4d}:", shares)
assert splits[0] > 250 and np.mean(answers[splits[0]:] == "random") < np.mean(answers[: splits[0]] == "random")
