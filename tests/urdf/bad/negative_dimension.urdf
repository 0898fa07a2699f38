<?xml version="1.0"?>
<!--
  Error: link plate has a collision box with a negative size (y = -0.2).
-->
<robot name="negative_dimension">
  <link name="base">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.2 0.2 0.1"/>
      </geometry>
    </collision>
  </link>
  <link name="plate">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.1 -0.2 0.3"/>
      </geometry>
    </collision>
  </link>
  <joint name="base_to_plate" type="fixed">
    <parent link="base"/>
    <child link="plate"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
</robot>
