# The default box near the table's left edge, top right in the camera's image. In the hand, the
# fingers cover the top tag and the +x tag is grazing: the camera sees one 40 mm tag at 45 deg,
# whose pose is 4.6 mm off along the line of sight and 0.65 mm across it. Taking that pose whole
# left the box 4.8 mm from its goal; weighed by its corners' information with the wrist's centre
# of mass (agent/plan_executor.h), 0.4-1.0 mm.
name: in_hand_single_tag
seed: 3
workcell: ../../scenes/workcell.xml
robot: {q0: [0, 0.5, 0, -1.4, 0, 1.24, 0], hand_q0: [0, 0, 0, 0]}
objects:
  - name: box
    size: [0.06, 0.06, 0.20]
    mass: 0.5
    friction: 0.8
    pose: {xyz: [0.50, 0.20, 0.85], rpy_deg: [0, 0, 30]}
    markers:
      - {id: 0, size: 0.040, face: +x}
      - {id: 1, size: 0.040, face: +z}
      - {id: 2, size: 0.040, face: -y}
      - {id: 3, size: 0.040, face: -x}
      - {id: 4, size: 0.040, face: +y}
task:
  object: box
  poses:
    - {translate: [0, 0, 0.10]}
  wrenches: [gravity]
planner: {gamma: 0.9, free_joint: 2, free_joint_increment: 0.01, inflate: 0.01}
verify: {d_max: 1.0}
expect: {outcome: success, held: true, max_final_pose_error_m: 0.002, max_final_pose_error_deg: 0.5}
