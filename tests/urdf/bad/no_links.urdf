<?xml version="1.0"?>
<!--
  Error: the robot has no links at all.
-->
<robot name="empty">
</robot>
