# Hand-written plan (no planner): top grasp, lift 0.1 m.
# Poses are the hand frame E in the world [x y z qw qx qy qz]; t are segment durations [s].
# Made for the default cuboid of scenes/lift_up.yaml (0.06 x 0.06 x 0.20 m at (0.60, 0, 0.85), yaw -20 deg); the joint
# configuration of the (via) pre-grasp comes from `wrenchgrasp ik --in world --base "0 0 0.78 1 0 0 0"
# --frame hand --free-value 0` at the pre-grasp pose below.
actions:
  - MoveGripper: {q: [0, 0.3, 0.3, 0.3], qdot: [1, 1, 1, 1], current: [1.5, 1.5, 1.5, 1.5]}
  - MoveJoint:
      s_q:
        - {q: [0.0, 0.6589, 0.0, -1.3382, 0.0, 1.1445, 0.3491], t: 3.0}
  # straight down onto the box: palm 5 mm above its top face
  - MoveTask: {s_r: [{pose: [0.600000, 0.000000, 1.032500, 0.000000, 0.173648, 0.984808, 0.000000], t: 2.0}]}
  # close until the fingers stall (the TorqueSwitch lets the distals wrap), squeeze at 1.5 A
  - MoveGripper: {q: [0, 2.2, 2.2, 2.2], qdot: [1, 1, 1, 1], current: [1.5, 1.5, 1.5, 1.5]}
  - Grasp: {}
  - MoveTask: {s_r: [{pose: [0.600000, 0.000000, 1.132500, 0.000000, 0.173648, 0.984808, 0.000000], t: 2.0}]}
