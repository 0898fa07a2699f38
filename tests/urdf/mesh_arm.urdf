<?xml version="1.0"?>
<!--
  Valid kinematically: base -> forearm via revolute joint elbow (axis z, limits -2..2).
  forearm's collision geometry is a mesh given by a package:// URI
  (package://demo_description/meshes/forearm.stl); the mesh file is not
  shipped, so this tests how a loader handles (unsupported/unresolvable) meshes.
  base has a plain box collision.
-->
<robot name="mesh_arm">
  <link name="base">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <box size="0.2 0.2 0.1"/>
      </geometry>
    </collision>
  </link>
  <link name="forearm">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <mesh filename="package://demo_description/meshes/forearm.stl" scale="1 1 1"/>
      </geometry>
    </collision>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="base"/>
    <child link="forearm"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
</robot>
