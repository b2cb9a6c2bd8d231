# Failure: the cuboid's only marker is on its bottom face, against the table: B_env cannot
# localise it and nothing downstream may use a stale pose.
name: no_marker
seed: 1
workcell: workcell.xml
robot: {q0: [0, 0.5, 0, -1.4, 0, 1.24, 0], hand_q0: [0, 0, 0, 0]}
objects:
  - name: box
    size: [0.06, 0.06, 0.20]
    mass: 0.5
    friction: 0.8
    pose: {xyz: [0.60, 0.0, 0.85], rpy_deg: [0, 0, -20]}
    markers:
      - {id: 5, size: 0.045, face: -z}
task:
  object: box
  poses:
    - {translate: [0, 0, 0.10]}
  wrenches: [gravity]
planner: {gamma: 0.9, free_joint: 2, free_joint_increment: 0.01, inflate: 0.01}
verify: {d_max: 1.0}
expect: {outcome: failure, failed_behaviour: B_env, held: false}
