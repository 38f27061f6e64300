description: "iCub (icub-models iCubGazeboV2_7) at a table."
directives: package://drake_curio/directives/icub_table.dmd.yaml
time_step: 0.001
robot:
  kind: icub
  model_instance: icub
  icub_model: iCubGazeboV2_7
  kp: 3000.0
  kd: 30.0
  # Home (found once with InverseKinematics): right hand 13 cm above the table
  # in front of the robot, left hand raised to the side, gaze on the table.
  home:
    torso_pitch: 0.458
    neck_pitch: -0.698
    r_shoulder_pitch: -0.479
    r_shoulder_roll: 0.287
    r_shoulder_yaw: -0.042
    r_elbow: 1.720
    r_wrist_prosup: -0.164
    r_wrist_pitch: 0.039
    l_shoulder_pitch: 0.169
    l_shoulder_roll: 0.851
    l_shoulder_yaw: -0.646
    l_elbow: 1.218
    l_wrist_prosup: -0.058
    l_wrist_pitch: 0.094
cameras:
# The iCub eyes (the model has no eye joints): fixed frames on the head, 6.8 cm
# apart, at the front of the head shell; they move with the neck.
- name: left_eye
  width: 320
  height: 240
  focal: !FovDegrees { y: 45.0 }
  X_PB:
    base_frame: icub::head
    translation: [0.034, 0.10, 0.065]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
  renderer_name: vtk
  background: { rgba: [0.8, 0.85, 0.9, 1.0] }
  rgb: true
  depth: true
  label: true
- name: right_eye
  width: 320
  height: 240
  focal: !FovDegrees { y: 45.0 }
  X_PB:
    base_frame: icub::head
    translation: [-0.034, 0.10, 0.065]
    rotation: !Rpy { deg: [0.0, 0.0, 180.0] }
  renderer_name: vtk
  background: { rgba: [0.8, 0.85, 0.9, 1.0] }
  rgb: true
  depth: true
  label: true
# The RGB-D sensor above the table looking down (seed 000, Sec. III: 640 x 480).
- name: overhead
  width: 640
  height: 480
  focal: !FovDegrees { y: 45.0 }
  X_PB:
    translation: [0.40, 0.0, 1.35]
    rotation: !Rpy { deg: [180.0, 0.0, -90.0] }
  renderer_name: vtk
  background: { rgba: [0.8, 0.85, 0.9, 1.0] }
  rgb: true
  depth: true
  label: true
  z_far: 3.0
# The Meshcat camera of this scene's replays (world frame, metres).
view:
  position: [1.15, -0.85, 1.2]
  target: [0.3, 0.0, 0.7]
