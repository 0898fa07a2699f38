<?xml version="1.0"?>
<!--
  Error: joint j1 names child link 'ghost', which does not exist.
-->
<robot name="missing_child">
  <link name="base">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.2 0.2 0.1"/>
      </geometry>
    </collision>
  </link>
  <joint name="j1" type="fixed">
    <parent link="base"/>
    <child link="ghost"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
</robot>
