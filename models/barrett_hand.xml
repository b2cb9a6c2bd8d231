<!-- BarrettHand BH8-280 for MuJoCo: the same frames, joints and inertias as models/barrett_hand.urdf (proved by a test).
     Finger motors are torque actuators driven by the simulated Barrett controller (src/sim/barrett_hand.cc), which
     implements position control with velocity and current limits, the worm-gear brake and the TorqueSwitch breakaway.
     The equality constraints couple the two spread joints (mirrored) and each distal to proximal / 3; the controller
     switches a distal coupling off at breakaway. Tactile pads: one site per pad (touch sensor = pad total, ground
     truth); the 24 cells of each pad are computed from the contact list (src/sim/tactile.cc).
     Hand geoms have contype 2 / conaffinity 1: they touch the arm, objects and the table, never each other. -->
<mujoco model="barrett_hand">
  <compiler angle="radian" autolimits="true"/>
  <default>
    <default class="hand">
      <joint damping="0.05" armature="0.002"/>
      <geom contype="2" conaffinity="1" condim="4" friction="0.1 0.005 0.0001" solref="0.005 1" solimp="0.95 0.99 0.001" rgba="0.25 0.25 0.28 1" group="1"/>
      <site group="4" rgba="0.2 0.8 0.2 0.3"/>
    </default>
  </default>
  <worldbody>
    <body name="hand_mount_link" childclass="hand">
      <inertial pos="0 0 0.0175" mass="0.25" diaginertia="0.0002 0.0002 0.00025"/>
      <geom name="hand_adapter_geom" type="cylinder" size="0.045 0.0175" pos="0 0 0.0175" rgba="0.6 0.6 0.6 1"/>
      <site name="hand_ft_site" size="0.004"/>
      <body name="hand_palm_link" pos="0 0 0.035">
        <inertial pos="0.000355 -0.00499 0.04865" mass="0.6335287" diaginertia="0.00102103 0.00080944 0.00068788"/>
        <geom name="hand_palm_geom0" type="cylinder" size="0.045 0.0175" pos="0 0 0.0175"/>
        <geom name="hand_palm_geom1" type="box" size="0.045 0.03 0.02125" pos="0 0 0.05625"/>
        <geom name="hand_palm_geom2" type="box" size="0.014 0.014 0.0175" pos="0 -0.044 0.0525"/>
        <site name="hand_palm_site" size="0.004"/>
        <site name="hand_grasp_site" pos="0 0 0.12" size="0.004"/>
        <site name="hand_palm_pad" type="box" pos="0 0 0.0775" size="0.0385 0.0210 0.0020"/>
        <body name="hand_f1_knuckle_link" pos="0.02497 0 0.0587966" quat="0.7071068 0 0 0.7071068">
          <inertial pos="0.03201666 -0.00086502 0.00890075" mass="0.1625268" diaginertia="2.567e-05 8.818e-05 7.827e-05"/>
          <joint name="hand_spread_1_joint" axis="0 0 -1" range="0 3.141593" armature="0.001"/>
          <geom name="hand_f1_knuckle_geom0" type="box" size="0.0376 0.01395 0.0155" pos="0.0271 0 0.00196"/>
          <body name="hand_f1_proximal_link" pos="0.05 0 0.0166034" quat="0.7071068 -0.7071068 0 0">
            <inertial pos="0.03172 0.00107 -0.000586" mass="0.057957" diaginertia="4.61e-06 3.59e-05 3.682e-05"/>
            <joint name="hand_f1_proximal_joint" axis="0 0 -1" range="0 2.443389"/>
            <geom name="hand_f1_proximal_geom0" type="box" size="0.033 0.0125 0.0105" pos="0.037 0 0"/>
            <body name="hand_f1_distal_link" pos="0.07 0 0" quat="0.940999 0 0 -0.3384094">
              <inertial pos="0.01970974 0.00182016 0.00020041" mass="0.03421781" diaginertia="2.87e-06 1.329e-05 1.214e-05"/>
              <joint name="hand_f1_distal_joint" axis="0 0 -1" range="0 0.837733"/>
              <geom name="hand_f1_distal_geom0" type="box" size="0.023 0.0095 0.0105" pos="0.023 0 0"/>
              <geom name="hand_f1_distal_geom1" type="capsule" size="0.0095" fromto="0.046 0 -0.0085 0.046 0 0.0085"/>
              <site name="hand_f1_pad" type="box" pos="0.0385 -0.0060 0" size="0.0190 0.0060 0.0106"/>
              <site name="hand_f1_tip_site" pos="0.0555 0 0" size="0.003"/>
            </body>
          </body>
        </body>
        <body name="hand_f2_knuckle_link" pos="-0.02497 0 0.0587966" quat="0.7071068 0 0 0.7071068">
          <inertial pos="0.03201666 -0.00086502 0.00890075" mass="0.1625268" diaginertia="2.567e-05 8.818e-05 7.827e-05"/>
          <joint name="hand_spread_2_joint" axis="0 0 1" range="0 3.141593" armature="0.001"/>
          <geom name="hand_f2_knuckle_geom0" type="box" size="0.0376 0.01395 0.0155" pos="0.0271 0 0.00196"/>
          <body name="hand_f2_proximal_link" pos="0.05 0 0.0166034" quat="0.7071068 -0.7071068 0 0">
            <inertial pos="0.03172 0.00107 -0.000586" mass="0.057957" diaginertia="4.61e-06 3.59e-05 3.682e-05"/>
            <joint name="hand_f2_proximal_joint" axis="0 0 -1" range="0 2.443389"/>
            <geom name="hand_f2_proximal_geom0" type="box" size="0.033 0.0125 0.0105" pos="0.037 0 0"/>
            <body name="hand_f2_distal_link" pos="0.07 0 0" quat="0.940999 0 0 -0.3384094">
              <inertial pos="0.01970974 0.00182016 0.00020041" mass="0.03421781" diaginertia="2.87e-06 1.329e-05 1.214e-05"/>
              <joint name="hand_f2_distal_joint" axis="0 0 -1" range="0 0.837733"/>
              <geom name="hand_f2_distal_geom0" type="box" size="0.023 0.0095 0.0105" pos="0.023 0 0"/>
              <geom name="hand_f2_distal_geom1" type="capsule" size="0.0095" fromto="0.046 0 -0.0085 0.046 0 0.0085"/>
              <site name="hand_f2_pad" type="box" pos="0.0385 -0.0060 0" size="0.0190 0.0060 0.0106"/>
              <site name="hand_f2_tip_site" pos="0.0555 0 0" size="0.003"/>
            </body>
          </body>
        </body>
        <body name="hand_f3_proximal_link" pos="0 -0.05 0.0754" quat="0.5 -0.5 0.5 -0.5">
          <inertial pos="0.03172 0.00107 -0.000586" mass="0.057957" diaginertia="4.61e-06 3.59e-05 3.682e-05"/>
          <joint name="hand_f3_proximal_joint" axis="0 0 -1" range="0 2.443389"/>
          <geom name="hand_f3_proximal_geom0" type="box" size="0.033 0.0125 0.0105" pos="0.037 0 0"/>
          <body name="hand_f3_distal_link" pos="0.07 0 0" quat="0.940999 0 0 -0.3384094">
            <inertial pos="0.01970974 0.00182016 0.00020041" mass="0.03421781" diaginertia="2.87e-06 1.329e-05 1.214e-05"/>
            <joint name="hand_f3_distal_joint" axis="0 0 -1" range="0 0.837733"/>
            <geom name="hand_f3_distal_geom0" type="box" size="0.023 0.0095 0.0105" pos="0.023 0 0"/>
            <geom name="hand_f3_distal_geom1" type="capsule" size="0.0095" fromto="0.046 0 -0.0085 0.046 0 0.0085"/>
            <site name="hand_f3_pad" type="box" pos="0.0385 -0.0060 0" size="0.0190 0.0060 0.0106"/>
            <site name="hand_f3_tip_site" pos="0.0555 0 0" size="0.003"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <equality>
    <joint name="hand_spread_coupling" joint1="hand_spread_2_joint" joint2="hand_spread_1_joint" polycoef="0 1 0 0 0" solref="0.002 1"/>
    <joint name="hand_f1_coupling" joint1="hand_f1_distal_joint" joint2="hand_f1_proximal_joint" polycoef="0 0.3333333333 0 0 0" solref="0.002 1"/>
    <joint name="hand_f2_coupling" joint1="hand_f2_distal_joint" joint2="hand_f2_proximal_joint" polycoef="0 0.3333333333 0 0 0" solref="0.002 1"/>
    <joint name="hand_f3_coupling" joint1="hand_f3_distal_joint" joint2="hand_f3_proximal_joint" polycoef="0 0.3333333333 0 0 0" solref="0.002 1"/>
  </equality>
  <actuator>
    <motor name="hand_spread_motor" joint="hand_spread_1_joint" ctrlrange="-3 3"/>
    <motor name="hand_f1_proximal_motor" joint="hand_f1_proximal_joint" ctrlrange="-5 5"/>
    <motor name="hand_f2_proximal_motor" joint="hand_f2_proximal_joint" ctrlrange="-5 5"/>
    <motor name="hand_f3_proximal_motor" joint="hand_f3_proximal_joint" ctrlrange="-5 5"/>
    <motor name="hand_f1_distal_motor" joint="hand_f1_distal_joint" ctrlrange="-5 5"/>
    <motor name="hand_f2_distal_motor" joint="hand_f2_distal_joint" ctrlrange="-5 5"/>
    <motor name="hand_f3_distal_motor" joint="hand_f3_distal_joint" ctrlrange="-5 5"/>
  </actuator>
  <sensor>
    <force name="hand_ft_force" site="hand_ft_site"/>
    <torque name="hand_ft_torque" site="hand_ft_site"/>
    <touch name="hand_palm_touch" site="hand_palm_pad"/>
    <touch name="hand_f1_touch" site="hand_f1_pad"/>
    <touch name="hand_f2_touch" site="hand_f2_pad"/>
    <touch name="hand_f3_touch" site="hand_f3_pad"/>
  </sensor>
</mujoco>
