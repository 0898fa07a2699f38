<?xml version="1.0"?>
<!-- A 40 mm cube, for tests of edge validation. Written for this project (MIT OR Apache-2.0). -->
<robot name="small_box">
  <link name="cube">
    <collision>
      <geometry><box size="0.04 0.04 0.04"/></geometry>
    </collision>
  </link>
</robot>
