<?xml version="1.0"?>
<!--
  Test world: a 40 mm square blind hole, 60 mm deep, its top at z = 0,
  centred on the z axis (four 50 mm thick walls and a 20 mm floor at
  z = -0.080..-0.060). World box: x, y in [-0.07, 0.07], z in [-0.08, 0].
-->
<robot name="square_hole">
  <link name="base"/>

  <joint name="to_floor" type="fixed">
    <parent link="base"/>
    <child link="floor"/>
    <origin xyz="0 0 -0.07" rpy="0 0 0"/>
  </joint>
  <link name="floor">
    <collision>
      <geometry>
        <box size="0.14 0.14 0.02"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_pos_x" type="fixed">
    <parent link="base"/>
    <child link="wall_pos_x"/>
    <origin xyz="0.045 0 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="wall_pos_x">
    <collision>
      <geometry>
        <box size="0.05 0.14 0.06"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_neg_x" type="fixed">
    <parent link="base"/>
    <child link="wall_neg_x"/>
    <origin xyz="-0.045 0 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="wall_neg_x">
    <collision>
      <geometry>
        <box size="0.05 0.14 0.06"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_pos_y" type="fixed">
    <parent link="base"/>
    <child link="wall_pos_y"/>
    <origin xyz="0 0.045 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="wall_pos_y">
    <collision>
      <geometry>
        <box size="0.04 0.05 0.06"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_neg_y" type="fixed">
    <parent link="base"/>
    <child link="wall_neg_y"/>
    <origin xyz="0 -0.045 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="wall_neg_y">
    <collision>
      <geometry>
        <box size="0.04 0.05 0.06"/>
      </geometry>
    </collision>
  </link>
</robot>
