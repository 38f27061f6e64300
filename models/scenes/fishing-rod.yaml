description: "A 6-DOF arm holding a rigid fishing rod with a flexible line of 8 links on passive universal joints, a hook at its end; the water is the plane z = 0, drawn as the square Y (seed 003)."
directives: package://drake_curio/directives/fishing_rod.dmd.yaml
# The faithful step; a learning run may take a coarser one (FishingRodConfig.time_step,
# validated against this one in docs/results/fishing-rod.md).
time_step: 0.001
robot:
  kind: arm
  model_instance: fishing_rod
  controlled_joints: [joint1, joint2, joint3, joint4, joint5, joint6]
  # c_org (seed 003 Sec. IV-A): the upper arm raised 0.8 rad, the forearm and
  # the rod level, the line hanging from the rod's tip with the hook 0.165 m
  # above the water.
  home: {joint2: -0.8, joint3: 0.8}
  kp: 300.0
  kd: 15.0
  effort_limit: 20.0
cameras: []
# The Meshcat camera of this scene's replays (world frame, metres).
view:
  position: [-1.6, -3.8, 2.8]
  target: [0.6, 0.0, 0.1]
