# Hand-written plan (no planner): side grasp near the centre of mass, lift 0.05 m, then rotate 90 deg about the world x axis through the object centre.
# Poses are the hand frame E in the world [x y z qw qx qy qz]; t are segment durations [s].
# Made for the default cuboid of scenes/lift_rotate.yaml (0.06 x 0.06 x 0.20 m at (0.60, 0, 0.85), yaw -20 deg); the joint
# configuration of the (via) pre-grasp comes from `wrenchgrasp ik --in world --base "0 0 0.78 1 0 0 0"
# --frame hand --free-value 0` at the pre-grasp pose below.
actions:
  - MoveGripper: {q: [0, 0.3, 0.3, 0.3], qdot: [1, 1, 1, 1], current: [1.5, 1.5, 1.5, 1.5]}
  # to a via pose 0.15 m above the pre-grasp, elbow up (the forearm must stay clear of the table)
  - MoveJoint:
      s_q:
        - {q: [-0.5612, 0.9983, 0.0029, -1.4795, 1.4025, 1.698, 0.6533], t: 4.0}
  # down to the pre-grasp 0.1 m from the box's -y face, then horizontally onto it: palm 5 mm from it
  - MoveTask: {s_r: [{pose: [0.527321, -0.199685, 0.850000, 0.405580, -0.579228, -0.405580, -0.579228], t: 2.0}, {pose: [0.561523, -0.105715, 0.850000, 0.405580, -0.579228, -0.405580, -0.579228], t: 2.0}]}
  - MoveGripper: {q: [0, 2.2, 2.2, 2.2], qdot: [1, 1, 1, 1], current: [1.5, 1.5, 1.5, 1.5]}
  - Grasp: {}
  # up 0.05 m, then 90 deg about world x through the object centre, in 15 deg steps along the arc
  - MoveTask:
      s_r:
        - {pose: [0.561523, -0.105715, 0.900000, 0.405580, -0.579228, -0.405580, -0.579228], t: 1.5}
        - {pose: [0.561523, -0.102113, 0.927361, 0.326506, -0.627211, -0.477715, -0.521334], t: 0.6}
        - {pose: [0.561523, -0.091552, 0.952858, 0.241845, -0.664463, -0.541675, -0.454519], t: 0.6}
        - {pose: [0.561523, -0.074752, 0.974752, 0.153046, -0.690346, -0.596368, -0.379928], t: 0.6}
        - {pose: [0.561523, -0.052858, 0.991552, 0.061629, -0.704416, -0.640857, -0.298836], t: 0.6}
        - {pose: [0.561523, -0.027361, 1.002113, 0.030843, 0.706434, 0.674380, 0.212631], t: 0.6}
        - {pose: [0.561523, -0.000000, 1.005715, 0.122788, 0.696364, 0.696364, 0.122788], t: 0.6}
