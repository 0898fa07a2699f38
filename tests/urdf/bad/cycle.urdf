<?xml version="1.0"?>
<!--
  Error: a and b are each other's parent (a_to_b, b_to_a): a cycle.
  base has no joints, so there is exactly one root (base) and every link
  has at most one parent; only the cycle is wrong.
-->
<robot name="cycle">
  <link name="base">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.2 0.2 0.1"/>
      </geometry>
    </collision>
  </link>
  <link name="a">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
    </collision>
  </link>
  <link name="b">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
    </collision>
  </link>
  <joint name="a_to_b" type="fixed">
    <parent link="a"/>
    <child link="b"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
  <joint name="b_to_a" type="fixed">
    <parent link="b"/>
    <child link="a"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
</robot>
