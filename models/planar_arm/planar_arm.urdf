<?xml version="1.0"?>
<!-- The 3-joint planar arm of the field's standard example (the reference
     library's low-dimensional simple arm): segment lengths in ratio 3:1,
     (9, 3, 1)/13 m for a total of 1 m, joints about z (the plane of motion is
     horizontal, so gravity exerts no torque), limits +-60 deg.  Each segment is
     a slender rod of 0.1 kg drawn as a box; "hand" is the tip of the last. -->
<robot name="planar_arm">
  <link name="base">
    <visual><geometry><cylinder radius="0.03" length="0.04"/></geometry>
      <material name="base_grey"><color rgba="0.3 0.3 0.3 1"/></material></visual>
  </link>
  <link name="segment1">
    <inertial><origin xyz="0.346153846 0 0"/><mass value="0.1"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="0.00399408284" iyz="0" izz="0.00399408284"/></inertial>
    <visual><origin xyz="0.346153846 0 0"/><geometry><box size="0.692307692 0.02 0.02"/></geometry>
      <material name="segment1_colour"><color rgba="0.2 0.4 0.8 1"/></material></visual>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base"/><child link="segment1"/>
    <origin xyz="0.000000000 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.0471975512" upper="1.0471975512" effort="100" velocity="20"/>
  </joint>
  <link name="segment2">
    <inertial><origin xyz="0.115384615 0 0"/><mass value="0.1"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="0.000443786982" iyz="0" izz="0.000443786982"/></inertial>
    <visual><origin xyz="0.115384615 0 0"/><geometry><box size="0.230769231 0.02 0.02"/></geometry>
      <material name="segment2_colour"><color rgba="0.3 0.6 0.3 1"/></material></visual>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="segment1"/><child link="segment2"/>
    <origin xyz="0.692307692 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.0471975512" upper="1.0471975512" effort="100" velocity="20"/>
  </joint>
  <link name="segment3">
    <inertial><origin xyz="0.038461538 0 0"/><mass value="0.1"/>
      <inertia ixx="1e-06" ixy="0" ixz="0" iyy="4.93096647e-05" iyz="0" izz="4.93096647e-05"/></inertial>
    <visual><origin xyz="0.038461538 0 0"/><geometry><box size="0.076923077 0.02 0.02"/></geometry>
      <material name="segment3_colour"><color rgba="0.8 0.5 0.2 1"/></material></visual>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="segment2"/><child link="segment3"/>
    <origin xyz="0.230769231 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.0471975512" upper="1.0471975512" effort="100" velocity="20"/>
  </joint>
  <link name="hand">
    <visual><geometry><sphere radius="0.015"/></geometry>
      <material name="hand_black"><color rgba="0.1 0.1 0.1 1"/></material></visual>
  </link>
  <joint name="hand_weld" type="fixed"><parent link="segment3"/><child link="hand"/><origin xyz="0.076923077 0 0"/></joint>
</robot>
