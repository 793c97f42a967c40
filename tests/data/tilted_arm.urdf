<?xml version="1.0"?>
<!--
  A deliberately awkward test arm: tilted and unnormalised joint axes, a tilted prismatic joint,
  off-diagonal inertias in rotated inertial frames, a massive fixed side branch (two links deep),
  links between two moving joints, and massive and massless fixed frames past the tip.
-->
<robot name="tilted_arm">
  <link name="world"/>
  <link name="pedestal">
    <inertial>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="0.3" ixy="0" ixz="0" iyy="0.3" iyz="0" izz="0.1"/>
    </inertial>
  </link>
  <joint name="world-pedestal" type="fixed">
    <parent link="world"/>
    <child link="pedestal"/>
    <origin xyz="0.1 -0.05 0" rpy="0 0 0.3"/>
  </joint>

  <link name="link1">
    <inertial>
      <origin xyz="0.02 0.01 0.08" rpy="0.3 -0.2 0.5"/>
      <mass value="3.1"/>
      <inertia ixx="0.021" ixy="0.0012" ixz="-0.0008" iyy="0.018" iyz="0.0005" izz="0.012"/>
    </inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="pedestal"/>
    <child link="link1"/>
    <origin xyz="0 0 0.35" rpy="0.1 0.05 -0.2"/>
    <axis xyz="0.2 -0.1 3"/>
    <limit lower="-3" upper="3" effort="120" velocity="2.5"/>
  </joint>

  <!-- massive fixed side branch on link1: a camera mount and the camera on it -->
  <link name="camera_mount">
    <inertial>
      <origin xyz="0.05 0 0.02" rpy="0 0.4 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.002" ixy="0.0003" ixz="0" iyy="0.003" iyz="0.0001" izz="0.0025"/>
    </inertial>
  </link>
  <joint name="link1-camera_mount" type="fixed">
    <parent link="link1"/>
    <child link="camera_mount"/>
    <origin xyz="0.07 0.12 0.1" rpy="0.5 0 1.0"/>
  </joint>
  <link name="camera">
    <inertial>
      <origin xyz="0 0.03 0" rpy="0 0 0"/>
      <mass value="0.45"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0005"/>
    </inertial>
  </link>
  <joint name="camera_mount-camera" type="fixed">
    <parent link="camera_mount"/>
    <child link="camera"/>
    <origin xyz="0.1 0 0.05" rpy="0 -0.3 0"/>
  </joint>

  <link name="link2">
    <inertial>
      <origin xyz="0.15 0 0.02" rpy="0 1.2 0.1"/>
      <mass value="2.4"/>
      <inertia ixx="0.004" ixy="-0.0002" ixz="0.0003" iyy="0.031" iyz="0.0001" izz="0.030"/>
    </inertial>
  </link>
  <joint name="j2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.03 0 0.12" rpy="1.4 0 0.2"/>
    <axis xyz="0 0 -2"/>
    <limit lower="-2.5" upper="2.5" effort="100" velocity="2.0"/>
  </joint>

  <!-- a link between two moving joints, fixed to link2 -->
  <link name="slide_housing">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0015"/>
    </inertial>
  </link>
  <joint name="link2-slide_housing" type="fixed">
    <parent link="link2"/>
    <child link="slide_housing"/>
    <origin xyz="0.3 0.01 0" rpy="0 0 0.15"/>
  </joint>

  <link name="slider">
    <inertial>
      <origin xyz="0.04 0 0" rpy="0.2 0.3 0.4"/>
      <mass value="1.3"/>
      <inertia ixx="0.0021" ixy="0.0001" ixz="0.0002" iyy="0.0042" iyz="-0.0003" izz="0.0038"/>
    </inertial>
  </link>
  <joint name="j3" type="prismatic">
    <parent link="slide_housing"/>
    <child link="slider"/>
    <origin xyz="0.02 0 0.01" rpy="0 0.2 0"/>
    <axis xyz="1 0.4 -0.3"/>
    <limit lower="-0.1" upper="0.2" effort="300" velocity="0.5"/>
  </joint>

  <link name="link4">
    <inertial>
      <origin xyz="0 0.02 0.03" rpy="-0.6 0 0.25"/>
      <mass value="0.8"/>
      <inertia ixx="0.0011" ixy="0.00005" ixz="0" iyy="0.0009" iyz="0.00004" izz="0.0007"/>
    </inertial>
  </link>
  <joint name="j4" type="continuous">
    <parent link="slider"/>
    <child link="link4"/>
    <origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0.6 0.6 0.1"/>
    <limit effort="20" velocity="4"/>
  </joint>

  <link name="link5">
    <inertial>
      <origin xyz="0.01 0 0.02" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.0006" ixy="0" ixz="0.00002" iyy="0.0005" iyz="0" izz="0.0004"/>
    </inertial>
  </link>
  <joint name="j5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0.05 0.06" rpy="-0.4 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="15" velocity="3"/>
  </joint>

  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.01" rpy="0.1 0.1 0.1"/>
      <mass value="0.2"/>
      <inertia ixx="0.0001" ixy="0.00001" ixz="0" iyy="0.00012" iyz="0" izz="0.00008"/>
    </inertial>
  </link>
  <joint name="j6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.07" rpy="0 0 0.7"/>
    <axis xyz="-0.2 0.1 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="5"/>
  </joint>

  <!-- the tip and frames past it: a massive gripper body and a massless marker -->
  <link name="tool0"/>
  <joint name="link6-tool0" type="fixed">
    <parent link="link6"/>
    <child link="tool0"/>
    <origin xyz="0 0.01 0.03" rpy="0.2 -0.1 0.3"/>
  </joint>
  <link name="gripper">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0.5 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.0009" ixy="0.00002" ixz="0.00001" iyy="0.0008" iyz="0" izz="0.0005"/>
    </inertial>
  </link>
  <joint name="tool0-gripper" type="fixed">
    <parent link="tool0"/>
    <child link="gripper"/>
    <origin xyz="0 0 0.02" rpy="0 0 0.4"/>
  </joint>
  <link name="marker"/>
  <joint name="gripper-marker" type="fixed">
    <parent link="gripper"/>
    <child link="marker"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
</robot>
