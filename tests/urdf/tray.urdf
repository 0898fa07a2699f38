<?xml version="1.0"?>
<!-- A flat tray 0.6 x 0.6 x 0.04 m. Written for this project (MIT OR Apache-2.0). -->
<robot name="tray">
  <link name="tray">
    <collision>
      <geometry><box size="0.6 0.6 0.04"/></geometry>
    </collision>
  </link>
</robot>
