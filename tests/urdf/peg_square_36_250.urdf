<?xml version="1.0"?>
<!--
  Test part: a 36 mm square peg, 250 mm long, standing in
  peg_square_hole_40_200deep.urdf (2 mm to spare on every side, its bottom
  2 mm above the floor: z in [-0.198, 0.052]). Extracted (margin 0.01)
  needs its bottom above z = 0.01: a straight lift of 0.208 m.
-->
<robot name="peg">
  <link name="base"/>

  <joint name="to_peg" type="fixed">
    <parent link="base"/>
    <child link="peg"/>
    <origin xyz="0 0 -0.073" rpy="0 0 0"/>
  </joint>
  <link name="peg">
    <collision>
      <geometry>
        <box size="0.036 0.036 0.25"/>
      </geometry>
    </collision>
  </link>
</robot>
