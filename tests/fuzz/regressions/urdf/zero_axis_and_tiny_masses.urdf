<?xml version="1.0"?>
<robot name="tiny">
  <link name="base"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 0"/><limit lower="-1" upper="1" velocity="1"/></joint>
  <link name="l1"><inertial><mass value="1e-320"/><inertia ixx="-1" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
</robot>
