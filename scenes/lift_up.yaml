# The paper's first task: lift the cuboid 0.1 m straight up.
name: lift_up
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
      - {id: 0, size: 0.045, face: +x}
      - {id: 1, size: 0.045, face: +z}
      - {id: 2, size: 0.045, face: -y}
      - {id: 3, size: 0.045, face: -x}
      - {id: 4, size: 0.045, face: +y}
task:
  object: box
  poses:
    - {translate: [0, 0, 0.10]}
  wrenches: [gravity]
planner: {gamma: 0.9, free_joint: 2, free_joint_increment: 0.01, inflate: 0.01}
verify: {d_max: 1.0}
expect: {outcome: success, held: true, grasp_face: +z, max_final_pose_error_m: 0.002,
         max_final_pose_error_deg: 0.5}
