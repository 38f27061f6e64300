# %% [markdown]
# # A curious Poppy learning inside the Simulator
#
# Seed 001's SGIM-ACTSCL learner drives the poppy-tablet world from a
# `CuriosityController`, a LeafSystem whose periodic unrestricted update ends
# one episode and begins the next: it reads what the tablet sensed, gives it
# to the learner held in its abstract state, and outputs the next policy
# theta and the time its movement starts.  Everything runs in one Drake
# Simulator, watched in Meshcat.  Runs as a script
# (`python tutorials/02_curious_poppy.py`) or cell by cell; outputs go to
# `$DRAKE_CURIO_OUT` (default `out/tutorials`).

# %%
import os
from pathlib import Path

from pydrake.geometry import Meshcat, MeshcatVisualizer
from pydrake.systems.analysis import Simulator

from drake_curio.experiments.poppy_tablet.world import PoppyTabletConfig, build_curious_poppy
from drake_curio.learning.sgim import Learner, LearnerConfig
from drake_curio.experiments.poppy_tablet.tablet import TASK_SPACES
from drake_curio.experiments.poppy_tablet.experiment import load_teacher
from drake_curio.atomic import write_atomic

out = Path(os.environ.get("DRAKE_CURIO_OUT", "out/tutorials"))
out.mkdir(parents=True, exist_ok=True)

# %% [markdown]
# ## The learner
# One `Learner` serves all four algorithms of seed 001; `sgim-actscl`
# chooses, per goal episode, a task space (Omega_1: where the stylus first
# touches; Omega_2: first and last point; Omega_3: and the length drawn), a
# strategy (autonomous exploration or imitation of the teacher's 24 taps) and
# a goal, by competence progress.  Short goal episodes (2 executions) make
# the choices visible in a few episodes.

# %%
learner = Learner(LearnerConfig(algorithm="sgim-actscl", executions_per_goal=2), policy_space=37,
                  task_spaces=TASK_SPACES, teacher=load_teacher(), seed=2)

# %% [markdown]
# ## The loop as a Diagram
# `build_curious_poppy` wires controller -> DMP source -> station (plant,
# contact, PD) -> tablet sensor -> controller.  Each episode lasts the settle
# time (the arm returns home) plus the longest movement; `tau_max` = 0.5 s
# keeps this tutorial short.

# %%
meshcat = Meshcat()
config = PoppyTabletConfig(mode="dynamic", tau_max=0.5)
diagram, controller, world = build_curious_poppy(learner, config, meshcat)
period = controller.period
print(f"one episode every {period} s of simulated time")

# %% [markdown]
# ## Run it
# Advance one period at a time and read the controller's `decision` output
# (what the learner chose for the episode under way) and, one event later,
# what it reached.  Open `meshcat.web_url()` to watch live; the recording
# is also saved as a page that replays without a server.

# %%
simulator = Simulator(diagram)
context = simulator.get_mutable_context()
controller_context = controller.GetMyContextFromRoot(context)
visualizer = next(s for s in diagram.GetSystems() if isinstance(s, MeshcatVisualizer))
visualizer.StartRecording(set_transforms_while_recording=False)
episodes = 6
for episode in range(episodes):
    simulator.AdvanceTo(episode * period + 0.01)
    decision = controller.GetOutputPort("decision").Eval(controller_context)
    goal = "-" if decision.goal is None else ", ".join(f"{g:.2f}" for g in decision.goal)
    print(f"episode {episode}: {decision.strategy:10s} towards {decision.space} goal ({goal})")
simulator.AdvanceTo(episodes * period + 0.01)
visualizer.PublishRecording()
write_atomic(out / "curious_poppy.html", meshcat.StaticHtml())

# %% [markdown]
# ## What it learned
# The learner in the Context holds every execution; its memory is shared by
# the three task spaces, and its region trees hold the competence of each
# goal attempted.

# %%
held = controller.learner_state(controller_context).learner
print(f"{len(held.memory)} executions stored, {len(held.memory.outcomes['omega1'])} touched the tablet")
for space, regions in held.interest_map().items():
    print(f"{space}: {len(regions)} region(s), {sum(r['goals'] for r in regions)} goals attempted")
print(f"replay: {out / 'curious_poppy.html'}")
