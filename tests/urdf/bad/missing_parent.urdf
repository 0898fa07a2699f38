<?xml version="1.0"?>
<!--
  Error: joint j1 names parent link 'ghost', which does not exist.
-->
<robot name="missing_parent">
  <link name="base">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.2 0.2 0.1"/>
      </geometry>
    </collision>
  </link>
  <link name="arm">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
    </collision>
  </link>
  <joint name="j1" type="fixed">
    <parent link="ghost"/>
    <child link="arm"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
</robot>
