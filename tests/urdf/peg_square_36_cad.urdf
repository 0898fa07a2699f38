<?xml version="1.0"?>
<!--
  Test part: peg_square_36.urdf as a CAD export might give it, its frame
  left at the world origin and its box placed where the peg stands in
  peg_square_hole_40_tilted.urdf: the box's origin is that hole frame's
  pose times (0, 0, -0.008), rpy (0.4, -0.3, 0.2). At the identity start
  the peg stands in the tilted hole; it leaves along its box's z axis,
  neither a world axis nor one of its link frame.
-->
<robot name="peg_cad">
  <link name="base">
    <collision>
      <origin xyz="0.301515207 0.103485857 -0.207039385" rpy="0.4 -0.3 0.2"/>
      <geometry>
        <box size="0.036 0.036 0.1"/>
      </geometry>
    </collision>
  </link>
</robot>
