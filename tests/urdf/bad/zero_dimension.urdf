<?xml version="1.0"?>
<!--
  Error: link ball has a collision sphere of radius 0.
-->
<robot name="zero_dimension">
  <link name="base">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.2 0.2 0.1"/>
      </geometry>
    </collision>
  </link>
  <link name="ball">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0"/>
      </geometry>
    </collision>
  </link>
  <joint name="base_to_ball" type="fixed">
    <parent link="base"/>
    <child link="ball"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
</robot>
