description: "A 3-joint planar arm, segment lengths in ratio 3:1, joints within +-60 deg (the reference library's standard example)."
directives: package://drake_curio/directives/planar_arm.dmd.yaml
time_step: 0.001
robot:
  kind: arm
  model_instance: arm
  controlled_joints: [joint1, joint2, joint3]
  home: {}
  # PD gains: 1.5 s after a step from zero the hand is within 0.2 mm of the closed form (benchmarks/planar_arm.py).
  kp: 20.0
  kd: 2.0
cameras: []
# The Meshcat camera of this scene's replays (world frame, metres).
view:
  position: [0.4, -0.7, 2.0]
  target: [0.4, 0.0, 0.5]
