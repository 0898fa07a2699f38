<?xml version="1.0"?>
<!-- Test part: a 36 mm cube centred on its link frame (l_channel.urdf). -->
<robot name="cube">
  <link name="base">
    <collision>
      <geometry>
        <box size="0.036 0.036 0.036"/>
      </geometry>
    </collision>
  </link>
</robot>
