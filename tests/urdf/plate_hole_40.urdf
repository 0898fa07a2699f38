<?xml version="1.0"?>
<!--
  Test world: a 30 mm plate in the x = 0 plane, 1 m square, with a round
  through hole along x: sixteen 200 mm deep boxes whose inner faces are
  tangent to a 20 mm radius circle about the x axis (a regular 16-gon),
  and four boxes for the rest of the plate.
-->
<robot name="plate_hole">
  <link name="base"/>
  <joint name="to_rim_0" type="fixed">
    <parent link="base"/>
    <child link="rim_0"/>
    <origin xyz="0 0.120000 0.000000" rpy="0.000000000 0 0"/>
  </joint>
  <link name="rim_0">
    <collision>
      <geometry>
        <box size="0.03 0.2 0.087521"/>
      </geometry>
    </collision>
  </link>
  <joint name="to_rim_1" type="fixed">
    <parent link="base"/>
    <child link="rim_1"/>
    <origin xyz="0 0.110866 0.045922" rpy="0.392699082 0 0"/>
  </joint>
  <link name="rim_1">
    <collision>
      <geometry>
        <box size="0.03 0.2 0.087521"/>
      </geometry>
    </collision>
  </link>
  <joint name="to_rim_2" type="fixed">
    <parent link="base"/>
    <child link="rim_2"/>
    <origin xyz="0 0.084853 0.084853" rpy="0.785398163 0 0"/>
  </joint>
  <link name="rim_2">
    <collision>
      <geometry>
        <box size="0.03 0.2 0.087521"/>
      </geometry>
    </collision>
  </link>
  <joint name="to_rim_3" type="fixed">
    <parent link="base"/>
    <child link="rim_3"/>
    <origin xyz="0 0.045922 0.110866" rpy="1.178097245 0 0"/>
  </joint>
  <link name="rim_3">
    <collision>
      <geometry>
        <box size="0.03 0.2 0.087521"/>
      </geometry>
    </collision>
  </link>
  <joint name="to_rim_4" type="fixed">
    <parent link="base"/>
    <child link="rim_4"/>
    <origin xyz="0 0.000000 0.120000" rpy="1.570796327 0 0"/>
  </joint>
  <link name="rim_4">
    <collision>
      <geometry>
        <box size="0.03 0.2 0.087521"/>
      </geometry>
    </collision>
  </link>
  <joint name="to_rim_5" type="fixed">
    <parent link="base"/>
    <child link="rim_5"/>
    <origin xyz="0 -0.045922 0.110866" rpy="1.963495408 0 0"/>
  </joint>
  <link name="rim_5">
    <collision>
      <geometry>
        <box size="0.03 0.2 0.087521"/>
      </geometry>
    </collision>
  </link>
  <joint name="to_rim_6" type="fixed">
    <parent link="base"/>
    <child link="rim_6"/>
    <origin xyz="0 -0.084853 0.084853" rpy="2.356194490 0 0"/>
  </joint>
  <link name="rim_6">
    <collision>
      <geometry>
        <box size="0.03 0.2 0.087521"/>
      </geometry>
    </collision>
  </link>
  <joint name="to_rim_7" type="fixed">
    <parent link="base"/>
    <child link="rim_7"/>
    <origin xyz="0 -0.110866 0.045922" rpy="2.748893572 0 0"/>
  </joint>
  <link name="rim_7">
    <collision>
      <geometry>
        <box size="0.03 0.2 0.087521"/>
      </geometry>
    </collision>
  </link>
  <joint name="to_rim_8" type="fixed">
    <parent link="base"/>
    <child link="rim_8"/>
    <origin xyz="0 -0.120000 0.000000" rpy="3.141592654 0 0"/>
  </joint>
  <link name="rim_8">
    <collision>
      <geometry>
        <box size="0.03 0.2 0.087521"/>
      </geometry>
    </collision>
  </link>
  <joint name="to_rim_9" type="fixed">
    <parent link="base"/>
    <child link="rim_9"/>
    <origin xyz="0 -0.110866 -0.045922" rpy="3.534291735 0 0"/>
  </joint>
  <link name="rim_9">
    <collision>
      <geometry>
        <box size="0.03 0.2 0.087521"/>
      </geometry>
    </collision>
  </link>
  <joint name="to_rim_10" type="fixed">
    <parent link="base"/>
    <child link="rim_10"/>
    <origin xyz="0 -0.084853 -0.084853" rpy="3.926990817 0 0"/>
  </joint>
  <link name="rim_10">
    <collision>
      <geometry>
        <box size="0.03 0.2 0.087521"/>
      </geometry>
    </collision>
  </link>
  <joint name="to_rim_11" type="fixed">
    <parent link="base"/>
    <child link="rim_11"/>
    <origin xyz="0 -0.045922 -0.110866" rpy="4.319689899 0 0"/>
  </joint>
  <link name="rim_11">
    <collision>
      <geometry>
        <box size="0.03 0.2 0.087521"/>
      </geometry>
    </collision>
  </link>
  <joint name="to_rim_12" type="fixed">
    <parent link="base"/>
    <child link="rim_12"/>
    <origin xyz="0 -0.000000 -0.120000" rpy="4.712388980 0 0"/>
  </joint>
  <link name="rim_12">
    <collision>
      <geometry>
        <box size="0.03 0.2 0.087521"/>
      </geometry>
    </collision>
  </link>
  <joint name="to_rim_13" type="fixed">
    <parent link="base"/>
    <child link="rim_13"/>
    <origin xyz="0 0.045922 -0.110866" rpy="5.105088062 0 0"/>
  </joint>
  <link name="rim_13">
    <collision>
      <geometry>
        <box size="0.03 0.2 0.087521"/>
      </geometry>
    </collision>
  </link>
  <joint name="to_rim_14" type="fixed">
    <parent link="base"/>
    <child link="rim_14"/>
    <origin xyz="0 0.084853 -0.084853" rpy="5.497787144 0 0"/>
  </joint>
  <link name="rim_14">
    <collision>
      <geometry>
        <box size="0.03 0.2 0.087521"/>
      </geometry>
    </collision>
  </link>
  <joint name="to_rim_15" type="fixed">
    <parent link="base"/>
    <child link="rim_15"/>
    <origin xyz="0 0.110866 -0.045922" rpy="5.890486225 0 0"/>
  </joint>
  <link name="rim_15">
    <collision>
      <geometry>
        <box size="0.03 0.2 0.087521"/>
      </geometry>
    </collision>
  </link>
  <joint name="to_plate_0" type="fixed">
    <parent link="base"/>
    <child link="plate_0"/>
    <origin xyz="0 0.000000 0.330000" rpy="0 0 0"/>
  </joint>
  <link name="plate_0">
    <collision>
      <geometry>
        <box size="0.03 1.000000 0.340000"/>
      </geometry>
    </collision>
  </link>
  <joint name="to_plate_1" type="fixed">
    <parent link="base"/>
    <child link="plate_1"/>
    <origin xyz="0 0.000000 -0.330000" rpy="0 0 0"/>
  </joint>
  <link name="plate_1">
    <collision>
      <geometry>
        <box size="0.03 1.000000 0.340000"/>
      </geometry>
    </collision>
  </link>
  <joint name="to_plate_2" type="fixed">
    <parent link="base"/>
    <child link="plate_2"/>
    <origin xyz="0 0.330000 0.000000" rpy="0 0 0"/>
  </joint>
  <link name="plate_2">
    <collision>
      <geometry>
        <box size="0.03 0.340000 0.320000"/>
      </geometry>
    </collision>
  </link>
  <joint name="to_plate_3" type="fixed">
    <parent link="base"/>
    <child link="plate_3"/>
    <origin xyz="0 -0.330000 0.000000" rpy="0 0 0"/>
  </joint>
  <link name="plate_3">
    <collision>
      <geometry>
        <box size="0.03 0.340000 0.320000"/>
      </geometry>
    </collision>
  </link>
</robot>
