<?xml version="1.0"?>
<!-- KUKA LWR 4+ from primitives, RCPRG lwr_defs kinematic convention (kuka_lwr_arm_defs.xml).
     Source of truth for the kinematics; models/lwr4plus.xml must agree (tests/sim/model_agreement_test.cc).
     Capsules are written as cylinder + two end spheres, which is exactly a capsule. -->
<robot name="lwr4plus">
  <link name="arm_base_link">
    <inertial><origin xyz="0 0 0.055"/><mass value="2.0"/><inertia ixx="0.00383" ixy="0" ixz="0" iyy="0.00383" iyz="0" izz="0.0049"/></inertial>
    <collision name="capsule_body"><origin xyz="0 0 0.055"/><geometry><cylinder radius="0.07" length="0.11"/></geometry></collision>
    <collision name="capsule_cap0"><origin xyz="0 0 0"/><geometry><sphere radius="0.07"/></geometry></collision>
    <collision name="capsule_cap1"><origin xyz="0 0 0.11"/><geometry><sphere radius="0.07"/></geometry></collision>
  </link>
  <joint name="arm_0_joint" type="revolute">
    <parent link="arm_base_link"/><child link="arm_1_link"/>
    <origin xyz="0 0 0.11" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.967059728" upper="2.967059728" velocity="1.919862" effort="176"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="arm_1_link">
    <inertial><origin xyz="0 -0.025 0.12"/><mass value="2.7"/><inertia ixx="0.0114751" ixy="0" ixz="0" iyy="0.0114751" iyz="0" izz="0.00486"/></inertial>
    <collision name="capsule_body"><origin xyz="0 0 0.10025"/><geometry><cylinder radius="0.07" length="0.2005"/></geometry></collision>
    <collision name="capsule_cap0"><origin xyz="0 0 0"/><geometry><sphere radius="0.07"/></geometry></collision>
    <collision name="capsule_cap1"><origin xyz="0 0 0.2005"/><geometry><sphere radius="0.07"/></geometry></collision>
  </link>
  <joint name="arm_1_joint" type="revolute">
    <parent link="arm_1_link"/><child link="arm_2_link"/>
    <origin xyz="0 0 0.2005" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.094395102" upper="2.094395102" velocity="1.919862" effort="176"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="arm_2_link">
    <inertial><origin xyz="0 0.025 0.08"/><mass value="2.7"/><inertia ixx="0.01143" ixy="0" ixz="0" iyy="0.01143" iyz="0" izz="0.00486"/></inertial>
    <collision name="capsule_body"><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.065" length="0.2"/></geometry></collision>
    <collision name="capsule_cap0"><origin xyz="0 0 0"/><geometry><sphere radius="0.065"/></geometry></collision>
    <collision name="capsule_cap1"><origin xyz="0 0 0.2"/><geometry><sphere radius="0.065"/></geometry></collision>
  </link>
  <joint name="arm_2_joint" type="revolute">
    <parent link="arm_2_link"/><child link="arm_3_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.967059728" upper="2.967059728" velocity="2.234021" effort="100"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="arm_3_link">
    <inertial><origin xyz="0 0.025 0.12"/><mass value="2.5"/><inertia ixx="0.0105833" ixy="0" ixz="0" iyy="0.0105833" iyz="0" izz="0.0045"/></inertial>
    <collision name="capsule_body"><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.065" length="0.2"/></geometry></collision>
    <collision name="capsule_cap0"><origin xyz="0 0 0"/><geometry><sphere radius="0.065"/></geometry></collision>
    <collision name="capsule_cap1"><origin xyz="0 0 0.2"/><geometry><sphere radius="0.065"/></geometry></collision>
  </link>
  <joint name="arm_3_joint" type="revolute">
    <parent link="arm_3_link"/><child link="arm_4_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-2.094395102" upper="2.094395102" velocity="2.234021" effort="100"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="arm_4_link">
    <inertial><origin xyz="0 -0.025 0.08"/><mass value="2.5"/><inertia ixx="0.0105833" ixy="0" ixz="0" iyy="0.0105833" iyz="0" izz="0.0045"/></inertial>
    <collision name="capsule_body"><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.065" length="0.2"/></geometry></collision>
    <collision name="capsule_cap0"><origin xyz="0 0 0"/><geometry><sphere radius="0.065"/></geometry></collision>
    <collision name="capsule_cap1"><origin xyz="0 0 0.2"/><geometry><sphere radius="0.065"/></geometry></collision>
  </link>
  <joint name="arm_4_joint" type="revolute">
    <parent link="arm_4_link"/><child link="arm_5_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.967059728" upper="2.967059728" velocity="3.560472" effort="100"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="arm_5_link">
    <inertial><origin xyz="0 0 0.1"/><mass value="1.7"/><inertia ixx="0.00664417" ixy="0" ixz="0" iyy="0.00664417" iyz="0" izz="0.00306"/></inertial>
    <collision name="capsule_body"><origin xyz="0 0 0.095"/><geometry><cylinder radius="0.065" length="0.19"/></geometry></collision>
    <collision name="capsule_cap0"><origin xyz="0 0 0"/><geometry><sphere radius="0.065"/></geometry></collision>
    <collision name="capsule_cap1"><origin xyz="0 0 0.19"/><geometry><sphere radius="0.065"/></geometry></collision>
  </link>
  <joint name="arm_5_joint" type="revolute">
    <parent link="arm_5_link"/><child link="arm_6_link"/>
    <origin xyz="0 0 0.19" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.094395102" upper="2.094395102" velocity="3.211406" effort="38"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="arm_6_link">
    <inertial><origin xyz="0 0 0.02"/><mass value="1.6"/><inertia ixx="0.00336" ixy="0" ixz="0" iyy="0.00336" iyz="0" izz="0.00288"/></inertial>
    <collision name="wrist"><origin xyz="0 0 0"/><geometry><sphere radius="0.08"/></geometry></collision>
  </link>
  <joint name="arm_6_joint" type="revolute">
    <parent link="arm_6_link"/><child link="arm_7_link"/>
    <origin xyz="0 0 0.078" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.967059728" upper="2.967059728" velocity="3.211406" effort="38"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="arm_7_link">
    <inertial><origin xyz="0 0 -0.012"/><mass value="0.3"/><inertia ixx="0.00016" ixy="0" ixz="0" iyy="0.00016" iyz="0" izz="0.00024"/></inertial>
    <collision name="flange_cylinder"><origin xyz="0 0 -0.025"/><geometry><cylinder radius="0.04" length="0.05"/></geometry></collision>
  </link>
  <joint name="flange_joint" type="fixed"><parent link="arm_7_link"/><child link="flange"/><origin xyz="0 0 0"/></joint>
  <link name="flange"/>
</robot>
