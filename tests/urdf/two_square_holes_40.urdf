<?xml version="1.0"?>
<!--
  Test world: two copies of peg_square_hole_40.urdf (40 mm square blind
  holes, 60 mm deep, tops at z = 0), one centred on the z axis, the other
  at x = 0.2 (links b_*). peg_square_36.urdf moves from the first hole to
  the pose 0.2,0,0,0,0,0 in the second: 2 mm to spare at both ends.
-->
<robot name="two_square_holes">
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


  <joint name="to_b_floor" type="fixed">
    <parent link="base"/>
    <child link="b_floor"/>
    <origin xyz="0.2 0.0 -0.07" rpy="0 0 0"/>
  </joint>
  <link name="b_floor">
    <collision>
      <geometry>
        <box size="0.14 0.14 0.02"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_b_wall_pos_x" type="fixed">
    <parent link="base"/>
    <child link="b_wall_pos_x"/>
    <origin xyz="0.245 0.0 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="b_wall_pos_x">
    <collision>
      <geometry>
        <box size="0.05 0.14 0.06"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_b_wall_neg_x" type="fixed">
    <parent link="base"/>
    <child link="b_wall_neg_x"/>
    <origin xyz="0.155 0.0 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="b_wall_neg_x">
    <collision>
      <geometry>
        <box size="0.05 0.14 0.06"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_b_wall_pos_y" type="fixed">
    <parent link="base"/>
    <child link="b_wall_pos_y"/>
    <origin xyz="0.2 0.045 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="b_wall_pos_y">
    <collision>
      <geometry>
        <box size="0.04 0.05 0.06"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_b_wall_neg_y" type="fixed">
    <parent link="base"/>
    <child link="b_wall_neg_y"/>
    <origin xyz="0.2 -0.045 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="b_wall_neg_y">
    <collision>
      <geometry>
        <box size="0.04 0.05 0.06"/>
      </geometry>
    </collision>
  </link>
</robot>
