<?xml version="1.0"?>
<!--
  SM-465 case and installed countershaft (static world).
  Generated from sm465-geometry.md (simplified SM-465 transmission model).
  Frame convention (world): x across the case (0 on the shafts' axes),
  y along the shafts from the front end wall (y = 0 at its outer face),
  z up from the underside of the base plate. Units: metres, radians.
  Every part is its own link, attached to the root link 'case' by a fixed
  joint whose origin is the part's centre in the world. Countershaft axis:
  world y at x = 0, z = 0.25 (joint rpy roll = -pi/2: local z = world +y).
-->
<!-- Collision meshes written by examples/sm465_meshes.rs: cylinders as polygons circumscribed with vertices at most 0.00001 m outside the circle. -->
<robot name="sm465_case">
  <!-- Picture colours (sRGB 128 128 128 and 214 150 40). The case is half
       transparent so that the shafts inside it stay visible. -->
  <material name="case">
    <color rgba="0.50196 0.50196 0.50196 0.5"/>
  </material>
  <material name="countershaft">
    <color rgba="0.83922 0.58824 0.15686 1"/>
  </material>

  <link name="case"/>

  <!-- Case: 17 boxes (size = full extents, joint origin = box centre) -->
  <joint name="case_to_base_plate" type="fixed">
    <parent link="case"/>
    <child link="base_plate"/>
    <origin xyz="0 0.33 0.0125" rpy="0 0 0"/>
  </joint>
  <link name="base_plate">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.37 0.61 0.025"/>
      </geometry>
      <material name="case"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/base_plate_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_side_wall_pos_x" type="fixed">
    <parent link="case"/>
    <child link="side_wall_pos_x"/>
    <origin xyz="0.1975 0.33 0.325" rpy="0 0 0"/>
  </joint>
  <link name="side_wall_pos_x">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.025 0.61 0.65"/>
      </geometry>
      <material name="case"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/side_wall_pos_x_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_side_wall_neg_x" type="fixed">
    <parent link="case"/>
    <child link="side_wall_neg_x"/>
    <origin xyz="-0.1975 0.33 0.325" rpy="0 0 0"/>
  </joint>
  <link name="side_wall_neg_x">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.025 0.61 0.65"/>
      </geometry>
      <material name="case"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/side_wall_neg_x_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_front_wall_bottom" type="fixed">
    <parent link="case"/>
    <child link="front_wall_bottom"/>
    <origin xyz="0 0.0125 0.085" rpy="0 0 0"/>
  </joint>
  <link name="front_wall_bottom">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.42 0.025 0.17"/>
      </geometry>
      <material name="case"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/front_wall_bottom_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_front_wall_lower_panel_pos_x" type="fixed">
    <parent link="case"/>
    <child link="front_wall_lower_panel_pos_x"/>
    <origin xyz="0.145 0.0125 0.25" rpy="0 0 0"/>
  </joint>
  <link name="front_wall_lower_panel_pos_x">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.13 0.025 0.16"/>
      </geometry>
      <material name="case"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/front_wall_lower_panel_pos_x_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_front_wall_lower_panel_neg_x" type="fixed">
    <parent link="case"/>
    <child link="front_wall_lower_panel_neg_x"/>
    <origin xyz="-0.145 0.0125 0.25" rpy="0 0 0"/>
  </joint>
  <link name="front_wall_lower_panel_neg_x">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.13 0.025 0.16"/>
      </geometry>
      <material name="case"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/front_wall_lower_panel_neg_x_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_front_wall_middle_bar" type="fixed">
    <parent link="case"/>
    <child link="front_wall_middle_bar"/>
    <origin xyz="0 0.0125 0.365" rpy="0 0 0"/>
  </joint>
  <link name="front_wall_middle_bar">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.42 0.025 0.07"/>
      </geometry>
      <material name="case"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/front_wall_middle_bar_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_front_wall_upper_panel_pos_x" type="fixed">
    <parent link="case"/>
    <child link="front_wall_upper_panel_pos_x"/>
    <origin xyz="0.145 0.0125 0.48" rpy="0 0 0"/>
  </joint>
  <link name="front_wall_upper_panel_pos_x">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.13 0.025 0.16"/>
      </geometry>
      <material name="case"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/front_wall_upper_panel_pos_x_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_front_wall_upper_panel_neg_x" type="fixed">
    <parent link="case"/>
    <child link="front_wall_upper_panel_neg_x"/>
    <origin xyz="-0.145 0.0125 0.48" rpy="0 0 0"/>
  </joint>
  <link name="front_wall_upper_panel_neg_x">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.13 0.025 0.16"/>
      </geometry>
      <material name="case"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/front_wall_upper_panel_neg_x_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_front_wall_top_bar" type="fixed">
    <parent link="case"/>
    <child link="front_wall_top_bar"/>
    <origin xyz="0 0.0125 0.605" rpy="0 0 0"/>
  </joint>
  <link name="front_wall_top_bar">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.42 0.025 0.09"/>
      </geometry>
      <material name="case"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/front_wall_top_bar_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_rear_wall_bottom" type="fixed">
    <parent link="case"/>
    <child link="rear_wall_bottom"/>
    <origin xyz="0 0.6475 0.085" rpy="0 0 0"/>
  </joint>
  <link name="rear_wall_bottom">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.42 0.025 0.17"/>
      </geometry>
      <material name="case"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/rear_wall_bottom_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_rear_wall_lower_panel_pos_x" type="fixed">
    <parent link="case"/>
    <child link="rear_wall_lower_panel_pos_x"/>
    <origin xyz="0.145 0.6475 0.25" rpy="0 0 0"/>
  </joint>
  <link name="rear_wall_lower_panel_pos_x">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.13 0.025 0.16"/>
      </geometry>
      <material name="case"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/rear_wall_lower_panel_pos_x_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_rear_wall_lower_panel_neg_x" type="fixed">
    <parent link="case"/>
    <child link="rear_wall_lower_panel_neg_x"/>
    <origin xyz="-0.145 0.6475 0.25" rpy="0 0 0"/>
  </joint>
  <link name="rear_wall_lower_panel_neg_x">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.13 0.025 0.16"/>
      </geometry>
      <material name="case"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/rear_wall_lower_panel_neg_x_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_rear_wall_middle_bar" type="fixed">
    <parent link="case"/>
    <child link="rear_wall_middle_bar"/>
    <origin xyz="0 0.6475 0.365" rpy="0 0 0"/>
  </joint>
  <link name="rear_wall_middle_bar">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.42 0.025 0.07"/>
      </geometry>
      <material name="case"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/rear_wall_middle_bar_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_rear_wall_upper_panel_pos_x" type="fixed">
    <parent link="case"/>
    <child link="rear_wall_upper_panel_pos_x"/>
    <origin xyz="0.145 0.6475 0.48" rpy="0 0 0"/>
  </joint>
  <link name="rear_wall_upper_panel_pos_x">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.13 0.025 0.16"/>
      </geometry>
      <material name="case"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/rear_wall_upper_panel_pos_x_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_rear_wall_upper_panel_neg_x" type="fixed">
    <parent link="case"/>
    <child link="rear_wall_upper_panel_neg_x"/>
    <origin xyz="-0.145 0.6475 0.48" rpy="0 0 0"/>
  </joint>
  <link name="rear_wall_upper_panel_neg_x">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.13 0.025 0.16"/>
      </geometry>
      <material name="case"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/rear_wall_upper_panel_neg_x_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_rear_wall_top_bar" type="fixed">
    <parent link="case"/>
    <child link="rear_wall_top_bar"/>
    <origin xyz="0 0.6475 0.605" rpy="0 0 0"/>
  </joint>
  <link name="rear_wall_top_bar">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.42 0.025 0.09"/>
      </geometry>
      <material name="case"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/rear_wall_top_bar_0.stl"/>
      </geometry>
    </collision>
  </link>

  <!-- Countershaft: 9 coaxial cylinders (joint origin = cylinder centre) -->
  <joint name="case_to_countershaft_journal_1" type="fixed">
    <parent link="case"/>
    <child link="countershaft_journal_1"/>
    <origin xyz="0 0.03 0.25" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="countershaft_journal_1">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.036" length="0.06"/>
      </geometry>
      <material name="countershaft"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/countershaft_journal_1_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_countershaft_gear_2" type="fixed">
    <parent link="case"/>
    <child link="countershaft_gear_2"/>
    <origin xyz="0 0.085 0.25" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="countershaft_gear_2">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.14" length="0.05"/>
      </geometry>
      <material name="countershaft"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/countershaft_gear_2_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_countershaft_shaft_3" type="fixed">
    <parent link="case"/>
    <child link="countershaft_shaft_3"/>
    <origin xyz="0 0.194 0.25" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="countershaft_shaft_3">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.036" length="0.168"/>
      </geometry>
      <material name="countershaft"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/countershaft_shaft_3_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_countershaft_gear_4" type="fixed">
    <parent link="case"/>
    <child link="countershaft_gear_4"/>
    <origin xyz="0 0.303 0.25" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="countershaft_gear_4">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1395" length="0.05"/>
      </geometry>
      <material name="countershaft"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/countershaft_gear_4_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_countershaft_gear_5" type="fixed">
    <parent link="case"/>
    <child link="countershaft_gear_5"/>
    <origin xyz="0 0.348 0.25" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="countershaft_gear_5">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1235" length="0.04"/>
      </geometry>
      <material name="countershaft"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/countershaft_gear_5_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_countershaft_gear_6" type="fixed">
    <parent link="case"/>
    <child link="countershaft_gear_6"/>
    <origin xyz="0 0.413 0.25" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="countershaft_gear_6">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.08" length="0.09"/>
      </geometry>
      <material name="countershaft"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/countershaft_gear_6_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_countershaft_shaft_7" type="fixed">
    <parent link="case"/>
    <child link="countershaft_shaft_7"/>
    <origin xyz="0 0.496 0.25" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="countershaft_shaft_7">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.036" length="0.076"/>
      </geometry>
      <material name="countershaft"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/countershaft_shaft_7_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_countershaft_gear_8" type="fixed">
    <parent link="case"/>
    <child link="countershaft_gear_8"/>
    <origin xyz="0 0.559 0.25" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="countershaft_gear_8">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1" length="0.05"/>
      </geometry>
      <material name="countershaft"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/countershaft_gear_8_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="case_to_countershaft_journal_9" type="fixed">
    <parent link="case"/>
    <child link="countershaft_journal_9"/>
    <origin xyz="0 0.622 0.25" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="countershaft_journal_9">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.036" length="0.076"/>
      </geometry>
      <material name="countershaft"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="case/countershaft_journal_9_0.stl"/>
      </geometry>
    </collision>
  </link>
</robot>
