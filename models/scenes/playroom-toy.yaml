description: "The same room with a living toy that moves randomly, stays or jumps to the robot as the robot whistles (seed 004 Sec. 4.2.2)."
directives: package://drake_curio/directives/playroom.dmd.yaml
time_step: 0.005
robot:
  kind: mobile
  model_instance: mobile
  controlled_joints: [x, y]
  home: {x: 1.0, y: 1.0}
  # Critically damped (kd = 2 sqrt(kp m)) for the 1.5 kg the x joint carries
  # and the 1 kg the y joint does: a step settles within one 1 s action
  # (docs/results/playroom.md measures the rest against the kinematic world).
  kp: 400.0
  kd: 49.0
  gains: {y: [400.0, 40.0]}
cameras: []
# The Meshcat camera of this scene's replays (world frame, metres).
view:
  position: [1.0, -0.5, 2.5]
  target: [1.0, 0.9, 0.0]
