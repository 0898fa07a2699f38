<?xml version="1.0"?>
<!--
  An empty room: the cube [0, 5]^3 (metres) closed by six walls 0.1 thick
  that start 0.01 beyond each face, so a point robot's centre can reach
  every corner of the cube, e.g. (0, 0, 0) and (5, 5, 5). Each wall spans
  the full outside extent [-0.11, 5.11] in its two in-plane directions.
  Joint origins are the wall centres. Used by examples/simple_rrt.rs.
-->
<robot name="room">
  <link name="room"/>

  <joint name="room_to_wall_neg_x" type="fixed">
    <parent link="room"/>
    <child link="wall_neg_x"/>
    <origin xyz="-0.06 2.5 2.5" rpy="0 0 0"/>
  </joint>
  <link name="wall_neg_x">
    <collision>
      <geometry>
        <box size="0.1 5.22 5.22"/>
      </geometry>
    </collision>
  </link>

  <joint name="room_to_wall_pos_x" type="fixed">
    <parent link="room"/>
    <child link="wall_pos_x"/>
    <origin xyz="5.06 2.5 2.5" rpy="0 0 0"/>
  </joint>
  <link name="wall_pos_x">
    <collision>
      <geometry>
        <box size="0.1 5.22 5.22"/>
      </geometry>
    </collision>
  </link>

  <joint name="room_to_wall_neg_y" type="fixed">
    <parent link="room"/>
    <child link="wall_neg_y"/>
    <origin xyz="2.5 -0.06 2.5" rpy="0 0 0"/>
  </joint>
  <link name="wall_neg_y">
    <collision>
      <geometry>
        <box size="5.22 0.1 5.22"/>
      </geometry>
    </collision>
  </link>

  <joint name="room_to_wall_pos_y" type="fixed">
    <parent link="room"/>
    <child link="wall_pos_y"/>
    <origin xyz="2.5 5.06 2.5" rpy="0 0 0"/>
  </joint>
  <link name="wall_pos_y">
    <collision>
      <geometry>
        <box size="5.22 0.1 5.22"/>
      </geometry>
    </collision>
  </link>

  <joint name="room_to_wall_neg_z" type="fixed">
    <parent link="room"/>
    <child link="wall_neg_z"/>
    <origin xyz="2.5 2.5 -0.06" rpy="0 0 0"/>
  </joint>
  <link name="wall_neg_z">
    <collision>
      <geometry>
        <box size="5.22 5.22 0.1"/>
      </geometry>
    </collision>
  </link>

  <joint name="room_to_wall_pos_z" type="fixed">
    <parent link="room"/>
    <child link="wall_pos_z"/>
    <origin xyz="2.5 2.5 5.06" rpy="0 0 0"/>
  </joint>
  <link name="wall_pos_z">
    <collision>
      <geometry>
        <box size="5.22 5.22 0.1"/>
      </geometry>
    </collision>
  </link>
</robot>
