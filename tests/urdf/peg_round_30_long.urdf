<?xml version="1.0"?>
<!--
  Test part: a cylinder peg, 30 mm diameter, 240 mm long, in
  peg_square_hole_34_shallow.urdf (2 mm to spare; z in [-0.038, 0.202]).
  Straight lift out (margin 0.01): 0.048 m.
-->
<robot name="peg">
  <link name="base"/>

  <joint name="to_peg" type="fixed">
    <parent link="base"/>
    <child link="peg"/>
    <origin xyz="0 0 0.082" rpy="0 0 0"/>
  </joint>
  <link name="peg">
    <collision>
      <geometry>
        <cylinder radius="0.015" length="0.24"/>
      </geometry>
    </collision>
  </link>
</robot>
