<?xml version="1.0"?>
<!--
  Test world: a round blind hole approximated by twelve 20 mm thick boxes
  whose inner faces are tangent to a 20 mm radius circle (a regular
  12-gon), 60 mm deep, top at z = 0; floor at z = -0.080..-0.060.
-->
<robot name="round_hole">
  <link name="base"/>

  <joint name="to_floor" type="fixed">
    <parent link="base"/>
    <child link="floor"/>
    <origin xyz="0 0 -0.07" rpy="0 0 0"/>
  </joint>
  <link name="floor">
    <collision>
      <geometry>
        <box size="0.1 0.1 0.02"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_0" type="fixed">
    <parent link="base"/>
    <child link="wall_0"/>
    <origin xyz="0.03 0 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="wall_0">
    <collision>
      <geometry>
        <box size="0.02 0.0254359 0.06"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_1" type="fixed">
    <parent link="base"/>
    <child link="wall_1"/>
    <origin xyz="0.0259808 0.015 -0.03" rpy="0 0 0.52359877559829882"/>
  </joint>
  <link name="wall_1">
    <collision>
      <geometry>
        <box size="0.02 0.0254359 0.06"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_2" type="fixed">
    <parent link="base"/>
    <child link="wall_2"/>
    <origin xyz="0.015 0.0259808 -0.03" rpy="0 0 1.0471975511965976"/>
  </joint>
  <link name="wall_2">
    <collision>
      <geometry>
        <box size="0.02 0.0254359 0.06"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_3" type="fixed">
    <parent link="base"/>
    <child link="wall_3"/>
    <origin xyz="1.83697e-18 0.03 -0.03" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="wall_3">
    <collision>
      <geometry>
        <box size="0.02 0.0254359 0.06"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_4" type="fixed">
    <parent link="base"/>
    <child link="wall_4"/>
    <origin xyz="-0.015 0.0259808 -0.03" rpy="0 0 2.0943951023931953"/>
  </joint>
  <link name="wall_4">
    <collision>
      <geometry>
        <box size="0.02 0.0254359 0.06"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_5" type="fixed">
    <parent link="base"/>
    <child link="wall_5"/>
    <origin xyz="-0.0259808 0.015 -0.03" rpy="0 0 2.6179938779914944"/>
  </joint>
  <link name="wall_5">
    <collision>
      <geometry>
        <box size="0.02 0.0254359 0.06"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_6" type="fixed">
    <parent link="base"/>
    <child link="wall_6"/>
    <origin xyz="-0.03 3.67394e-18 -0.03" rpy="0 0 3.1415926535897931"/>
  </joint>
  <link name="wall_6">
    <collision>
      <geometry>
        <box size="0.02 0.0254359 0.06"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_7" type="fixed">
    <parent link="base"/>
    <child link="wall_7"/>
    <origin xyz="-0.0259808 -0.015 -0.03" rpy="0 0 3.6651914291880918"/>
  </joint>
  <link name="wall_7">
    <collision>
      <geometry>
        <box size="0.02 0.0254359 0.06"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_8" type="fixed">
    <parent link="base"/>
    <child link="wall_8"/>
    <origin xyz="-0.015 -0.0259808 -0.03" rpy="0 0 4.1887902047863905"/>
  </joint>
  <link name="wall_8">
    <collision>
      <geometry>
        <box size="0.02 0.0254359 0.06"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_9" type="fixed">
    <parent link="base"/>
    <child link="wall_9"/>
    <origin xyz="-5.51091e-18 -0.03 -0.03" rpy="0 0 4.7123889803846897"/>
  </joint>
  <link name="wall_9">
    <collision>
      <geometry>
        <box size="0.02 0.0254359 0.06"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_10" type="fixed">
    <parent link="base"/>
    <child link="wall_10"/>
    <origin xyz="0.015 -0.0259808 -0.03" rpy="0 0 5.2359877559829888"/>
  </joint>
  <link name="wall_10">
    <collision>
      <geometry>
        <box size="0.02 0.0254359 0.06"/>
      </geometry>
    </collision>
  </link>

  <joint name="to_wall_11" type="fixed">
    <parent link="base"/>
    <child link="wall_11"/>
    <origin xyz="0.0259808 -0.015 -0.03" rpy="0 0 5.7595865315812871"/>
  </joint>
  <link name="wall_11">
    <collision>
      <geometry>
        <box size="0.02 0.0254359 0.06"/>
      </geometry>
    </collision>
  </link>
</robot>
