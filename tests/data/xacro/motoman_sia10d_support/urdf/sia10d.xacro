<?xml version="1.0" ?>

<robot name="motoman_sia10d" xmlns:xacro="http://ros.org/wiki/xacro">
	<xacro:include filename="$(find motoman_sia10d_support)/urdf/sia10d_macro.xacro" />
	<xacro:motoman_sia10d prefix=""/>
</robot>

