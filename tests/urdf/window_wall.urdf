<?xml version="1.0"?>
<!-- A wall 0.02 m thick across x = 0, 2 m square, with a square window
     0.16 m across at its centre (y and z in [-0.08, 0.08]), larger than
     the tests' bounds: the only way from one side to the other is the
     window. Written for this project (MIT OR Apache-2.0). -->
<robot name="window_wall">
  <link name="wall">
    <collision>
      <origin xyz="0 0 0.54"/>
      <geometry><box size="0.02 2 0.92"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.54"/>
      <geometry><box size="0.02 2 0.92"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.54 0"/>
      <geometry><box size="0.02 0.92 0.16"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.54 0"/>
      <geometry><box size="0.02 0.92 0.16"/></geometry>
    </collision>
  </link>
</robot>
