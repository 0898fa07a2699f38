<?xml version="1.0"?>
<!--
  Test part: a cylinder peg, 36 mm diameter, 150 mm long, along its own z
  axis, centred on its link's origin (plate_hole_40.urdf's hole has 2 mm
  to spare all round).
-->
<robot name="peg">
  <link name="peg">
    <collision>
      <geometry>
        <cylinder radius="0.018" length="0.15"/>
      </geometry>
    </collision>
  </link>
</robot>
