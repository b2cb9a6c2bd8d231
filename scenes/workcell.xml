<!-- The static workcell: floor, walls, a pedestal carrying the arm, a table, the fixed camera and lights.
     The scenario composer (src/sim/scene_composer.cc) attaches models/lwr4plus.xml at body "arm_mount",
     models/barrett_hand.xml at the arm's "flange", and the scenario's objects to the worldbody.
     Contact and solver settings: with MuJoCo's defaults (pyramidal cones, soft contacts) every
     grasp creeps; elliptic cones, impratio 10, noslip and stiff contacts make the slip boundary Coulomb's.
     Friction: MuJoCo takes the larger of two geoms' coefficients, so the table and the hand carry a low
     coefficient (0.1) and the object's own friction decides every contact it is in. -->
<mujoco model="wrenchgrasp_workcell">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" gravity="0 0 -9.81" cone="elliptic" impratio="10" noslip_iterations="5"
          solver="Newton" iterations="50" tolerance="1e-8"/>
  <!-- MuJoCo 2.2 allocates and clears its buffers for the declared maxima (njmax 3000 cost 0.97 s
       and 112 MiB per model). The shipped scenarios peak at 8 contacts and 36 constraint rows
       (Simulation::peak_contacts and peak_constraint_rows); these maxima leave a margin of more
       than 10x, and an overflow stops the run with an error naming the buffer. -->
  <size njmax="500" nconmax="100"/>
  <visual>
    <global offwidth="1280" offheight="960" fovy="45"/>
    <!-- 16 slices and 8 stacks per capsule, sphere and cylinder instead of MuJoCo's 28 and 16: a
         third of the triangles, whose vertices llvmpipe processes on the rendering thread before
         it rasterises (default camera: that thread's 3.3 -> 2.2 ms a frame, three interleaved
         rounds). The arm's outline moves by a pixel; the boxes and their tags draw the same. -->
    <quality shadowsize="2048" offsamples="0" numslices="16" numstacks="8"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.4 0.4 0.4" specular="0.1 0.1 0.1"/>
    <map znear="0.02" zfar="30"/>
  </visual>
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.55 0.55 0.58" rgb2="0.45 0.45 0.48"
             width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="8 8" reflectance="0"/>
    <material name="table_mat" rgba="0.62 0.50 0.36 1" reflectance="0"/>
    <material name="wall_mat" rgba="0.85 0.86 0.88 1" reflectance="0"/>
  </asset>
  <default>
    <default class="static">
      <geom contype="1" conaffinity="1" condim="3" friction="0.1 0.005 0.0001" group="0"/>
    </default>
  </default>
  <worldbody>
    <light name="key" directional="true" pos="1 -1 3" dir="-0.3 0.4 -1" diffuse="0.6 0.6 0.6" castshadow="true"/>
    <light name="fill" directional="true" pos="-1 1 3" dir="0.3 -0.2 -1" diffuse="0.3 0.3 0.3" castshadow="false"/>
    <!-- a plane's third size is only the spacing of the grid it is drawn as: 0.5 m draws the same
         picture as 0.05 m under these directional lights, with 144 quads instead of 14,400 -->
    <geom name="floor" class="static" type="plane" size="3 3 0.5" material="floor_mat"/>
    <!-- the walls are planes facing into the room, each a half-space to MuJoCo and FCL: the arm
         cannot reach past their ends. As thin boxes their bounding spheres (2.4 and 1.9 m) took
         in the whole robot, and MuJoCo ran 44 box tests against them every step for no contact:
         17 of the composed model's 90 us per step. -->
    <geom name="wall_back" class="static" type="plane" pos="-0.98 0 1.25" quat="0.7071068 0 0.7071068 0"
          size="1.25 2.0 0.5" material="wall_mat"/>
    <geom name="wall_side" class="static" type="plane" pos="0.3 1.28 1.25" quat="0.7071068 0.7071068 0 0"
          size="1.5 1.25 0.5" material="wall_mat"/>
    <!-- The table top's upper face as the arm and the hand touch it: a plane (contype 0 / conaffinity 3),
         with the table top's friction and softness. MuJoCo 2.2 tested every hand and arm geom within
         the box's 0.61 m bounding sphere against the box every step, for no contact (box-box, ~3.5k
         instructions each): 7 % of `run scenes/lift_up.yaml`. A plane rejects a geom by its height.
         Geoms of group 3 are such contact stand-ins: not drawn, not obstacles to the planner (the box
         is), and a robot contact beyond the plane's size (the box's footprint) stops the simulation
         with an error, as the box would not have been there. -->
    <geom name="table_top_surface" type="plane" pos="0.62 0 0.75" size="0.35 0.5 0.5" group="3" rgba="0 0 0 0"
          friction="0.1 0.005 0.0001" solref="0.005 1" solimp="0.95 0.99 0.001" condim="4" contype="0" conaffinity="3"/>
    <!-- The solids stand in bodies of their own, without joints (static, welded to the world), not
         in the worldbody: MuJoCo 2.2 tests every geom of the worldbody against every geom of every
         body, each step, while bodies go through its sweep-and-prune first. Here that was ~380 geom
         pairs a step, now ~230 (callgrind, 2 s of `sim scenes/lift_up.yaml`: collision 335 -> 300
         M instructions; the run's physics is the same to the last digit). The planes stay in the
         worldbody: a plane's bounding box is the whole world anyway. -->
    <body name="pedestal_body">
      <geom name="pedestal" class="static" type="box" pos="0 0 0.39" size="0.15 0.15 0.39" rgba="0.35 0.35 0.4 1"/>
    </body>
    <body name="table_top_body">
      <geom name="table_top" class="static" type="box" pos="0.62 0 0.725" size="0.35 0.5 0.025" material="table_mat"
            solref="0.005 1" solimp="0.95 0.99 0.001" condim="4" contype="8" conaffinity="0"/>
      <!-- table_top: contype 8 / conaffinity 0 touches of a scenario object only the small spheres at its
           corners, not its box (src/sim/scene_composer.cc, ObjectContacts: MuJoCo 2.2's box-box collider
           launched a resting cuboid at some poses; sphere-box contacts are exact). The planner and the
           renderer take it as the table. The robot touches table_top_surface instead. -->
    </body>
    <body name="table_legs_body">
      <geom name="table_leg_1" class="static" type="cylinder" pos="0.32 -0.45 0.35" size="0.025 0.35" material="table_mat"/>
      <geom name="table_leg_2" class="static" type="cylinder" pos="0.92 -0.45 0.35" size="0.025 0.35" material="table_mat"/>
      <geom name="table_leg_3" class="static" type="cylinder" pos="0.32 0.45 0.35" size="0.025 0.35" material="table_mat"/>
      <geom name="table_leg_4" class="static" type="cylinder" pos="0.92 0.45 0.35" size="0.025 0.35" material="table_mat"/>
    </body>
    <!-- the stand-alone camera (SAC), looking at the table's workspace from the front-right, 0.85 m from the default object -->
    <camera name="scene_cam" pos="1.107 -0.273 1.475" xyaxes="0.47410 0.88047 0 -0.64706 0.34842 0.67817" fovy="30"/>
    <!-- a close view of the robot and the table for videos (the video camera of wrenchgrasp run and sim) -->
    <camera name="video_cam" pos="1.45 -0.95 1.45" xyaxes="0.67798 0.73508 0 -0.24704 0.22786 0.94183" fovy="45"/>
    <!-- a wide view of the whole workcell -->
    <camera name="overview_cam" pos="1.9 -1.5 1.75" xyaxes="0.62 0.78 0 -0.30 0.24 0.92" fovy="50"/>
    <body name="arm_mount" pos="0 0 0.78"/>
  </worldbody>
</mujoco>
