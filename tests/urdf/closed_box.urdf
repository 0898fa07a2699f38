<?xml version="1.0"?>
<!--
  A closed box around the installed SM-465 mainshaft (test world: no way out).
  The mainshaft at its installed pose spans x, z in [-0.12, 0.12] about the
  axis x = 0, z = 0.48, i.e. x in [-0.12, 0.12], z in [0.36, 0.60], and
  y in [0.16, 0.82]. The box's inside is x in [-0.15, 0.15],
  y in [0.13, 0.85], z in [0.33, 0.63] (0.03 of clearance on every side);
  its six walls are 0.02 thick and each spans the full outside extent in its
  two in-plane directions, so neighbouring walls overlap along the edges and
  the box is sealed. Outside box: x in [-0.17, 0.17], y in [0.11, 0.87],
  z in [0.31, 0.65]. Joint origins are the wall centres.
-->
<robot name="closed_box">
  <link name="box"/>

  <joint name="box_to_floor" type="fixed">
    <parent link="box"/>
    <child link="floor"/>
    <origin xyz="0 0.49 0.32" rpy="0 0 0"/>
  </joint>
  <link name="floor">
    <collision>
      <geometry>
        <box size="0.34 0.76 0.02"/>
      </geometry>
    </collision>
  </link>

  <joint name="box_to_lid" type="fixed">
    <parent link="box"/>
    <child link="lid"/>
    <origin xyz="0 0.49 0.64" rpy="0 0 0"/>
  </joint>
  <link name="lid">
    <collision>
      <geometry>
        <box size="0.34 0.76 0.02"/>
      </geometry>
    </collision>
  </link>

  <joint name="box_to_wall_neg_x" type="fixed">
    <parent link="box"/>
    <child link="wall_neg_x"/>
    <origin xyz="-0.16 0.49 0.48" rpy="0 0 0"/>
  </joint>
  <link name="wall_neg_x">
    <collision>
      <geometry>
        <box size="0.02 0.76 0.34"/>
      </geometry>
    </collision>
  </link>

  <joint name="box_to_wall_pos_x" type="fixed">
    <parent link="box"/>
    <child link="wall_pos_x"/>
    <origin xyz="0.16 0.49 0.48" rpy="0 0 0"/>
  </joint>
  <link name="wall_pos_x">
    <collision>
      <geometry>
        <box size="0.02 0.76 0.34"/>
      </geometry>
    </collision>
  </link>

  <joint name="box_to_wall_front" type="fixed">
    <parent link="box"/>
    <child link="wall_front"/>
    <origin xyz="0 0.12 0.48" rpy="0 0 0"/>
  </joint>
  <link name="wall_front">
    <collision>
      <geometry>
        <box size="0.34 0.02 0.34"/>
      </geometry>
    </collision>
  </link>

  <joint name="box_to_wall_rear" type="fixed">
    <parent link="box"/>
    <child link="wall_rear"/>
    <origin xyz="0 0.86 0.48" rpy="0 0 0"/>
  </joint>
  <link name="wall_rear">
    <collision>
      <geometry>
        <box size="0.34 0.02 0.34"/>
      </geometry>
    </collision>
  </link>
</robot>
