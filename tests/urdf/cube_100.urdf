<?xml version="1.0"?>
<!-- A 0.1 m cube. Written for this project (MIT OR Apache-2.0). -->
<robot name="cube_100">
  <link name="cube">
    <collision>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
    </collision>
  </link>
</robot>
