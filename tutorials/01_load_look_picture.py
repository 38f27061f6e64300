# %% [markdown]
# # Load a robot, look at it, take a picture
#
# This tutorial builds the `poppy-tablet` station of drake_curio (the world of
# seed 001: a Poppy torso holding a stylus above a tablet), holds its home
# pose for a second of simulated time, records the motion for Meshcat, and
# renders the camera that looks at the tablet.  It runs as a plain script
# (`python tutorials/01_load_look_picture.py`) or cell by cell in any editor
# that understands `# %%` cells.  Outputs go to `$DRAKE_CURIO_OUT` (default
# `out/tutorials`).

# %%
import os
from pathlib import Path

import numpy as np
from pydrake.geometry import Meshcat
from pydrake.systems.analysis import Simulator

from drake_curio.scenes.scenario import scene_names
from drake_curio.scenes.viewing import hold_home, write_snapshot, Snapshot

out = Path(os.environ.get("DRAKE_CURIO_OUT", "out/tutorials"))
out.mkdir(parents=True, exist_ok=True)
print("scenes:", scene_names())

# %% [markdown]
# ## Load
# `hold_home` builds the station Diagram (MultibodyPlant, SceneGraph, PD
# actuators, cameras) and feeds its desired-state input with the home pose.
# The station tells which joints it drives.

# %%
meshcat = Meshcat()
held = hold_home("poppy-tablet", meshcat)
station = held.station
print("controlled joints:", station.controlled_joints)
print("station ports:", [station.diagram.get_output_port(i).get_name() for i in range(station.diagram.num_output_ports())])

# %% [markdown]
# ## Look
# Simulate one second while recording, then save the recording as a page that
# replays without a server.  Open `meshcat.web_url()` in a browser to watch
# live instead.

# %%
simulator = Simulator(held.diagram)
held.visualizer.StartRecording(set_transforms_while_recording=False)
simulator.AdvanceTo(1.0)
held.visualizer.PublishRecording()
(out / "poppy-tablet.html").write_text(meshcat.StaticHtml())
context = simulator.get_context()
tip = station.plant.GetFrameByName("stylus_tip")
p_tip = tip.CalcPoseInWorld(station.plant_context(context)).translation()
print("Meshcat:", meshcat.web_url(), " stylus tip at", np.round(p_tip, 3))

# %% [markdown]
# ## Take a picture
# Camera images are output ports of the station
# (`tablet_camera.color_image`, `.depth_image`, `.label_image`);
# `held.images` evaluates the three in the station's part of the context.

# %%
rgb, depth, label = held.images(context, "tablet_camera")
paths = write_snapshot(Snapshot(rgb, depth, label, 0.0, 0.0), out / "poppy-tablet_tablet_camera.png")
print("picture:", *paths)
print(f"nearest surface {np.nanmin(depth[np.isfinite(depth)]):.3f} m from the camera")
