<?xml version="1.0"?>
<!-- A 2 mm plate across x = 0, larger than the test's bounds: no way around
     it. Written for this project (MIT OR Apache-2.0). -->
<robot name="thin_wall">
  <link name="wall">
    <collision>
      <geometry><box size="0.002 2 2"/></geometry>
    </collision>
  </link>
</robot>
