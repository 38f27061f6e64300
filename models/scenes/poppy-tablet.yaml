description: "Poppy torso with a stylus in front of a 10-inch tablet on a table (seed 001)."
directives: package://drake_curio/directives/poppy_tablet.dmd.yaml
time_step: 0.001
robot:
  kind: poppy
  model_instance: poppy
  # Seed 001, Sec. III-C.1: the right arm, one joint rotating the spine, one bending forward.
  controlled_joints: [abs_z, bust_y, r_shoulder_y, r_shoulder_x, r_arm_z, r_elbow_y]
  # Home: the robot at rest, arms hanging (every joint at 0), the stylus tip
  # 20 cm above the tablet's plane, 31 cm behind the active area's near edge and
  # 25 cm beside it. Seed 001 gives no pose ("the same position, as shown in
  # Fig. 1"), but says that reaching the tablet is hard at first (Sec. IV): at
  # rest the tablet is a skill to learn. (A hover over the tablet made random
  # policies touch it 18 % of the time.)
  home:
    abs_z: 0.0
    bust_y: 0.0
    r_shoulder_y: 0.0
    r_shoulder_x: 0.0
    r_arm_z: 0.0
    r_elbow_y: 0.0
  kp: 60.0
  kd: 0.6
cameras:
- name: tablet_camera
  width: 640
  height: 480
  focal: !FovDegrees { y: 45.0 }
  X_PB:
    translation: [0.20, -0.06, 1.30]
    rotation: !Rpy { deg: [180.0, 0.0, -90.0] }
  renderer_name: vtk
  background: { rgba: [0.8, 0.85, 0.9, 1.0] }
  rgb: true
  depth: true
  label: true
  z_far: 3.0
# The Meshcat camera of this scene's replays (world frame, metres).
view:
  position: [0.8, -0.6, 1.25]
  target: [0.18, 0.0, 0.82]
