// The hand-only task trial: does a stored grasp hold its object through the task, physically?
// Fast (the hand-only model steps ~40,000 times a second) and close to what the whole agent's run
// does to the grasp:
//   1. the object rests on a table at its (believed) pose, gravity on; the hand (its mount welded
//      to a mocap body) stands at X_WE = X_WO X_OE in the stored preshape and closes as the
//      agent's Grasp does (the planner's closing speed, current and squeeze beyond q_gr) until
//      every finger stalls;
//   2. the palm carries the object through the task's poses at the planner's speed limits, each
//      user wrench of the task applied at each pose (ramped on, held, ramped off), as in `run`;
//   3. at the last pose, an extra copy of the task wrench the grasp is weakest against (the
//      column of W with the lowest WQ) rises from 0 until the object slips or k reaches the safety
//      factor: the grasp held gravity, the task's wrenches and (k - 1) extra weakest wrenches; k*
//      is the margin, capped at the safety factor (the benchmark's trial, sim/bench_trial.h,
//      measures it further).
// The object must stay within the hold criterion (core/hold_criterion.h) of its place in the hand
// through steps 2-3 (up to k*); the trial passes when it does, k* >= the safety factor, and the
// task's drift (step 2) stays within the hold bounds divided by the safety factor: the trial
// models the run, not exactly (the arm's compliance, the closing on a perceived pose), so a grasp
// that used most of the bound in the trial can pass it in the run. Of 377 variants' chosen grasps
// (lift_up's 430-variant set), the three that drifted 8.6-9.9 mm in the trial drifted 7.2-16.2 mm
// in the run, two of them beyond the bound; every other one drifted at most 4.4 mm in the trial.
#pragma once

#include <string>
#include <vector>

#include "core/pose.h"
#include "core/scenario.h"
#include "grasp/grasp.h"
#include "robot/tactile_pads.h"
#include "sim/barrett_hand.h"
#include "sim/trial_params.h"

namespace wg::sim {

struct TaskTrialResult {
  bool closed = false;     // every finger stalled and the object is in the hand after settling
  bool held_task = false;  // within the hold criterion through the task (step 2)
  double k_star = 0;       // margin (step 3), at most the safety factor; 0 when not held
  bool passed = false;     // held_task, k_star >= safety_factor, drift within bound / factor
  double drift_m = 0, drift_deg = 0;  // worst object-to-hand drift through the task
  double normal_force = 0;            // [N] total hand-object normal force after settling
  int contacts = 0;                   // hand-object contacts after settling
  // the tactile cells after settling, as the agent's Grasp action reads them (alpha)
  Eigen::Matrix<double, robot::tactile::kTactileCells, 1> pressure_closed =
      Eigen::Matrix<double, robot::tactile::kTactileCells, 1>::Zero();
  // the hand in the object frame after settling against the stored X_OE: closing on an object
  // that stands free on the table moves it where the generator's fixed object stayed put
  core::PoseError closed_vs_stored;
  double simulated_seconds = 0, wall_seconds = 0;
  std::string reason;  // why it did not pass
};

// Throws SimulationError when the physics diverges.
TaskTrialResult RunTaskTrial(const TaskTrialSpec& spec, const grasp::GraspRecord& grasp,
                             const TaskTrialParams& params = {},
                             const HandControllerParams& hand = {});

}  // namespace wg::sim
