<?xml version="1.0"?>
<robot name="small" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="m" value="1"/>
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1" rpy="0 0 1.5707963267948966"/>
    <axis xyz="1 0 0"/>
    <limit effort="20" lower="-3" upper="3" velocity="1"/>
    <dynamics damping="0.5" friction="0.2"/>
  </joint>
  <link name="l1">
    <inertial><origin xyz="0.1 0 0"/><mass value="2"/>
      <inertia ixx="0.001" iyy="0.002" izz="0.003" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="f1" type="fixed">
    <parent link="l1"/><child link="l1b"/><origin xyz="0 0 0.2"/>
  </joint>
  <link name="l1b">
    <inertial><mass value="1"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="j2" type="continuous">
    <parent link="l1"/><child link="l2"/><origin xyz="0.3 0 0"/><axis xyz="0 0 1"/>
  </joint>
  <link name="l2">
    <inertial><mass value="1"/>
      <inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="b" type="revolute">
    <parent link="l2"/><child link="br"/><origin xyz="0 0 0.5"/><axis xyz="0 1 0"/>
    <limit effort="1" velocity="1"/>
  </joint>
  <link name="br">
    <inertial><mass value="0.5"/>
      <inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="tcp_joint" type="fixed"><parent link="l2"/><child link="tcp"/></joint>
  <link name="tcp"/>
</robot>
name: small
urdf: small.urdf
tip_link: l2
motor: { rotor_inertia: 1.0e-5, gear_ratio: 50, torque_limits: [-1, 1] }
friction: { viscous: 1.0e-4 }
