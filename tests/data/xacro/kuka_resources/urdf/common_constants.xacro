<?xml version="1.0"?>
<robot xmlns:xacro="http://wiki.ros.org/xacro">

  <xacro:property name="DEG2RAD" value="0.017453292519943295" />

</robot>
