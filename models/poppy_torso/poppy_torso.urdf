<?xml version="1.0"?>
<!--
  Poppy Torso for drake_curio.

  Kinematic tree (joint names, origins, axes, limits) and link masses and
  inertias are those of the public Poppy Torso URDF (poppy-project/poppy-torso,
  hardware/URDF/robots/Poppy_Torso.URDF). The published model ships STL meshes,
  which Drake does not read; every link here carries simple primitive visual
  and collision geometry sized to the distances between its joints.

  Frames follow the source: link frames are "y up" along the spine (the
  abs_z joint rotates the base frame by +90 deg about x).  Seen from the robot,
  its right arm is at -x of the base frame and it faces -y; the scenes weld the
  base with a yaw so that it faces +x of the world.

  One change to the source data: the published forearm inertials put the
  centre of mass 0.107 m along -y of the forearm frame, inside the upper arm
  when the elbow is at zero, where the arm is straight.  Here the forearms
  extend along +y (straight arm at zero, bending forward for r_elbow_y > 0 and
  l_elbow_y < 0) and their inertials are mirrored in y to match.

  Added to the source tree: a stylus rigidly held by the right hand
  (link "stylus", fixed to r_forearm) ending in a 4 mm-radius ball; the frame
  "stylus_tip" is at the centre of that ball (the tablet senses the ball).
-->
<robot name="poppy_torso">
  <material name="shell"><color rgba="0.92 0.92 0.90 1"/></material>
  <material name="motor"><color rgba="0.15 0.15 0.17 1"/></material>
  <material name="stylus"><color rgba="0.10 0.35 0.85 1"/></material>

  <link name="base">
    <inertial>
      <origin xyz="-9.74926801495556E-06 0.0245809270022031 -0.0126310576435619"/>
      <mass value="0.304441048219244"/>
      <inertia ixx="0.000444379589701896" ixy="1.65486746667917E-08" ixz="-3.86276516415689E-09" iyy="0.00048561348802354" iyz="2.15649474149961E-05" izz="0.000421911604661064"/>
    </inertial>
    <visual name="base_visual">
      <origin xyz="0 0 0.04"/>
      <geometry><cylinder radius="0.06" length="0.08"/></geometry>
      <material name="shell"/>
    </visual>
    <collision name="base_collision">
      <origin xyz="0 0 0.04"/>
      <geometry><cylinder radius="0.06" length="0.08"/></geometry>
    </collision>
  </link>

  <link name="spine">
    <inertial>
      <origin xyz="-2.40404181622888E-07 0.0288451670610555 -0.0100975116173431"/>
      <mass value="0.0926815111299683"/>
      <inertia ixx="3.84763921301561E-05" ixy="-1.20593718688982E-09" ixz="-2.38686853561089E-10" iyy="2.73205150040803E-05" iyz="1.47490193478348E-06" izz="3.26595229928866E-05"/>
    </inertial>
    <visual name="spine_visual">
      <origin xyz="0 0.04 0"/>
      <geometry><box size="0.05 0.07 0.04"/></geometry>
      <material name="shell"/>
    </visual>
  </link>

  <link name="bust_motors">
    <inertial>
      <origin xyz="3.50872352602193E-05 0.0105220286991919 -0.0174331454397802"/>
      <mass value="0.158876054417129"/>
      <inertia ixx="0.000100953682916" ixy="-3.89105329887544E-07" ixz="9.71750445341545E-08" iyy="8.94288407127088E-05" iyz="-1.31738248300944E-06" izz="4.2622597249744E-05"/>
    </inertial>
    <visual name="bust_motors_visual">
      <origin xyz="0 0.005 -0.01"/>
      <geometry><box size="0.05 0.035 0.05"/></geometry>
      <material name="motor"/>
    </visual>
  </link>

  <link name="chest">
    <inertial>
      <origin xyz="2.16502093708977E-06 0.051494834637487 -0.0105461658967885"/>
      <mass value="0.262924546647766"/>
      <inertia ixx="0.000154596138060618" ixy="2.37341792243603E-08" ixz="-2.3634491566554E-08" iyy="0.000750952678880381" iyz="1.53507486626421E-06" izz="0.000688551029698055"/>
    </inertial>
    <visual name="chest_visual">
      <origin xyz="0 0.048 -0.008"/>
      <geometry><box size="0.125 0.08 0.06"/></geometry>
      <material name="shell"/>
    </visual>
    <collision name="chest_collision">
      <origin xyz="0 0.048 -0.008"/>
      <geometry><box size="0.125 0.08 0.06"/></geometry>
    </collision>
  </link>

  <link name="neck">
    <inertial>
      <origin xyz="-0.00147486363079189 0.00928455262636607 2.89600753380741E-06"/>
      <mass value="0.00588496516988366"/>
      <inertia ixx="7.25596636570398E-07" ixy="-9.29944216419528E-08" ixz="2.01438227026043E-10" iyy="2.33535976458608E-06" iyz="1.55383710790991E-11" izz="2.57395421284165E-06"/>
    </inertial>
    <visual name="neck_visual">
      <origin xyz="0 0.01 0" rpy="1.5707963267949 0 0"/>
      <geometry><cylinder radius="0.012" length="0.02"/></geometry>
      <material name="motor"/>
    </visual>
  </link>

  <link name="head">
    <inertial>
      <origin xyz="0.000557192931260033 0.0327428210753856 -0.0132526703496143"/>
      <mass value="0.188564677402165"/>
      <inertia ixx="0.000353349276053432" ixy="-2.18551305410159E-07" ixz="4.10859195006433E-06" iyy="0.000384594393505883" iyz="-2.16688817868271E-05" izz="0.000396655887789427"/>
    </inertial>
    <visual name="head_visual">
      <origin xyz="0 0.04 -0.012"/>
      <geometry><sphere radius="0.05"/></geometry>
      <material name="shell"/>
    </visual>
    <visual name="head_screen">
      <origin xyz="0 0.04 -0.058"/>
      <geometry><box size="0.06 0.04 0.01"/></geometry>
      <material name="motor"/>
    </visual>
  </link>

  <link name="r_shoulder">
    <inertial>
      <origin xyz="-0.0104831289118898 0.00172612373293796 -0.00916606535277945"/>
      <mass value="0.00848189595252892"/>
      <inertia ixx="3.40574053037303E-06" ixy="4.48539910128384E-08" ixz="-3.01050409281427E-08" iyy="3.57000945450025E-06" iyz="1.16024799669592E-08" izz="1.85571705062299E-06"/>
    </inertial>
    <visual name="r_shoulder_visual">
      <origin xyz="-0.014 0 0" rpy="0 1.5707963267949 0"/>
      <geometry><cylinder radius="0.015" length="0.028"/></geometry>
      <material name="shell"/>
    </visual>
  </link>

  <link name="r_shoulder_motor">
    <inertial>
      <origin xyz="2.24524859149255E-07 -0.0125756770887728 -0.0085982551689308"/>
      <mass value="0.0828144642064673"/>
      <inertia ixx="2.76486436455355E-05" ixy="-1.31703554080169E-10" ixz="-6.69095857944708E-10" iyy="1.6442799920461E-05" iyz="7.2340141547735E-07" izz="2.26416495770308E-05"/>
    </inertial>
    <visual name="r_shoulder_motor_visual">
      <origin xyz="0 0.01 0.005"/>
      <geometry><box size="0.035 0.05 0.03"/></geometry>
      <material name="motor"/>
    </visual>
  </link>

  <link name="r_upper_arm">
    <inertial>
      <origin xyz="-3.32548713521223E-05 0.0628256242258387 -0.0106376027333001"/>
      <mass value="0.16814085957724"/>
      <inertia ixx="0.000280827719414285" ixy="-6.03127767269455E-07" ixz="-3.86325402336742E-09" iyy="4.23293497956197E-05" iyz="3.11054354485249E-06" izz="0.00027591619563535"/>
    </inertial>
    <visual name="r_upper_arm_visual">
      <origin xyz="0 0.056 -0.005" rpy="1.5707963267949 0 0"/>
      <geometry><cylinder radius="0.02" length="0.11"/></geometry>
      <material name="shell"/>
    </visual>
    <collision name="r_upper_arm_collision">
      <origin xyz="0 0.056 -0.005" rpy="1.5707963267949 0 0"/>
      <geometry><cylinder radius="0.02" length="0.11"/></geometry>
    </collision>
  </link>

  <link name="r_forearm">
    <inertial>
      <origin xyz="-0.00691609004843832 0.107157207279582 -0.00498971449145198"/>
      <mass value="0.0486519712384455"/>
      <inertia ixx="0.000185810284946174" ixy="-7.32306439524687E-06" ixz="-9.09571193441087E-08" iyy="1.51060987356639E-05" iyz="1.35871780134915E-05" izz="0.00018275371059442"/>
    </inertial>
    <visual name="r_forearm_visual">
      <origin xyz="0 0.07 0" rpy="1.5707963267949 0 0"/>
      <geometry><cylinder radius="0.017" length="0.14"/></geometry>
      <material name="shell"/>
    </visual>
    <visual name="r_hand_visual">
      <origin xyz="0 0.155 0"/>
      <geometry><box size="0.04 0.04 0.025"/></geometry>
      <material name="shell"/>
    </visual>
    <collision name="r_forearm_collision">
      <origin xyz="0 0.07 0" rpy="1.5707963267949 0 0"/>
      <geometry><cylinder radius="0.017" length="0.14"/></geometry>
    </collision>
  </link>

  <link name="stylus">
    <inertial>
      <origin xyz="0 0.2 0"/>
      <mass value="0.01"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-6"/>
    </inertial>
    <visual name="stylus_visual">
      <origin xyz="0 0.195 0" rpy="1.5707963267949 0 0"/>
      <geometry><cylinder radius="0.004" length="0.07"/></geometry>
      <material name="stylus"/>
    </visual>
    <collision name="stylus_tip_collision">
      <origin xyz="0 0.226 0"/>
      <geometry><sphere radius="0.004"/></geometry>
    </collision>
  </link>
  <frame name="stylus_tip" link="stylus" xyz="0 0.226 0" rpy="0 0 0"/>

  <link name="l_shoulder">
    <inertial>
      <origin xyz="0.0105107550364721 0.00179804682433171 -0.00915203083390112"/>
      <mass value="0.00843598833388653"/>
      <inertia ixx="3.39606842476909E-06" ixy="-4.79548412692014E-08" ixz="2.95433304950035E-08" iyy="3.56726040974559E-06" iyz="1.00379140238948E-08" izz="1.84634802704217E-06"/>
    </inertial>
    <visual name="l_shoulder_visual">
      <origin xyz="0.014 0 0" rpy="0 1.5707963267949 0"/>
      <geometry><cylinder radius="0.015" length="0.028"/></geometry>
      <material name="shell"/>
    </visual>
  </link>

  <link name="l_shoulder_motor">
    <inertial>
      <origin xyz="2.25557890282113E-07 -0.0125756747635647 -0.00859825840421122"/>
      <mass value="0.082814411658021"/>
      <inertia ixx="2.7648623312469E-05" ixy="-1.32234083145181E-10" ixz="-6.69084913308621E-10" iyy="1.64427861876741E-05" iyz="7.23399382479451E-07" izz="2.26416366114375E-05"/>
    </inertial>
    <visual name="l_shoulder_motor_visual">
      <origin xyz="0 0.01 0.005"/>
      <geometry><box size="0.035 0.05 0.03"/></geometry>
      <material name="motor"/>
    </visual>
  </link>

  <link name="l_upper_arm">
    <inertial>
      <origin xyz="3.30518731642866E-05 0.0628256242231928 -0.0106376043749558"/>
      <mass value="0.168140859572398"/>
      <inertia ixx="0.000280827719319256" ixy="6.03218629893559E-07" ixz="3.24530722833658E-09" iyy="4.23293519917111E-05" iyz="3.11052764904881E-06" izz="0.000275916197869213"/>
    </inertial>
    <visual name="l_upper_arm_visual">
      <origin xyz="0 0.056 -0.005" rpy="1.5707963267949 0 0"/>
      <geometry><cylinder radius="0.02" length="0.11"/></geometry>
      <material name="shell"/>
    </visual>
  </link>

  <link name="l_forearm">
    <inertial>
      <origin xyz="0.00691508667512003 0.107157301013597 -0.00499027850392402"/>
      <mass value="0.0486517775557926"/>
      <inertia ixx="0.000185803987345629" ixy="7.31676533662061E-06" ixz="8.9803476607652E-08" iyy="1.51052658275603E-05" iyz="1.35881066977447E-05" izz="0.000182746088047765"/>
    </inertial>
    <visual name="l_forearm_visual">
      <origin xyz="0 0.07 0" rpy="1.5707963267949 0 0"/>
      <geometry><cylinder radius="0.017" length="0.14"/></geometry>
      <material name="shell"/>
    </visual>
    <visual name="l_hand_visual">
      <origin xyz="0 0.155 0"/>
      <geometry><box size="0.04 0.04 0.025"/></geometry>
      <material name="shell"/>
    </visual>
  </link>

  <joint name="abs_z" type="revolute">
    <origin xyz="0 0 0.08965" rpy="1.5708 1.1258E-18 0.018388"/>
    <parent link="base"/><child link="spine"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.3962634016" upper="1.3962634016" effort="3.1" velocity="7.0"/>
  </joint>
  <joint name="bust_y" type="revolute">
    <origin xyz="0 0.07985 0.0028"/>
    <parent link="spine"/><child link="bust_motors"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.802851455917" upper="0.401425727959" effort="3.1" velocity="7.0"/>
  </joint>
  <joint name="bust_x" type="revolute">
    <origin xyz="0 0 0"/>
    <parent link="bust_motors"/><child link="chest"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.698131700798" upper="0.698131700798" effort="3.1" velocity="7.0"/>
  </joint>
  <joint name="head_z" type="revolute">
    <origin xyz="0 0.084 0.005"/>
    <parent link="chest"/><child link="neck"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.74532925199" upper="1.74532925199" effort="1.8" velocity="10.0"/>
  </joint>
  <joint name="head_y" type="revolute">
    <origin xyz="0 0.02 0" rpy="-0.349065850398866 0 0"/>
    <parent link="neck"/><child link="head"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.698131700798" upper="0.13962634016" effort="1.8" velocity="10.0"/>
  </joint>
  <joint name="l_shoulder_y" type="revolute">
    <origin xyz="0.0771 0.05 0.004" rpy="-1.5707963267949 0 0"/>
    <parent link="chest"/><child link="l_shoulder"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.09439510239" upper="2.70526034059" effort="3.1" velocity="7.0"/>
  </joint>
  <joint name="l_shoulder_x" type="revolute">
    <origin xyz="0.0284 0 0" rpy="3.14159265358979 0 1.5707963267949"/>
    <parent link="l_shoulder"/><child link="l_shoulder_motor"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.83259571459" upper="1.91986217719" effort="3.1" velocity="7.0"/>
  </joint>
  <joint name="l_arm_z" type="revolute">
    <origin xyz="0 0.03625 0.0185"/>
    <parent link="l_shoulder_motor"/><child link="l_upper_arm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57079632679" upper="1.57079632679" effort="3.1" velocity="7.0"/>
  </joint>
  <joint name="l_elbow_y" type="revolute">
    <origin xyz="0 0.11175 -0.01"/>
    <parent link="l_upper_arm"/><child link="l_forearm"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.44346095279" upper="0.0" effort="3.1" velocity="7.0"/>
  </joint>
  <joint name="r_shoulder_y" type="revolute">
    <origin xyz="-0.0771 0.05 0.004" rpy="-1.5707963267949 0 0"/>
    <parent link="chest"/><child link="r_shoulder"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-2.70526034059" upper="2.09439510239" effort="3.1" velocity="7.0"/>
  </joint>
  <joint name="r_shoulder_x" type="revolute">
    <origin xyz="-0.0284 0 0" rpy="3.14159265358979 0 -1.5707963267949"/>
    <parent link="r_shoulder"/><child link="r_shoulder_motor"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.91986217719" upper="1.83259571459" effort="3.1" velocity="7.0"/>
  </joint>
  <joint name="r_arm_z" type="revolute">
    <origin xyz="0 0.03625 0.0185"/>
    <parent link="r_shoulder_motor"/><child link="r_upper_arm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57079632679" upper="1.57079632679" effort="3.1" velocity="7.0"/>
  </joint>
  <joint name="r_elbow_y" type="revolute">
    <origin xyz="0 0.11175 -0.01"/>
    <parent link="r_upper_arm"/><child link="r_forearm"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0.0" upper="2.56563400043" effort="3.1" velocity="7.0"/>
  </joint>
  <joint name="stylus_grip" type="fixed">
    <origin xyz="0 0 0"/>
    <parent link="r_forearm"/><child link="stylus"/>
  </joint>
</robot>
