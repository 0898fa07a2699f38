<?xml version="1.0"?>
<!--
  Test world: peg_square_hole_40.urdf (a 40 mm square blind hole, 60 mm
  deep) tilted and moved: its frame `base` sits at xyz (0.3, 0.1, -0.2),
  rpy (0.4, -0.3, 0.2) in the world. peg_square_36.urdf started at that
  same pose stands in it as it stands in the upright hole, and comes out
  along its own z axis, which is no world axis.
-->
<robot name="square_hole_tilted">
  <link name="world"/>

  <joint name="tilt" type="fixed">
    <parent link="world"/>
    <child link="base"/>
    <origin xyz="0.3 0.1 -0.2" rpy="0.4 -0.3 0.2"/>
  </joint>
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
