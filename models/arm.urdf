<?xml version="1.0"?>
<!-- The Franka Emika Robot (Panda, "fer"), 7 joints, for rcmsim.
     Franka's data (franka_description, Apache License 2.0; models/franka_fer/LICENSE, and
     models/franka_fer/SOURCES.md for where each file came from): every link's inertial (mass,
     centre of mass, full inertia tensor, from robots/fer/inertials.yaml, link0 included; link4's
     tensor made physical, see there) and geometry (the collision meshes franka_fer/link0.stl ...
     link7.stl, unchanged, used as both visual and collision geometry).
     The project's: the joints, unchanged from the earlier rcmsim_arm (origins and axes equal
     Franka's kinematics.yaml, limits its joint_limits.yaml; damping 0.1 and friction 0 are
     rcmsim's own, not Franka's dynamics.yaml figures), the flange joint and the
     "flange" link. Frames: base at the world origin, z up; "flange" is the tool flange, its
     z-axis the tool axis. Units: m, rad, kg, kg m^2, rad/s, N m, N m s/rad. -->
<robot name="rcmsim_arm">
  <link name="link0">
    <inertial><origin xyz="-0.0172 0.0004 0.0745" rpy="0 0 0"/><mass value="2.3966"/><inertia ixx="0.0090" ixy="0.0000" ixz="0.0020" iyy="0.0115" iyz="0.0000" izz="0.0085"/></inertial>
    <visual><geometry><mesh filename="franka_fer/link0.stl"/></geometry></visual>
    <collision><geometry><mesh filename="franka_fer/link0.stl"/></geometry></collision>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="link0"/>
    <child link="link1"/>
    <origin xyz="0 0 0.333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="0.1" friction="0"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="link1">
    <inertial><origin xyz="0.00033 -0.02204 -0.04762" rpy="0 0 0"/><mass value="2.7907"/><inertia ixx="0.01564782655" ixy="0.00000531236" ixz="-0.00003676721" iyy="0.01439883526" iyz="-0.00248480843" izz="0.00500443991"/></inertial>
    <visual><geometry><mesh filename="franka_fer/link1.stl"/></geometry></visual>
    <collision><geometry><mesh filename="franka_fer/link1.stl"/></geometry></collision>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="0.1" friction="0"/>
    <limit lower="-1.7628" upper="1.7628" velocity="2.175" effort="87"/>
  </joint>
  <link name="link2">
    <inertial><origin xyz="0.00038 -0.09211 0.01908" rpy="0 0 0"/><mass value="2.5420"/><inertia ixx="0.01662427728" ixy="0.00003086077" ixz="0.00000835940" iyy="0.00462501261" iyz="0.00355899830" izz="0.01545124526"/></inertial>
    <visual><geometry><mesh filename="franka_fer/link2.stl"/></geometry></visual>
    <collision><geometry><mesh filename="franka_fer/link2.stl"/></geometry></collision>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="0.1" friction="0"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.175" effort="87"/>
  </joint>
  <link name="link3">
    <inertial><origin xyz="0.05152 0.01696 -0.02971" rpy="0 0 0"/><mass value="2.2513"/><inertia ixx="0.00631741992" ixy="0.00097309955" ixz="0.00292525834" iyy="0.00866285493" iyz="0.00093469224" izz="0.00657804051"/></inertial>
    <visual><geometry><mesh filename="franka_fer/link3.stl"/></geometry></visual>
    <collision><geometry><mesh filename="franka_fer/link3.stl"/></geometry></collision>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="0.1" friction="0"/>
    <limit lower="-3.0718" upper="-0.0698" velocity="2.175" effort="87"/>
  </joint>
  <link name="link4">
    <!-- Franka's link4 tensor (ixx 0.00784585566 ixy -0.00339591957 ixz 0.00158704074
         iyy 0.00649543136 iyz -0.00181477884 izz 0.01003079917) is not physical: its principal
         moments 0.00367994, 0.00795554, 0.01273661 kg m^2 break A + B >= C by 0.0011 kg m^2
         (franka_description issues #3 and #23), and MuJoCo refuses it. This is the same tensor with
         the middle moment raised to 0.00905677 (C - A + 1e-7), on Franka's principal axes:
         what rcmsim's generator would make of Franka's figures (docs/robots.md). -->
    <inertial><origin xyz="-0.05113 0.05825 0.01698" rpy="0 0 0"/><mass value="2.2037"/><inertia ixx="0.00818651324" ixy="-0.00362041814" ixz="0.00113020581" iyy="0.00664337935" iyz="-0.00151371762" izz="0.01064343239"/></inertial>
    <visual><geometry><mesh filename="franka_fer/link4.stl"/></geometry></visual>
    <collision><geometry><mesh filename="franka_fer/link4.stl"/></geometry></collision>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="-0.0825 0.384 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="0.1" friction="0"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="link5">
    <inertial><origin xyz="-0.00005 0.03730 -0.09280" rpy="0 0 0"/><mass value="2.2855"/><inertia ixx="0.02297014781" ixy="-0.00000949345" ixz="-0.00002063156" iyy="0.02095060919" iyz="0.00382345782" izz="0.00430606551"/></inertial>
    <visual><geometry><mesh filename="franka_fer/link5.stl"/></geometry></visual>
    <collision><geometry><mesh filename="franka_fer/link5.stl"/></geometry></collision>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="0.1" friction="0"/>
    <limit lower="-0.0175" upper="3.7525" velocity="2.61" effort="12"/>
  </joint>
  <link name="link6">
    <inertial><origin xyz="0.06572 -0.00371 0.00153" rpy="0 0 0"/><mass value="1.353"/><inertia ixx="0.00087964522" ixy="-0.00021487814" ixz="-0.00011911662" iyy="0.00277796968" iyz="0.00001274322" izz="0.00286701969"/></inertial>
    <visual><geometry><mesh filename="franka_fer/link6.stl"/></geometry></visual>
    <collision><geometry><mesh filename="franka_fer/link6.stl"/></geometry></collision>
  </link>
  <joint name="joint7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0.088 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="0.1" friction="0"/>
    <limit lower="-2.8973" upper="2.8973" velocity="2.61" effort="12"/>
  </joint>
  <link name="link7">
    <inertial><origin xyz="0.00089 -0.00044 0.05491" rpy="0 0 0"/><mass value="0.35973"/><inertia ixx="0.00019541063" ixy="0.00000165231" ixz="0.00000148826" iyy="0.00019210361" iyz="-0.00000131132" izz="0.00017936256"/></inertial>
    <visual><geometry><mesh filename="franka_fer/link7.stl"/></geometry></visual>
    <collision><geometry><mesh filename="franka_fer/link7.stl"/></geometry></collision>
  </link>
  <joint name="flange_joint" type="fixed">
    <parent link="link7"/>
    <child link="flange"/>
    <origin xyz="0 0 0.107" rpy="0 0 0"/>
  </joint>
  <link name="flange"/>
</robot>
