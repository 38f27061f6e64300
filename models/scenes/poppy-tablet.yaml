description: "Poppy torso with a stylus in front of a 10-inch tablet on a table (seed 001)."
directives: package://drake_curio/directives/poppy_tablet.dmd.yaml
time_step: 0.001
robot:
  kind: poppy
  model_instance: poppy
  # Seed 001, Sec. III-C.1: the right arm, one joint rotating the spine, one bending forward.
  controlled_joints: [abs_z, bust_y, r_shoulder_y, r_shoulder_x, r_arm_z, r_elbow_y]
  # Home (found once with InverseKinematics, joints near mid-range): stylus tip
  # 5 cm above the centre of the active area.
  home:
    abs_z: 0.132
    bust_y: -0.233
    r_shoulder_y: -1.297
    r_shoulder_x: 0.638
    r_arm_z: -0.658
    r_elbow_y: 1.842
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
