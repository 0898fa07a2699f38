<?xml version="1.0"?>
<!--
  Error: link rod has a collision cylinder with radius NaN.
-->
<robot name="nonfinite_dimension">
  <link name="base">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.2 0.2 0.1"/>
      </geometry>
    </collision>
  </link>
  <link name="rod">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="NaN" length="0.2"/>
      </geometry>
    </collision>
  </link>
  <joint name="base_to_rod" type="fixed">
    <parent link="base"/>
    <child link="rod"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
</robot>
