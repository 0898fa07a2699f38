<?xml version="1.0"?>
<!--
  SM-465 mainshaft (the moving part; the planner's robot).
  Generated from sm465-geometry.md (simplified SM-465 transmission model).
  Frame convention (world): x across the case (0 on the shafts' axes),
  y along the shafts from the front end wall (y = 0 at its outer face),
  z up from the underside of the base plate. Units: metres, radians.
  Installed pose: axis along world y at x = 0, z = 0.48. Each cylinder link's
  frame is at its cylinder centre with local z pointing towards world -y
  (joint rpy roll = +pi/2); cylinders are chained by fixed joints.
-->
<!-- Collision meshes written by examples/sm465_meshes.rs: cylinders as polygons circumscribed with vertices at most 0.00001 m outside the circle. -->
<robot name="mainshaft">
  <!-- Picture colour: steel blue, sRGB 70 130 180. -->
  <material name="mainshaft">
    <color rgba="0.27451 0.50980 0.70588 1"/>
  </material>

  <link name="mainshaft"/>

  <joint name="mainshaft_to_output_1" type="fixed">
    <parent link="mainshaft"/>
    <child link="mainshaft_output_1"/>
    <origin xyz="0 0.702 0.48" rpy="1.5707963267948966 0 0"/>
  </joint>
  <link name="mainshaft_output_1">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.036" length="0.236"/>
      </geometry>
      <material name="mainshaft"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="mainshaft/mainshaft_output_1_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="output_1_to_gear_2" type="fixed">
    <parent link="mainshaft_output_1"/>
    <child link="mainshaft_gear_2"/>
    <origin xyz="0 0 0.225" rpy="0 0 0"/>
  </joint>
  <link name="mainshaft_gear_2">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.12" length="0.214"/>
      </geometry>
      <material name="mainshaft"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="mainshaft/mainshaft_gear_2_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="gear_2_to_hub_3" type="fixed">
    <parent link="mainshaft_gear_2"/>
    <child link="mainshaft_hub_3"/>
    <origin xyz="0 0 0.157" rpy="0 0 0"/>
  </joint>
  <link name="mainshaft_hub_3">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.09" length="0.1"/>
      </geometry>
      <material name="mainshaft"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="mainshaft/mainshaft_hub_3_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="hub_3_to_gear_4" type="fixed">
    <parent link="mainshaft_hub_3"/>
    <child link="mainshaft_gear_4"/>
    <origin xyz="0 0 0.085" rpy="0 0 0"/>
  </joint>
  <link name="mainshaft_gear_4">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.1195" length="0.07"/>
      </geometry>
      <material name="mainshaft"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="mainshaft/mainshaft_gear_4_0.stl"/>
      </geometry>
    </collision>
  </link>

  <joint name="gear_4_to_pilot_5" type="fixed">
    <parent link="mainshaft_gear_4"/>
    <child link="mainshaft_pilot_5"/>
    <origin xyz="0 0 0.055" rpy="0 0 0"/>
  </joint>
  <link name="mainshaft_pilot_5">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <cylinder radius="0.036" length="0.04"/>
      </geometry>
      <material name="mainshaft"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="mainshaft/mainshaft_pilot_5_0.stl"/>
      </geometry>
    </collision>
  </link>
</robot>
