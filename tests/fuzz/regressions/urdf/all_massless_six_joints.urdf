<?xml version="1.0"?>
<robot name="massless">
  <link name="base"/>
  <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/><limit velocity="1"/></joint>
  <link name="l1"/>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><axis xyz="0 1 0"/><limit velocity="1"/></joint>
  <link name="l2"/>
  <joint name="j3" type="continuous"><parent link="l2"/><child link="l3"/><axis xyz="1 0 0"/><limit velocity="1"/></joint>
  <link name="l3"/>
  <joint name="j4" type="continuous"><parent link="l3"/><child link="l4"/><axis xyz="0 0 1"/><limit velocity="1"/></joint>
  <link name="l4"/>
  <joint name="j5" type="continuous"><parent link="l4"/><child link="l5"/><axis xyz="0 1 0"/><limit velocity="1"/></joint>
  <link name="l5"/>
  <joint name="j6" type="continuous"><parent link="l5"/><child link="l6"/><axis xyz="1 0 0"/><limit velocity="1"/></joint>
  <link name="l6"/>
</robot>
