<?xml version="1.0"?>
<!--
  Test world: a 34 mm square blind hole, 40 mm deep, top at z = 0.
  World box: x, y in [-0.067, 0.067], z in [-0.06, 0].
-->
<robot name="square_hole">
  <link name="base"/>

  <joint name="to_floor" type="fixed">
    <parent link="base"/>
    <child link="floor"/>
    <origin xyz="0 0 -0.05" rpy="0 0 0"/>
  </joint>
  <link name="floor">
    <collision>
      <geometry>
        <box size="0.134 0.134 0.02"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_pos_x" type="fixed">
    <parent link="base"/>
    <child link="wall_pos_x"/>
    <origin xyz="0.042 0 -0.02" rpy="0 0 0"/>
  </joint>
  <link name="wall_pos_x">
    <collision>
      <geometry>
        <box size="0.05 0.134 0.04"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_neg_x" type="fixed">
    <parent link="base"/>
    <child link="wall_neg_x"/>
    <origin xyz="-0.042 0 -0.02" rpy="0 0 0"/>
  </joint>
  <link name="wall_neg_x">
    <collision>
      <geometry>
        <box size="0.05 0.134 0.04"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_pos_y" type="fixed">
    <parent link="base"/>
    <child link="wall_pos_y"/>
    <origin xyz="0 0.042 -0.02" rpy="0 0 0"/>
  </joint>
  <link name="wall_pos_y">
    <collision>
      <geometry>
        <box size="0.034 0.05 0.04"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_neg_y" type="fixed">
    <parent link="base"/>
    <child link="wall_neg_y"/>
    <origin xyz="0 -0.042 -0.02" rpy="0 0 0"/>
  </joint>
  <link name="wall_neg_y">
    <collision>
      <geometry>
        <box size="0.034 0.05 0.04"/>
      </geometry>
    </collision>
  </link>
</robot>
