<?xml version="1.0"?>
<!--
  Test part: a 37 mm square peg, 150 mm long, in peg_square_hole_40_deep.urdf
  (1.5 mm to spare each side; z in [-0.078, 0.072]). Straight lift out
  (margin 0.01): 0.088 m.
-->
<robot name="peg">
  <link name="base"/>

  <joint name="to_peg" type="fixed">
    <parent link="base"/>
    <child link="peg"/>
    <origin xyz="0 0 -0.003" rpy="0 0 0"/>
  </joint>
  <link name="peg">
    <collision>
      <geometry>
        <box size="0.037 0.037 0.15"/>
      </geometry>
    </collision>
  </link>
</robot>
