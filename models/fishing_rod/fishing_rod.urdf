<?xml version="1.0"?>
<!-- Written by python -m drake_curio.experiments.fishing_rod.model; its docstring gives the dimensions. -->
<robot name="fishing_rod" xmlns:drake="http://drake.mit.edu">
  <link name="base"/>
  <link name="turret">
    <inertial><origin xyz="0.025000 0 0"/><mass value="1.0"/><inertia ixx="1.250000e-03" ixy="0" ixz="0" iyy="8.333333e-04" iyz="0" izz="8.333333e-04"/></inertial>
    <visual><origin xyz="0.025000 0 0" rpy="0 1.5707963268 0"/><geometry><cylinder radius="0.05" length="0.05"/></geometry><material name="turret_colour"><color rgba="0.3 0.3 0.35 1"/></material></visual>
  </link>
  <joint name="joint1" type="revolute"><parent link="base"/><child link="turret"/><origin xyz="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3.0" upper="3.0" effort="1000" velocity="100"/></joint>
  <link name="upper_arm">
    <inertial><origin xyz="0.150000 0 0"/><mass value="0.8"/><inertia ixx="3.600000e-04" ixy="0" ixz="0" iyy="6.180000e-03" iyz="0" izz="6.180000e-03"/></inertial>
    <visual><origin xyz="0.150000 0 0" rpy="0 1.5707963268 0"/><geometry><cylinder radius="0.03" length="0.3"/></geometry><material name="upper_arm_colour"><color rgba="0.2 0.4 0.8 1"/></material></visual>
  </link>
  <joint name="joint2" type="revolute"><parent link="turret"/><child link="upper_arm"/><origin xyz="0 0 0.05"/><axis xyz="0 1 0"/><limit lower="-3.0" upper="3.0" effort="1000" velocity="100"/></joint>
  <link name="forearm">
    <inertial><origin xyz="0.150000 0 0"/><mass value="0.5"/><inertia ixx="1.562500e-04" ixy="0" ixz="0" iyy="3.828125e-03" iyz="0" izz="3.828125e-03"/></inertial>
    <visual><origin xyz="0.150000 0 0" rpy="0 1.5707963268 0"/><geometry><cylinder radius="0.025" length="0.3"/></geometry><material name="forearm_colour"><color rgba="0.2 0.5 0.85 1"/></material></visual>
  </link>
  <joint name="joint3" type="revolute"><parent link="upper_arm"/><child link="forearm"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/><limit lower="-3.0" upper="3.0" effort="1000" velocity="100"/></joint>
  <link name="wrist">
    <inertial><origin xyz="0.020000 0 0"/><mass value="0.1"/><inertia ixx="2.000000e-05" ixy="0" ixz="0" iyy="2.333333e-05" iyz="0" izz="2.333333e-05"/></inertial>
    <visual><origin xyz="0.020000 0 0" rpy="0 1.5707963268 0"/><geometry><cylinder radius="0.02" length="0.04"/></geometry><material name="wrist_colour"><color rgba="0.3 0.3 0.35 1"/></material></visual>
  </link>
  <joint name="joint4" type="revolute"><parent link="forearm"/><child link="wrist"/><origin xyz="0.3 0 0"/><axis xyz="1 0 0"/><limit lower="-3.0" upper="3.0" effort="1000" velocity="100"/></joint>
  <link name="hand">
    <inertial><origin xyz="0.020000 0 0"/><mass value="0.1"/><inertia ixx="2.000000e-05" ixy="0" ixz="0" iyy="2.333333e-05" iyz="0" izz="2.333333e-05"/></inertial>
    <visual><origin xyz="0.020000 0 0" rpy="0 1.5707963268 0"/><geometry><cylinder radius="0.02" length="0.04"/></geometry><material name="hand_colour"><color rgba="0.3 0.3 0.35 1"/></material></visual>
  </link>
  <joint name="joint5" type="revolute"><parent link="wrist"/><child link="hand"/><origin xyz="0.04 0 0"/><axis xyz="0 1 0"/><limit lower="-3.0" upper="3.0" effort="1000" velocity="100"/></joint>
  <link name="rod">
    <inertial><origin xyz="0.500000 0 0"/><mass value="0.15"/><inertia ixx="4.800000e-06" ixy="0" ixz="0" iyy="1.250240e-02" iyz="0" izz="1.250240e-02"/></inertial>
    <visual><origin xyz="0.500000 0 0" rpy="0 1.5707963268 0"/><geometry><cylinder radius="0.008" length="1.0"/></geometry><material name="rod_colour"><color rgba="0.55 0.35 0.15 1"/></material></visual>
  </link>
  <joint name="joint6" type="revolute"><parent link="hand"/><child link="rod"/><origin xyz="0.04 0 0"/><axis xyz="0 0 1"/><limit lower="-3.0" upper="3.0" effort="1000" velocity="100"/></joint>
  <link name="line0">
    <inertial><origin xyz="0 0 -0.037500"/><mass value="0.003"/><inertia ixx="1.406250e-06" ixy="0" ixz="0" iyy="1.406250e-06" iyz="0" izz="1e-10"/></inertial>
    <visual><origin xyz="0 0 -0.037500"/><geometry><cylinder radius="0.002" length="0.075000"/></geometry><material name="line_colour"><color rgba="0.92 0.92 0.85 1"/></material></visual>
  </link>
  <drake:joint name="line_joint0" type="universal"><parent link="rod"/><child link="line0"/><origin xyz="1.0 0 0"/><dynamics damping="0.005"/></drake:joint>
  <link name="line1">
    <inertial><origin xyz="0 0 -0.037500"/><mass value="0.003"/><inertia ixx="1.406250e-06" ixy="0" ixz="0" iyy="1.406250e-06" iyz="0" izz="1e-10"/></inertial>
    <visual><origin xyz="0 0 -0.037500"/><geometry><cylinder radius="0.002" length="0.075000"/></geometry><material name="line_colour"><color rgba="0.92 0.92 0.85 1"/></material></visual>
  </link>
  <drake:joint name="line_joint1" type="universal"><parent link="line0"/><child link="line1"/><origin xyz="0 0 -0.075000"/><dynamics damping="0.005"/></drake:joint>
  <link name="line2">
    <inertial><origin xyz="0 0 -0.037500"/><mass value="0.003"/><inertia ixx="1.406250e-06" ixy="0" ixz="0" iyy="1.406250e-06" iyz="0" izz="1e-10"/></inertial>
    <visual><origin xyz="0 0 -0.037500"/><geometry><cylinder radius="0.002" length="0.075000"/></geometry><material name="line_colour"><color rgba="0.92 0.92 0.85 1"/></material></visual>
  </link>
  <drake:joint name="line_joint2" type="universal"><parent link="line1"/><child link="line2"/><origin xyz="0 0 -0.075000"/><dynamics damping="0.005"/></drake:joint>
  <link name="line3">
    <inertial><origin xyz="0 0 -0.037500"/><mass value="0.003"/><inertia ixx="1.406250e-06" ixy="0" ixz="0" iyy="1.406250e-06" iyz="0" izz="1e-10"/></inertial>
    <visual><origin xyz="0 0 -0.037500"/><geometry><cylinder radius="0.002" length="0.075000"/></geometry><material name="line_colour"><color rgba="0.92 0.92 0.85 1"/></material></visual>
  </link>
  <drake:joint name="line_joint3" type="universal"><parent link="line2"/><child link="line3"/><origin xyz="0 0 -0.075000"/><dynamics damping="0.005"/></drake:joint>
  <link name="line4">
    <inertial><origin xyz="0 0 -0.037500"/><mass value="0.003"/><inertia ixx="1.406250e-06" ixy="0" ixz="0" iyy="1.406250e-06" iyz="0" izz="1e-10"/></inertial>
    <visual><origin xyz="0 0 -0.037500"/><geometry><cylinder radius="0.002" length="0.075000"/></geometry><material name="line_colour"><color rgba="0.92 0.92 0.85 1"/></material></visual>
  </link>
  <drake:joint name="line_joint4" type="universal"><parent link="line3"/><child link="line4"/><origin xyz="0 0 -0.075000"/><dynamics damping="0.005"/></drake:joint>
  <link name="line5">
    <inertial><origin xyz="0 0 -0.037500"/><mass value="0.003"/><inertia ixx="1.406250e-06" ixy="0" ixz="0" iyy="1.406250e-06" iyz="0" izz="1e-10"/></inertial>
    <visual><origin xyz="0 0 -0.037500"/><geometry><cylinder radius="0.002" length="0.075000"/></geometry><material name="line_colour"><color rgba="0.92 0.92 0.85 1"/></material></visual>
  </link>
  <drake:joint name="line_joint5" type="universal"><parent link="line4"/><child link="line5"/><origin xyz="0 0 -0.075000"/><dynamics damping="0.005"/></drake:joint>
  <link name="line6">
    <inertial><origin xyz="0 0 -0.037500"/><mass value="0.003"/><inertia ixx="1.406250e-06" ixy="0" ixz="0" iyy="1.406250e-06" iyz="0" izz="1e-10"/></inertial>
    <visual><origin xyz="0 0 -0.037500"/><geometry><cylinder radius="0.002" length="0.075000"/></geometry><material name="line_colour"><color rgba="0.92 0.92 0.85 1"/></material></visual>
  </link>
  <drake:joint name="line_joint6" type="universal"><parent link="line5"/><child link="line6"/><origin xyz="0 0 -0.075000"/><dynamics damping="0.005"/></drake:joint>
  <link name="line7">
    <inertial><origin xyz="0 0 -0.037500"/><mass value="0.003"/><inertia ixx="1.406250e-06" ixy="0" ixz="0" iyy="1.406250e-06" iyz="0" izz="1e-10"/></inertial>
    <visual><origin xyz="0 0 -0.037500"/><geometry><cylinder radius="0.002" length="0.075000"/></geometry><material name="line_colour"><color rgba="0.92 0.92 0.85 1"/></material></visual>
  </link>
  <drake:joint name="line_joint7" type="universal"><parent link="line6"/><child link="line7"/><origin xyz="0 0 -0.075000"/><dynamics damping="0.005"/></drake:joint>
  <link name="hook">
    <inertial><mass value="0.015"/><inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/></inertial>
    <visual><geometry><sphere radius="0.015"/></geometry><material name="hook_colour"><color rgba="0.85 0.1 0.1 1"/></material></visual>
  </link>
  <joint name="hook_weld" type="fixed"><parent link="line7"/><child link="hook"/><origin xyz="0 0 -0.075000"/></joint>
</robot>
