<?xml version="1.0"?>
<!-- legal: joint axes along x, negative, oblique and not of unit length; inertial origins with rpy and
     unequal principal moments; a fixed link welded between joints 3 and 4; 7 revolute joints, tip flange.
     Written for the cross-check against MuJoCo's own URDF compiler (tests/sim/urdf_native_crosscheck_test.cpp). -->
<robot name="awkward_axes">
  <link name="base">
    <inertial><origin xyz="0 0 0.04" rpy="0 0 0"/><mass value="3"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.008"/></inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0.01 -0.005 0.1" rpy="0.2 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2.5" upper="2.5" velocity="2" effort="40"/>
    <dynamics damping="0.1" friction="0.05"/>
  </joint>
  <link name="link1">
    <inertial><origin xyz="0.02 -0.01 0.05" rpy="0.3 -0.2 0.5"/><mass value="2.4"/>
      <inertia ixx="0.0096" ixy="0.00048" ixz="-0.00024" iyy="0.0072" iyz="0.00036" izz="0.0036"/></inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.01 -0.01 0.12" rpy="0 0.4 -0.3"/>
    <axis xyz="0 0.6 0.8"/>
    <limit lower="-2.5" upper="2.5" velocity="2" effort="40"/>
    <dynamics damping="0.2" friction="0.1"/>
  </joint>
  <link name="link2">
    <inertial><origin xyz="0.02 -0.01 0.05" rpy="0 0.9 0"/><mass value="2.1"/>
      <inertia ixx="0.0084" ixy="0.00042" ixz="-0.00021" iyy="0.0063" iyz="0.000315" izz="0.00315"/></inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.01 -0.015 0.12" rpy="-0.5 0.2 0.1"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-2.5" upper="2.5" velocity="2" effort="40"/>
    <dynamics damping="0.3" friction="0.15"/>
  </joint>
  <link name="link3">
    <inertial><origin xyz="0.02 -0.01 0.05" rpy="-0.7 0.4 0.2"/><mass value="1.9"/>
      <inertia ixx="0.0076" ixy="0.00038" ixz="-0.00019" iyy="0.0057" iyz="0.000285" izz="0.00285"/></inertial>
  </link>
  <joint name="link3_block_joint" type="fixed">
    <parent link="link3"/>
    <child link="link3_block"/>
    <origin xyz="0.03 0 0.06" rpy="0.4 -0.2 0.8"/>
  </joint>
  <link name="link3_block">
    <inertial><origin xyz="0.01 0.02 0" rpy="0.5 0.1 -0.3"/><mass value="0.7"/>
      <inertia ixx="0.0012" ixy="0.0001" ixz="0" iyy="0.0009" iyz="-0.00005" izz="0.0006"/></inertial>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.01 -0.02 0.12" rpy="0.7 -0.1 0.9"/>
    <axis xyz="0.3 -0.4 0.5"/>
    <limit lower="-2.5" upper="2.5" velocity="2" effort="40"/>
    <dynamics damping="0.4" friction="0.2"/>
  </joint>
  <link name="link4">
    <inertial><origin xyz="0.02 -0.01 0.05" rpy="1.1 0 -0.6"/><mass value="1.6"/>
      <inertia ixx="0.0064" ixy="0.00032" ixz="-0.00016" iyy="0.0048" iyz="0.00024" izz="0.0024"/></inertial>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0.01 -0.025 0.12" rpy="0 0 1.2"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.5" upper="2.5" velocity="2" effort="40"/>
    <dynamics damping="0.5" friction="0.25"/>
  </joint>
  <link name="link5">
    <inertial><origin xyz="0.02 -0.01 0.05" rpy="0.2 0.2 0.2"/><mass value="1.2"/>
      <inertia ixx="0.0048" ixy="0.00024" ixz="-0.00012" iyy="0.0036" iyz="0.00018" izz="0.0018"/></inertial>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0.01 -0.03 0.12" rpy="-0.3 0.6 0"/>
    <axis xyz="0.8 0 -0.6"/>
    <limit lower="-2.5" upper="2.5" velocity="2" effort="40"/>
    <dynamics damping="0.6" friction="0.3"/>
  </joint>
  <link name="link6">
    <inertial><origin xyz="0.02 -0.01 0.05" rpy="0 -0.5 1.4"/><mass value="0.9"/>
      <inertia ixx="0.0036" ixy="0.00018" ixz="-9e-05" iyy="0.0027" iyz="0.000135" izz="0.00135"/></inertial>
  </link>
  <joint name="joint7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0.01 -0.035 0.12" rpy="0.1 0.1 -0.2"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.5" upper="2.5" velocity="2" effort="40"/>
    <dynamics damping="0.7" friction="0.35"/>
  </joint>
  <link name="link7">
    <inertial><origin xyz="0.02 -0.01 0.05" rpy="0.6 0.3 -0.9"/><mass value="0.4"/>
      <inertia ixx="0.0016" ixy="8e-05" ixz="-4e-05" iyy="0.0012" iyz="6e-05" izz="0.0006"/></inertial>
  </link>
  <joint name="flange_joint" type="fixed">
    <parent link="link7"/>
    <child link="flange"/>
    <origin xyz="0 0 0.08" rpy="0 0 0.3"/>
  </joint>
  <link name="flange"/>
</robot>
