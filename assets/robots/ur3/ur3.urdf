<?xml version="1.0"?>
<!--
  Universal Robots UR3 (CB3), built-in robot of wearplace.

  Written from the published parameters (UR's DH table for the CB3 UR3; masses and centres of mass
  from UR; inertia tensors are the cylinder approximations of the UR ROS 2 description) in the ROS 2
  URDF convention: joint angles equal the UR controller's. base_link is the mounting frame (x forward,
  z up); "base" is UR's own Base frame (base_link turned by pi about z); tool0 is the tool flange frame
  (z out of the flange). Limits: UR3 user manual and Table 1 of Kot et al. (2021).

  Collision and visual shapes are approximate cylinders of the link housings and tubes (base 128 mm
  diameter, shoulder r 45 mm, upper arm r 35 mm, elbow r 40 mm, forearm r 30 mm, wrists r 32 mm).
  No meshes: any URDF consumer loads this file as is.
-->
<robot name="ur3">
  <link name="base_link"/>
  <link name="base_link_inertia">
    <inertial>
      <mass value="2.0"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="0.0030532" ixy="0" ixz="0" iyy="0.0030532" iyz="0" izz="0.005625"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.064" length="0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.064" length="0.1"/></geometry>
    </collision>
  </link>
  <link name="shoulder_link">
    <inertial>
      <mass value="2.0"/>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <inertia ixx="0.0080932" ixy="0" ixz="0" iyy="0.0080932" iyz="0" izz="0.005625"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.1"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 -0.06 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.13"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 -0.06 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.045" length="0.13"/></geometry>
    </collision>
  </link>
  <link name="upper_arm_link">
    <inertial>
      <mass value="3.42"/>
      <origin xyz="-0.11365 0 0.1157" rpy="0 0 0"/>
      <inertia ixx="0.0096188" ixy="0" ixz="0" iyy="0.0217285" iyz="0" izz="0.0217285"/>
    </inertial>
    <visual>
      <origin xyz="-0.121825 0 0.12" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.035" length="0.24365"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.121825 0 0.12" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.035" length="0.24365"/></geometry>
    </collision>
  </link>
  <link name="forearm_link">
    <inertial>
      <mass value="1.26"/>
      <origin xyz="-0.16325 0 0.0238" rpy="0 0 0"/>
      <inertia ixx="0.0035438" ixy="0" ixz="0" iyy="0.0065468" iyz="0" izz="0.0065468"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.12"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.12"/></geometry>
    </collision>
    <visual>
      <origin xyz="-0.106625 0 0.027" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.21325"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.106625 0 0.027" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.03" length="0.21325"/></geometry>
    </collision>
  </link>
  <link name="wrist_1_link">
    <inertial>
      <mass value="0.8"/>
      <origin xyz="0 -0.01 0" rpy="0 0 0"/>
      <inertia ixx="0.0016106" ixy="0" ixz="0" iyy="0.0016106" iyz="0" izz="0.00225"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.032" length="0.11"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.032" length="0.11"/></geometry>
    </collision>
  </link>
  <link name="wrist_2_link">
    <inertial>
      <mass value="0.8"/>
      <origin xyz="0 0.01 0" rpy="0 0 0"/>
      <inertia ixx="0.0015722" ixy="0" ixz="0" iyy="0.0015722" iyz="0" izz="0.00225"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.032" length="0.09"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.032" length="0.09"/></geometry>
    </collision>
  </link>
  <link name="wrist_3_link">
    <inertial>
      <mass value="0.35"/>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <inertia ixx="0.00013627" ixy="0" ixz="0" iyy="0.00013627" iyz="0" izz="0.0001792"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.032" length="0.04"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.032" length="0.04"/></geometry>
    </collision>
  </link>
  <link name="flange"/>
  <link name="tool0"/>
  <link name="base"/>
  <joint name="base_link-base_link_inertia" type="fixed">
    <parent link="base_link"/>
    <child link="base_link_inertia"/>
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </joint>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link_inertia"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.1519" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="56" velocity="3.141592653589793"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="56" velocity="3.141592653589793"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.24365 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="3.141592653589793"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.21325 0 0.11235" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="12" velocity="6.283185307179586"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 -0.08535 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="12" velocity="6.283185307179586"/>
  </joint>
  <joint name="wrist_3_joint" type="continuous">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0.0819 0" rpy="1.5707963267948966 3.141592653589793 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit effort="12" velocity="6.283185307179586"/>
  </joint>
  <joint name="wrist_3-flange" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="flange"/>
    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 -1.5707963267948966"/>
  </joint>
  <joint name="flange-tool0" type="fixed">
    <parent link="flange"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>
  <joint name="base_link-base_fixed_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base"/>
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </joint>
</robot>
