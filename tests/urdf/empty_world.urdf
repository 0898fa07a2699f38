<?xml version="1.0"?>
<!-- A world with no collision geometry: free space. Written for this project (MIT OR Apache-2.0). -->
<robot name="empty_world">
  <link name="nothing"/>
</robot>
