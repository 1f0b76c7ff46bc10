<?xml version="1.0"?>
<!-- broken: joint2 has an origin of inf (from awkward_order.urdf) -->
<robot name="awkward_order">
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0.15" rpy="-0.8 -0.6 0.25"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" velocity="2" effort="50"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00746667" ixy="0" ixz="0" iyy="0.00746667" iyz="0" izz="0.0016"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 inf" rpy="0.3 -1.2 0.7"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" velocity="2" effort="50"/>
  </joint>
  <joint name="tool0_joint" type="fixed">
    <parent link="link7"/>
    <child link="tool0"/>
    <origin xyz="0 0 0.1" rpy="0.2 -0.4 1.3"/>
  </joint>
  <link name="tool0"/>
  <joint name="joint7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0 0.1" rpy="2.1 -0.35 0.6"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" velocity="2" effort="50"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.00123333" ixy="0" ixz="0" iyy="0.00123333" iyz="0" izz="0.0008"/>
    </inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" velocity="2" effort="50"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.00308333" ixy="0" ixz="0" iyy="0.00308333" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.2" rpy="1.3 0.2 -0.9"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" velocity="2" effort="50"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000616667" ixy="0" ixz="0" iyy="0.000616667" iyz="0" izz="0.0004"/>
    </inertial>
  </link>
  <link name="base">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="3"/>
      <inertia ixx="0.0037" ixy="0" ixz="0" iyy="0.0037" iyz="0" izz="0.0024"/>
    </inertial>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.15" rpy="0.45 1.05 -1.4"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" velocity="2" effort="50"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.0034125" ixy="0" ixz="0" iyy="0.0034125" iyz="0" izz="0.0012"/>
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0.2" rpy="-0.5 0.4 1.1"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" velocity="2" effort="50"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.00455" ixy="0" ixz="0" iyy="0.00455" iyz="0" izz="0.0016"/>
    </inertial>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.00933333" ixy="0" ixz="0" iyy="0.00933333" iyz="0" izz="0.002"/>
    </inertial>
  </link>
</robot>
