<?xml version="1.0"?>
<!--
  A point robot: one link 'point' with a sphere of radius 0.001 at its
  origin, so the part's centre is the root link's origin.
  Used by examples/simple_rrt.rs.
-->
<robot name="point">
  <link name="point">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.001"/>
      </geometry>
    </collision>
  </link>
</robot>
