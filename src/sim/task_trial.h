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
//      column of W with the lowest WQ) rises from 0 until the object slips: the grasp held
//      gravity, the task's wrenches and (k - 1) extra weakest wrenches; k* is the margin (capped).
// The object must stay within the hold criterion (core/hold_criterion.h) of its place in the hand
// through steps 2-3 (up to k*); the trial passes when it does and k* >= the safety factor.
#pragma once

#include <string>
#include <vector>

#include "core/pose.h"
#include "core/scenario.h"
#include "grasp/grasp.h"
#include "sim/barrett_hand.h"

namespace wg::sim {

struct TaskTrialParams {
  // closing, as the agent's Grasp action (the caller passes the planner's values)
  double close_velocity = 0.5;   // [rad/s]
  double close_current = 0.8;    // [A]
  double spread_velocity = 1.0;  // [rad/s] the spread holds q_gr's angle
  double spread_current = 1.5;   // [A]
  double squeeze = 0.35;         // [rad] beyond q_gr
  double stall_speed = 0.05;     // [rad/s]
  double stall_time = 0.05;      // [s]
  double close_timeout = 3.0;    // [s]
  double settle_time = 0.3;      // [s] after the stall, still on the table
  // carrying, at the planner's speed limits
  double max_linear_speed = 0.05;  // [m/s]
  double max_angular_speed = 0.5;  // [rad/s]
  // the margin
  double margin_rate = 1.0;  // [1/s] of k
  double max_margin = 4.0;   // k* is capped here
  double safety_factor = 1.5;
};

struct TaskTrialResult {
  bool closed = false;     // every finger stalled and the object is in the hand after settling
  bool held_task = false;  // within the hold criterion through the task (step 2)
  double k_star = 0;       // margin (step 3); 0 when the task was not held
  bool passed = false;     // held_task and k_star >= safety_factor
  double drift_m = 0, drift_deg = 0;  // worst object-to-hand drift through the task
  double normal_force = 0;            // [N] total hand-object normal force after settling
  int contacts = 0;                   // hand-object contacts after settling
  // the hand in the object frame after settling against the stored X_OE: closing on an object
  // that stands free on the table moves it where the generator's fixed object stayed put
  core::PoseError closed_vs_stored;
  double simulated_seconds = 0, wall_seconds = 0;
  std::string reason;  // why it did not pass
};

struct TaskTrialSpec {
  core::ObjectSpec object;                          // size, mass, friction; X_WO: where it rests
  std::vector<core::Pose> X_WO_task;                // the task's object poses T
  std::vector<core::TaskWrenchSpec> user_wrenches;  // W's wrenches other than gravity
  core::Wrench weakest_O = core::Wrench::Zero();    // the margin's wrench, object frame
};

// Throws SimulationError when the physics diverges.
TaskTrialResult RunTaskTrial(const TaskTrialSpec& spec, const grasp::GraspRecord& grasp,
                             const TaskTrialParams& params = {},
                             const HandControllerParams& hand = {});

}  // namespace wg::sim
