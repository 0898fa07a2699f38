<?xml version="1.0"?>
<!--
  Test world: a 40 mm square blind hole, 80 mm deep, top at z = 0.
  World box: x, y in [-0.07, 0.07], z in [-0.10, 0].
-->
<robot name="square_hole">
  <link name="base"/>

  <joint name="to_floor" type="fixed">
    <parent link="base"/>
    <child link="floor"/>
    <origin xyz="0 0 -0.09" rpy="0 0 0"/>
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
    <origin xyz="0.045 0 -0.04" rpy="0 0 0"/>
  </joint>
  <link name="wall_pos_x">
    <collision>
      <geometry>
        <box size="0.05 0.14 0.08"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_neg_x" type="fixed">
    <parent link="base"/>
    <child link="wall_neg_x"/>
    <origin xyz="-0.045 0 -0.04" rpy="0 0 0"/>
  </joint>
  <link name="wall_neg_x">
    <collision>
      <geometry>
        <box size="0.05 0.14 0.08"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_pos_y" type="fixed">
    <parent link="base"/>
    <child link="wall_pos_y"/>
    <origin xyz="0 0.045 -0.04" rpy="0 0 0"/>
  </joint>
  <link name="wall_pos_y">
    <collision>
      <geometry>
        <box size="0.04 0.05 0.08"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_neg_y" type="fixed">
    <parent link="base"/>
    <child link="wall_neg_y"/>
    <origin xyz="0 -0.045 -0.04" rpy="0 0 0"/>
  </joint>
  <link name="wall_neg_y">
    <collision>
      <geometry>
        <box size="0.04 0.05 0.08"/>
      </geometry>
    </collision>
  </link>
</robot>
