<?xml version="1.0"?>
<robot name="bad">
  <link name="base"/>
  <link name="thigh"/>
  <joint name="hip" type="revolute"><parent link="base"/><child link="thigh"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
