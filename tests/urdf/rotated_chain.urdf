<?xml version="1.0"?>
<!--
  Valid: three fixed joints with rotations, to check transform composition
  order (world_T_child = world_T_parent * Trans(xyz) * Rz(yaw) * Ry(pitch) * Rx(roll)).

  Expected world poses (computed with numpy):
    l1: position (1, 0, 0)   R = Rz(pi/2)
    l2: position (1, 1, 0)   R = Rz(pi/2) * Rx(pi/2) = [[0 0 1] [1 0 0] [0 1 0]]
    l3: position (2, 1, 0)   R = same as l2
    (l2's local z is world +x, so the 1 m step l2 -> l3 goes along world +x.
    The wrong order Rx(pi/2) * Rz(pi/2) would put l3 at (1, 0, 0).)
-->
<robot name="rotated_chain">
  <link name="base">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
    </collision>
  </link>
  <link name="l1">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
    </collision>
  </link>
  <link name="l2">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
    </collision>
  </link>
  <link name="l3">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
    </collision>
  </link>
  <joint name="base_to_l1" type="fixed">
    <parent link="base"/>
    <child link="l1"/>
    <origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/>
  </joint>
  <joint name="l1_to_l2" type="fixed">
    <parent link="l1"/>
    <child link="l2"/>
    <origin xyz="1 0 0" rpy="1.5707963267948966 0 0"/>
  </joint>
  <joint name="l2_to_l3" type="fixed">
    <parent link="l2"/>
    <child link="l3"/>
    <origin xyz="0 0 1" rpy="0 0 0"/>
  </joint>
</robot>
