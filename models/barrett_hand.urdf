<?xml version="1.0"?>
<!-- BarrettHand BH8-280 from primitives, frames of RCPRG barrett_hand_defs (barret_hand.urdf.xacro, from RE2),
     mounted inline on the LWR flange through a 0.035 m adapter (flange plate + wrist F/T sensor).
     hand_palm_link is the hand frame E (z = approach); hand_grasp_link is the grasp point 0.12 m along z.
     Distal joints are coupled (distal = proximal / 3) by the hand controller, not by the URDF. -->
<robot name="barrett_hand">
  <link name="hand_mount_link">
    <inertial><origin xyz="0 0 0.0175"/><mass value="0.25"/><inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0002" iyz="0" izz="0.00025"/></inertial>
    <collision><origin xyz="0 0 0.0175"/><geometry><cylinder radius="0.045" length="0.035"/></geometry></collision>
  </link>
  <joint name="hand_adapter_joint" type="fixed"><parent link="hand_mount_link"/><child link="hand_palm_link"/><origin xyz="0 0 0.035"/></joint>
  <link name="hand_palm_link">
    <inertial><origin xyz="0.000355 -0.00499 0.04865"/><mass value="0.6335287"/><inertia ixx="0.00102103" ixy="0" ixz="0" iyy="0.00080944" iyz="0" izz="0.00068788"/></inertial>
    <collision><origin xyz="0 0 0.0175"/><geometry><cylinder radius="0.045" length="0.035"/></geometry></collision>
    <collision><origin xyz="0 0 0.05625"/><geometry><box size="0.09 0.06 0.0425"/></geometry></collision>
    <collision><origin xyz="0 -0.044 0.0525"/><geometry><box size="0.028 0.028 0.035"/></geometry></collision>
  </link>
  <joint name="hand_grasp_joint" type="fixed"><parent link="hand_palm_link"/><child link="hand_grasp_link"/><origin xyz="0 0 0.12"/></joint>
  <link name="hand_grasp_link"/>
  <joint name="hand_spread_1_joint" type="revolute"><parent link="hand_palm_link"/><child link="hand_f1_knuckle_link"/>
    <origin xyz="0.02497 0 0.0587966" rpy="0 0 1.570796"/><axis xyz="0 0 -1"/><limit lower="0" upper="3.141593" velocity="2" effort="2"/>
  </joint>
  <link name="hand_f1_knuckle_link">
    <inertial><origin xyz="0.03201666 -0.00086502 0.00890075"/><mass value="0.1625268"/><inertia ixx="2.567e-05" ixy="0" ixz="0" iyy="8.818e-05" iyz="0" izz="7.827e-05"/></inertial>
    <collision><origin xyz="0.0271 0 0.00196"/><geometry><box size="0.0752 0.0279 0.031"/></geometry></collision>
  </link>
  <joint name="hand_f1_proximal_joint" type="revolute"><parent link="hand_f1_knuckle_link"/><child link="hand_f1_proximal_link"/>
    <origin xyz="0.05 0 0.0166034" rpy="-1.570796 0 0"/><axis xyz="0 0 -1"/><limit lower="0" upper="2.443389" velocity="2" effort="1.5"/>
  </joint>
  <link name="hand_f1_proximal_link">
    <inertial><origin xyz="0.03172 0.00107 -0.000586"/><mass value="0.057957"/><inertia ixx="4.61e-06" ixy="0" ixz="0" iyy="3.59e-05" iyz="0" izz="3.682e-05"/></inertial>
    <collision><origin xyz="0.037 0 0"/><geometry><box size="0.066 0.025 0.021"/></geometry></collision>
  </link>
  <joint name="hand_f1_distal_joint" type="revolute"><parent link="hand_f1_proximal_link"/><child link="hand_f1_distal_link"/>
    <origin xyz="0.07 0 0" rpy="0 0 -0.690452"/><axis xyz="0 0 -1"/><limit lower="0" upper="0.837733" velocity="0.667" effort="1.5"/>
  </joint>
  <link name="hand_f1_distal_link">
    <inertial><origin xyz="0.01970974 0.00182016 0.00020041"/><mass value="0.03421781"/><inertia ixx="2.87e-06" ixy="0" ixz="0" iyy="1.329e-05" iyz="0" izz="1.214e-05"/></inertial>
    <collision><origin xyz="0.023 0 0"/><geometry><box size="0.046 0.019 0.021"/></geometry></collision>
    <collision name="tip_body"><origin xyz="0.046 0 0"/><geometry><cylinder radius="0.0095" length="0.017"/></geometry></collision>
    <collision name="tip_cap0"><origin xyz="0.046 0 -0.0085"/><geometry><sphere radius="0.0095"/></geometry></collision>
    <collision name="tip_cap1"><origin xyz="0.046 0 0.0085"/><geometry><sphere radius="0.0095"/></geometry></collision>
  </link>
  <joint name="hand_spread_2_joint" type="revolute"><parent link="hand_palm_link"/><child link="hand_f2_knuckle_link"/>
    <origin xyz="-0.02497 0 0.0587966" rpy="0 0 1.570796"/><axis xyz="0 0 1"/><limit lower="0" upper="3.141593" velocity="2" effort="2"/>
  </joint>
  <link name="hand_f2_knuckle_link">
    <inertial><origin xyz="0.03201666 -0.00086502 0.00890075"/><mass value="0.1625268"/><inertia ixx="2.567e-05" ixy="0" ixz="0" iyy="8.818e-05" iyz="0" izz="7.827e-05"/></inertial>
    <collision><origin xyz="0.0271 0 0.00196"/><geometry><box size="0.0752 0.0279 0.031"/></geometry></collision>
  </link>
  <joint name="hand_f2_proximal_joint" type="revolute"><parent link="hand_f2_knuckle_link"/><child link="hand_f2_proximal_link"/>
    <origin xyz="0.05 0 0.0166034" rpy="-1.570796 0 0"/><axis xyz="0 0 -1"/><limit lower="0" upper="2.443389" velocity="2" effort="1.5"/>
  </joint>
  <link name="hand_f2_proximal_link">
    <inertial><origin xyz="0.03172 0.00107 -0.000586"/><mass value="0.057957"/><inertia ixx="4.61e-06" ixy="0" ixz="0" iyy="3.59e-05" iyz="0" izz="3.682e-05"/></inertial>
    <collision><origin xyz="0.037 0 0"/><geometry><box size="0.066 0.025 0.021"/></geometry></collision>
  </link>
  <joint name="hand_f2_distal_joint" type="revolute"><parent link="hand_f2_proximal_link"/><child link="hand_f2_distal_link"/>
    <origin xyz="0.07 0 0" rpy="0 0 -0.690452"/><axis xyz="0 0 -1"/><limit lower="0" upper="0.837733" velocity="0.667" effort="1.5"/>
  </joint>
  <link name="hand_f2_distal_link">
    <inertial><origin xyz="0.01970974 0.00182016 0.00020041"/><mass value="0.03421781"/><inertia ixx="2.87e-06" ixy="0" ixz="0" iyy="1.329e-05" iyz="0" izz="1.214e-05"/></inertial>
    <collision><origin xyz="0.023 0 0"/><geometry><box size="0.046 0.019 0.021"/></geometry></collision>
    <collision name="tip_body"><origin xyz="0.046 0 0"/><geometry><cylinder radius="0.0095" length="0.017"/></geometry></collision>
    <collision name="tip_cap0"><origin xyz="0.046 0 -0.0085"/><geometry><sphere radius="0.0095"/></geometry></collision>
    <collision name="tip_cap1"><origin xyz="0.046 0 0.0085"/><geometry><sphere radius="0.0095"/></geometry></collision>
  </link>
  <joint name="hand_f3_proximal_joint" type="revolute"><parent link="hand_palm_link"/><child link="hand_f3_proximal_link"/>
    <origin xyz="0 -0.05 0.0754" rpy="-1.570796 0 -1.570796"/><axis xyz="0 0 -1"/><limit lower="0" upper="2.443389" velocity="2" effort="1.5"/>
  </joint>
  <link name="hand_f3_proximal_link">
    <inertial><origin xyz="0.03172 0.00107 -0.000586"/><mass value="0.057957"/><inertia ixx="4.61e-06" ixy="0" ixz="0" iyy="3.59e-05" iyz="0" izz="3.682e-05"/></inertial>
    <collision><origin xyz="0.037 0 0"/><geometry><box size="0.066 0.025 0.021"/></geometry></collision>
  </link>
  <joint name="hand_f3_distal_joint" type="revolute"><parent link="hand_f3_proximal_link"/><child link="hand_f3_distal_link"/>
    <origin xyz="0.07 0 0" rpy="0 0 -0.690452"/><axis xyz="0 0 -1"/><limit lower="0" upper="0.837733" velocity="0.667" effort="1.5"/>
  </joint>
  <link name="hand_f3_distal_link">
    <inertial><origin xyz="0.01970974 0.00182016 0.00020041"/><mass value="0.03421781"/><inertia ixx="2.87e-06" ixy="0" ixz="0" iyy="1.329e-05" iyz="0" izz="1.214e-05"/></inertial>
    <collision><origin xyz="0.023 0 0"/><geometry><box size="0.046 0.019 0.021"/></geometry></collision>
    <collision name="tip_body"><origin xyz="0.046 0 0"/><geometry><cylinder radius="0.0095" length="0.017"/></geometry></collision>
    <collision name="tip_cap0"><origin xyz="0.046 0 -0.0085"/><geometry><sphere radius="0.0095"/></geometry></collision>
    <collision name="tip_cap1"><origin xyz="0.046 0 0.0085"/><geometry><sphere radius="0.0095"/></geometry></collision>
  </link>
</robot>
