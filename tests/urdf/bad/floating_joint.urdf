<?xml version="1.0"?>
<!--
  Unsupported: joint 'free' is of type floating (6 DOF).
-->
<robot name="floating_joint">
  <link name="base">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.2 0.2 0.1"/>
      </geometry>
    </collision>
  </link>
  <link name="body">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
    </collision>
  </link>
  <joint name="free" type="floating">
    <parent link="base"/>
    <child link="body"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
</robot>
