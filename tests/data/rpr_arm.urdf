<?xml version="1.0"?>
<!-- A spatial arm with a prismatic joint between two revolute ones (RPRR), for
     redopt's tests of mixed joints: a turntable, a telescopic boom, a pitching
     and a yawing wrist. -->
<robot name="rprr">
  <link name="base"/>
  <link name="turret">
    <inertial><origin xyz="0 0 0.1"/><mass value="4"/>
      <inertia ixx="0.05" iyy="0.05" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="boom">
    <inertial><origin xyz="0.2 0 0"/><mass value="2"/>
      <inertia ixx="0.004" iyy="0.03" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="forearm">
    <inertial><origin xyz="0.15 0 0"/><mass value="1"/>
      <inertia ixx="0.001" iyy="0.008" izz="0.008" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="hand">
    <inertial><origin xyz="0.05 0 0"/><mass value="0.5"/>
      <inertia ixx="0.0005" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <link name="tool"/>
  <joint name="yaw" type="revolute">
    <parent link="base"/><child link="turret"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="2" effort="80"/>
  </joint>
  <joint name="extend" type="prismatic">
    <parent link="turret"/><child link="boom"/><origin xyz="0 0 0.3" rpy="0 -0.3 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.1" upper="0.6" velocity="0.5" effort="200"/>
  </joint>
  <joint name="pitch" type="revolute">
    <parent link="boom"/><child link="forearm"/><origin xyz="0.4 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="2" effort="40"/>
  </joint>
  <joint name="wrist" type="revolute">
    <parent link="forearm"/><child link="hand"/><origin xyz="0.3 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" velocity="3" effort="20"/>
  </joint>
  <joint name="tool_mount" type="fixed">
    <parent link="hand"/><child link="tool"/><origin xyz="0.1 0 0"/>
  </joint>
</robot>
