<?xml version="1.0"?>
<!-- Two walls 0.1 m thick at x = 0 and x = 0.8, each with a level slot
     0.1 m high (z in [0.45, 0.55]) and 0.8 m wide, at y in [-0.4, 0.4] in the
     first and y in [0.6, 1.4] in the second: a flat part passes both only
     held level, sliding sideways between them. Written for this project
     (MIT OR Apache-2.0). -->
<robot name="two_slots">
  <link name="first">
    <collision>
      <origin xyz="0 0.5 1.275"/>
      <geometry><box size="0.1 5 1.45"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.5 -0.275"/>
      <geometry><box size="0.1 5 1.45"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -1.2 0.5"/>
      <geometry><box size="0.1 1.6 0.1"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 1.7 0.5"/>
      <geometry><box size="0.1 2.6 0.1"/></geometry>
    </collision>
  </link>
  <link name="second_wall">
    <collision>
      <origin xyz="0.8 0.5 1.275"/>
      <geometry><box size="0.1 5 1.45"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.8 0.5 -0.275"/>
      <geometry><box size="0.1 5 1.45"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.8 -0.7 0.5"/>
      <geometry><box size="0.1 2.6 0.1"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.8 2.2 0.5"/>
      <geometry><box size="0.1 1.6 0.1"/></geometry>
    </collision>
  </link>
  <joint name="second" type="fixed"><parent link="first"/><child link="second_wall"/></joint>
</robot>
