# The lift-up task with an extra external wrench in W: a 10 N horizontal push along world y on the
# object during the task (someone pushes it sideways). A grasp that resists the push as well as
# gravity is chosen instead of the lift-up's top grasp.
name: lift_up_push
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
  wrenches:
    - gravity
    - {force: [0, 10, 0], torque: [0, 0, 0], frame: world}
planner: {gamma: 0.9, free_joint: 2, free_joint_increment: 0.01, inflate: 0.01}
# The push acts in the physics (ramped on over 0.5 s, held 1 s, ramped off) at the task pose;
# the agent re-simulates its choice in the hand-only task trial and takes a grasp that holds it.
expect: {outcome: success, held: true, grasp_face_not: +z, max_final_pose_error_m: 0.002,
         max_final_pose_error_deg: 0.5}
