<?xml version="1.0"?>
<!--
  Test world: a 40 mm square blind hole, 200 mm deep, top at z = 0, centred
  on the z axis (four 30 mm thick walls and a 20 mm floor at
  z = -0.220..-0.200). World box: x, y in [-0.05, 0.05], z in [-0.22, 0].
  A part beside the block is nearer the peg's start (in the planner's
  metric) than the top of the hole is.
-->
<robot name="square_hole_200">
  <link name="base"/>

  <joint name="to_floor" type="fixed">
    <parent link="base"/>
    <child link="floor"/>
    <origin xyz="0 0 -0.21" rpy="0 0 0"/>
  </joint>
  <link name="floor">
    <collision>
      <geometry>
        <box size="0.1 0.1 0.02"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_pos_x" type="fixed">
    <parent link="base"/>
    <child link="wall_pos_x"/>
    <origin xyz="0.035 0 -0.1" rpy="0 0 0"/>
  </joint>
  <link name="wall_pos_x">
    <collision>
      <geometry>
        <box size="0.03 0.1 0.2"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_neg_x" type="fixed">
    <parent link="base"/>
    <child link="wall_neg_x"/>
    <origin xyz="-0.035 0 -0.1" rpy="0 0 0"/>
  </joint>
  <link name="wall_neg_x">
    <collision>
      <geometry>
        <box size="0.03 0.1 0.2"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_pos_y" type="fixed">
    <parent link="base"/>
    <child link="wall_pos_y"/>
    <origin xyz="0 0.035 -0.1" rpy="0 0 0"/>
  </joint>
  <link name="wall_pos_y">
    <collision>
      <geometry>
        <box size="0.04 0.03 0.2"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_neg_y" type="fixed">
    <parent link="base"/>
    <child link="wall_neg_y"/>
    <origin xyz="0 -0.035 -0.1" rpy="0 0 0"/>
  </joint>
  <link name="wall_neg_y">
    <collision>
      <geometry>
        <box size="0.04 0.03 0.2"/>
      </geometry>
    </collision>
  </link>
</robot>
