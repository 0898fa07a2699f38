<?xml version="1.0"?>
<!--
  Test world: an L-shaped channel, 40 mm square, in a block (x in
  [-0.05, 0.25], y in [-0.05, 0.05], z in [-0.2, 0]): a tunnel along x at
  z in [-0.18, -0.14] from x = -0.02 to 0.2, and a shaft up from its far
  end (x in [0.16, 0.2]) to the top. cube_36.urdf starts at the tunnel's
  near end (0, 0, -0.16): slide 0.18 m along x, then lift 0.178 m plus the
  goal margin up the shaft.
-->
<robot name="l_channel">
  <link name="base"/>

  <joint name="to_floor" type="fixed">
    <parent link="base"/>
    <child link="floor"/>
    <origin xyz="0.1 0 -0.19" rpy="0 0 0"/>
  </joint>
  <link name="floor">
    <collision>
      <geometry>
        <box size="0.3 0.1 0.02"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_tunnel_pos_y" type="fixed">
    <parent link="base"/>
    <child link="tunnel_pos_y"/>
    <origin xyz="0.1 0.035 -0.16" rpy="0 0 0"/>
  </joint>
  <link name="tunnel_pos_y">
    <collision>
      <geometry>
        <box size="0.3 0.03 0.04"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_tunnel_neg_y" type="fixed">
    <parent link="base"/>
    <child link="tunnel_neg_y"/>
    <origin xyz="0.1 -0.035 -0.16" rpy="0 0 0"/>
  </joint>
  <link name="tunnel_neg_y">
    <collision>
      <geometry>
        <box size="0.3 0.03 0.04"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_tunnel_end" type="fixed">
    <parent link="base"/>
    <child link="tunnel_end"/>
    <origin xyz="-0.035 0 -0.16" rpy="0 0 0"/>
  </joint>
  <link name="tunnel_end">
    <collision>
      <geometry>
        <box size="0.03 0.04 0.04"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_shaft_end" type="fixed">
    <parent link="base"/>
    <child link="shaft_end"/>
    <origin xyz="0.225 0 -0.16" rpy="0 0 0"/>
  </joint>
  <link name="shaft_end">
    <collision>
      <geometry>
        <box size="0.05 0.04 0.04"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_roof" type="fixed">
    <parent link="base"/>
    <child link="roof"/>
    <origin xyz="0.055 0 -0.07" rpy="0 0 0"/>
  </joint>
  <link name="roof">
    <collision>
      <geometry>
        <box size="0.21 0.1 0.14"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_shaft_pos_x" type="fixed">
    <parent link="base"/>
    <child link="shaft_pos_x"/>
    <origin xyz="0.225 0 -0.07" rpy="0 0 0"/>
  </joint>
  <link name="shaft_pos_x">
    <collision>
      <geometry>
        <box size="0.05 0.1 0.14"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_shaft_pos_y" type="fixed">
    <parent link="base"/>
    <child link="shaft_pos_y"/>
    <origin xyz="0.18 0.035 -0.07" rpy="0 0 0"/>
  </joint>
  <link name="shaft_pos_y">
    <collision>
      <geometry>
        <box size="0.04 0.03 0.14"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_shaft_neg_y" type="fixed">
    <parent link="base"/>
    <child link="shaft_neg_y"/>
    <origin xyz="0.18 -0.035 -0.07" rpy="0 0 0"/>
  </joint>
  <link name="shaft_neg_y">
    <collision>
      <geometry>
        <box size="0.04 0.03 0.14"/>
      </geometry>
    </collision>
  </link>
</robot>
