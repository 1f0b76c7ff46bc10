<?xml version="1.0"?>
<robot name="huge">
  <link name="base"><inertial><origin xyz="1e300 0 0" rpy="1e300 0 0"/><mass value="1e300"/><inertia ixx="1e300" ixy="0" ixz="0" iyy="1e300" iyz="0" izz="1e300"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="1e300 1e300 0" rpy="0 0 0"/><axis xyz="1e-300 0 0"/><limit lower="-1" upper="1" velocity="1e300" effort="1e300"/></joint>
  <link name="l1"><inertial><origin xyz="1e300 0 0"/><mass value="1e300"/><inertia ixx="1e300" ixy="1e300" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><axis xyz="0 0 1"/><limit lower="1" upper="-1" velocity="1"/></joint>
  <link name="l2"/>
  <joint name="j3" type="continuous"><parent link="l2"/><child link="l3"/><axis xyz="0 1 0"/><limit velocity="1"/></joint>
  <link name="l3"/>
  <joint name="j4" type="continuous"><parent link="l3"/><child link="l4"/><axis xyz="0 1 0"/><limit velocity="1"/></joint>
  <link name="l4"/>
  <joint name="j5" type="continuous"><parent link="l4"/><child link="l5"/><axis xyz="0 1 0"/><limit velocity="1"/></joint>
  <link name="l5"/>
  <joint name="j6" type="continuous"><parent link="l5"/><child link="l6"/><axis xyz="0 1 0"/><limit velocity="1"/></joint>
  <link name="l6"/>
</robot>
