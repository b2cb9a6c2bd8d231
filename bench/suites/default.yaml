# The README's physics benchmark: 20 cuboids x 4 task families.
name: default
base: ../../scenes/lift_up.yaml
object_mode: new
objects: 20
families: [lift, rotate_x, rotate_y, push]
tasks_per_family: 1
sample_grasps: 12
verify_trials: 6
shake: true
seed: 2026
