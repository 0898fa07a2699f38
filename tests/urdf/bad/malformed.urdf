<?xml version="1.0"?>
<!-- Broken XML: the <link name="arm"> element is never closed. -->
<robot name="malformed">
  <link name="base"/>
  <link name="arm">
    <collision>
      <geometry>
        <sphere radius="0.05"/>
      </geometry>
    </collision>
</robot>
