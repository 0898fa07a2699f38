<?xml version="1.0"?>
<!--
  Valid: one joint of each movable type in a chain, plus a fixed tool offset.
    base -(revolute shoulder, z)-> upper -(prismatic slider, x)-> lower
         -(continuous wrist, y)-> tip -(fixed)-> tool

  Expected world positions (computed with numpy) at
  shoulder = 1.0, slider = 0.3, wrist = 0:
    upper: (0, 0, 1)
    lower: (0.7023929976285815, 1.0939122802502654, 1.0)   = (1.3 cos 1, 1.3 sin 1, 1)
    tip:   same as lower
    tool:  (0.8104534588022094, 1.2622064772118446, 1.0)   = (1.5 cos 1, 1.5 sin 1, 1)
  Extra check, same but wrist = pi/2:
    tool:  (0.7023929976285815, 1.0939122802502654, 0.8)
  At all joints = 0: upper (0, 0, 1), lower (1, 0, 1), tool (1.2, 0, 1).
-->
<robot name="joints">
  <link name="base"/>
  <link name="upper">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
    </collision>
  </link>
  <link name="lower">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
    </collision>
  </link>
  <link name="tip"/>
  <link name="tool">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
    </collision>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="1" velocity="1"/>
  </joint>
  <joint name="slider" type="prismatic">
    <parent link="upper"/>
    <child link="lower"/>
    <origin xyz="1 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.5" effort="1" velocity="1"/>
  </joint>
  <joint name="wrist" type="continuous">
    <parent link="lower"/>
    <child link="tip"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
  <joint name="tip_to_tool" type="fixed">
    <parent link="tip"/>
    <child link="tool"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
  </joint>
</robot>
