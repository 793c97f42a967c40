<?xml version="1.0"?>
<robot xmlns:xacro="http://wiki.ros.org/xacro">
  <xacro:property name="inner" value="${outer * 2}"/>
  <xacro:macro name="box_link" params="name size:=0.1 color:=^|grey *origin **extra">
    <link name="${name}">
      <visual><xacro:insert_block name="origin"/><geometry><box size="${size} ${size} ${size}"/></geometry></visual>
      <collision><xacro:insert_block name="origin"/><geometry><box size="${size} ${size} ${size}"/></geometry></collision>
      <xacro:insert_block name="extra"/>
    </link>
  </xacro:macro>
</robot>
