# The ctest suite of `bench grasps`: 2 cuboids x 2 task families, one task each.
name: small
base: ../../scenes/lift_up.yaml  # workcell, table height, planner (relative to this file)
object_mode: new                 # new: the ranges of `scenarios vary --objects new`
objects: 2
families: [lift, rotate_y]
tasks_per_family: 1
sample_grasps: 4                 # feasible grasps trialed per case beside the strategies' choices
verify_trials: 3                 # task-verified: at most this many agent trials per case
shake: true                      # DexGraspBench's 6-direction test of each strategy's choice
seed: 7
