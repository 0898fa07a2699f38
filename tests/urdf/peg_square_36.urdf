<?xml version="1.0"?>
<!--
  Test part: a 36 mm square peg, 100 mm long, standing in
  peg_square_hole_40.urdf (2 mm to spare on every side, its bottom 2 mm above
  the floor: z in [-0.058, 0.042]). Extracted (margin 0.01) needs its
  bottom above z = 0.01: a straight lift of 0.068 m.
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
        <box size="0.036 0.036 0.1"/>
      </geometry>
    </collision>
  </link>
</robot>
