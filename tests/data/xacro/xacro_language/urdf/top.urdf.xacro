<?xml version="1.0"?>
<!-- Written for wearplace's tests (CC0): the xacro constructs the real packages here do not use, for the
     fuzz target's seeds: an include with a name space, blocks, forwarded parameters, YAML, element and
     attribute. -->
<robot name="language" xmlns:xacro="http://wiki.ros.org/xacro">
  <xacro:arg name="prefix" default="l_"/>
  <xacro:property name="outer" value="1.5"/>
  <xacro:include filename="$(find xacro_language)/urdf/inc.xacro" ns="lib"/>
  <xacro:property name="cfg" value="${xacro.load_yaml('$(find xacro_language)/config/params.yaml')}"/>
  <xacro:property name="body"><inertial><mass value="${lib.inner}"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></xacro:property>
  <link name="$(arg prefix)base"/>
  <xacro:lib.box_link name="$(arg prefix)${cfg.arm.names[0]}" size="${cfg['arm']['n'] * 0.1}">
    <origin xyz="0 0 ${-cfg.arm.offset if cfg.arm.offset > 0 else 0}" rpy="0 0 ${cfg.arm.reach}"/>
    <extras><xacro:insert_block name="body"/></extras>
  </xacro:lib.box_link>
  <joint name="j1" type="revolute">
    <parent link="$(arg prefix)base"/><child link="$(arg prefix)a"/>
    <axis xyz="0 0 1"/><limit lower="${radians(-170)}" upper="${radians(170)}" effort="${python.sum([10, 2.5])}" velocity="${pi}"/>
  </joint>
  <xacro:macro name="frame" params="name">
    <link name="${name}"/>
    <joint name="${name}_joint" type="fixed"><parent link="$(arg prefix)a"/><child link="${name}"/></joint>
  </xacro:macro>
  <xacro:if value="${cfg.arm.s == '3' and len(cfg.arm.names) == 2}"><xacro:frame name="kept"/></xacro:if>
  <xacro:unless value="true"><xacro:frame name="dropped"/></xacro:unless>
  <xacro:element xacro:name="link"><xacro:attribute name="name" value="made_$(eval 1 + 1)"/></xacro:element>
  <joint name="made_joint" type="fixed"><parent link="$(arg prefix)a"/><child link="made_2"/></joint>
  <link name="escaped" note="$${not evaluated} $$(arg x)"/>
  <joint name="escaped_joint" type="fixed"><parent link="$(arg prefix)a"/><child link="escaped"/></joint>
</robot>
