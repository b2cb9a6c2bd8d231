<!-- KUKA LWR 4+ for MuJoCo: the same kinematics and inertias as models/lwr4plus.urdf (proved by a test).
     Joint torque actuators (KUKA torque limits), joint position/velocity/torque sensors.
     The flange body carries the tool; the scenario composer attaches the hand there.
     Arm geoms: contype 1, conaffinity 5 = 1 (the workcell, the hand) + 4 (the scenario objects' boxes). -->
<mujoco model="lwr4plus">
  <compiler angle="radian" autolimits="true"/>
  <default>
    <default class="lwr">
      <joint damping="0.5" armature="0.05"/>
      <geom type="capsule" rgba="1 0.45 0.1 1" contype="1" conaffinity="5" condim="3" group="1"/>
    </default>
  </default>
  <worldbody>
    <body name="arm_base_link" childclass="lwr">
      <inertial pos="0 0 0.055" mass="2.0" diaginertia="0.00383 0.00383 0.0049"/>
      <geom name="arm_base_geom" fromto="0 0 0 0 0 0.11" size="0.07" rgba="0.3 0.3 0.3 1"/>
      <body name="arm_1_link" pos="0 0 0.11">
        <inertial pos="0 -0.025 0.12" mass="2.7" diaginertia="0.0114751 0.0114751 0.00486"/>
        <joint name="arm_0_joint" axis="0 0 1" range="-2.967059728 2.967059728"/>
        <geom name="arm_1_geom" fromto="0 0 0 0 0 0.2005" size="0.07"/>
        <body name="arm_2_link" pos="0 0 0.2005">
          <inertial pos="0 0.025 0.08" mass="2.7" diaginertia="0.01143 0.01143 0.00486"/>
          <joint name="arm_1_joint" axis="0 1 0" range="-2.094395102 2.094395102"/>
          <geom name="arm_2_geom" fromto="0 0 0 0 0 0.2" size="0.065"/>
          <body name="arm_3_link" pos="0 0 0.2">
            <inertial pos="0 0.025 0.12" mass="2.5" diaginertia="0.0105833 0.0105833 0.0045"/>
            <joint name="arm_2_joint" axis="0 0 1" range="-2.967059728 2.967059728"/>
            <geom name="arm_3_geom" fromto="0 0 0 0 0 0.2" size="0.065"/>
            <body name="arm_4_link" pos="0 0 0.2">
              <inertial pos="0 -0.025 0.08" mass="2.5" diaginertia="0.0105833 0.0105833 0.0045"/>
              <joint name="arm_3_joint" axis="0 -1 0" range="-2.094395102 2.094395102"/>
              <geom name="arm_4_geom" fromto="0 0 0 0 0 0.2" size="0.065"/>
              <body name="arm_5_link" pos="0 0 0.2">
                <inertial pos="0 0 0.1" mass="1.7" diaginertia="0.00664417 0.00664417 0.00306"/>
                <joint name="arm_4_joint" axis="0 0 1" range="-2.967059728 2.967059728"/>
                <geom name="arm_5_geom" fromto="0 0 0 0 0 0.19" size="0.065"/>
                <body name="arm_6_link" pos="0 0 0.19">
                  <inertial pos="0 0 0.02" mass="1.6" diaginertia="0.00336 0.00336 0.00288"/>
                  <joint name="arm_5_joint" axis="0 1 0" range="-2.094395102 2.094395102"/>
                  <geom name="arm_6_geom" type="sphere" size="0.08"/>
                  <body name="arm_7_link" pos="0 0 0.078">
                    <inertial pos="0 0 -0.012" mass="0.3" diaginertia="0.00016 0.00016 0.00024"/>
                    <joint name="arm_6_joint" axis="0 0 1" range="-2.967059728 2.967059728"/>
                    <geom name="arm_7_geom" type="cylinder" pos="0 0 -0.025" size="0.04 0.025" rgba="0.3 0.3 0.3 1"/>
                    <body name="flange">
                      <site name="flange" size="0.005" group="4"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <!-- the static base is welded to the world, which disables MuJoCo's parent-child filter; links 5 and 7
       share the wrist housing -->
  <contact>
    <exclude body1="arm_base_link" body2="arm_1_link"/>
    <exclude body1="arm_5_link" body2="arm_7_link"/>
  </contact>
  <actuator>
    <motor name="arm_0_motor" joint="arm_0_joint" gear="1" ctrlrange="-176 176"/>
    <motor name="arm_1_motor" joint="arm_1_joint" gear="1" ctrlrange="-176 176"/>
    <motor name="arm_2_motor" joint="arm_2_joint" gear="1" ctrlrange="-100 100"/>
    <motor name="arm_3_motor" joint="arm_3_joint" gear="1" ctrlrange="-100 100"/>
    <motor name="arm_4_motor" joint="arm_4_joint" gear="1" ctrlrange="-100 100"/>
    <motor name="arm_5_motor" joint="arm_5_joint" gear="1" ctrlrange="-38 38"/>
    <motor name="arm_6_motor" joint="arm_6_joint" gear="1" ctrlrange="-38 38"/>
  </actuator>
  <sensor>
    <jointpos name="arm_0_pos" joint="arm_0_joint"/>
    <jointpos name="arm_1_pos" joint="arm_1_joint"/>
    <jointpos name="arm_2_pos" joint="arm_2_joint"/>
    <jointpos name="arm_3_pos" joint="arm_3_joint"/>
    <jointpos name="arm_4_pos" joint="arm_4_joint"/>
    <jointpos name="arm_5_pos" joint="arm_5_joint"/>
    <jointpos name="arm_6_pos" joint="arm_6_joint"/>
    <jointvel name="arm_0_vel" joint="arm_0_joint"/>
    <jointvel name="arm_1_vel" joint="arm_1_joint"/>
    <jointvel name="arm_2_vel" joint="arm_2_joint"/>
    <jointvel name="arm_3_vel" joint="arm_3_joint"/>
    <jointvel name="arm_4_vel" joint="arm_4_joint"/>
    <jointvel name="arm_5_vel" joint="arm_5_joint"/>
    <jointvel name="arm_6_vel" joint="arm_6_joint"/>
    <actuatorfrc name="arm_0_torque" actuator="arm_0_motor"/>
    <actuatorfrc name="arm_1_torque" actuator="arm_1_motor"/>
    <actuatorfrc name="arm_2_torque" actuator="arm_2_motor"/>
    <actuatorfrc name="arm_3_torque" actuator="arm_3_motor"/>
    <actuatorfrc name="arm_4_torque" actuator="arm_4_motor"/>
    <actuatorfrc name="arm_5_torque" actuator="arm_5_motor"/>
    <actuatorfrc name="arm_6_torque" actuator="arm_6_motor"/>
  </sensor>
</mujoco>
