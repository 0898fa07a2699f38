<?xml version="1.0"?>
<!--
  Test part: a cylinder peg, 36 mm diameter, 100 mm long, in
  peg_round_hole_12gon.urdf (2 mm to spare; z in [-0.058, 0.042]).
  Straight lift out (margin 0.01): 0.068 m.
-->
<robot name="peg">
  <link name="base"/>

  <joint name="to_peg" type="fixed">
    <parent link="base"/>
    <child link="peg"/>
    <origin xyz="0 0 -0.008" rpy="0 0 0"/>
  </joint>
  <link name="peg">
    <collision>
      <geometry>
        <cylinder radius="0.018" length="0.1"/>
      </geometry>
    </collision>
  </link>
</robot>
