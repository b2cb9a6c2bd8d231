// The constants and the task of a hand-only trial (sim/task_trial.h, sim/bench_trial.h), apart
// from the simulation so that modules without MuJoCo can fill them in.
#pragma once

#include <vector>

#include "core/finger_closing.h"
#include "core/pose.h"
#include "core/scenario.h"
#include "core/wrench.h"

namespace wg::sim {

struct TaskTrialParams {
  // closing, as the agent's plan closes (the caller passes the planner's values)
  core::FingerClosingParams closing;
  double stall_speed = 0.05;   // [rad/s]
  double stall_time = 0.05;    // [s]
  double close_timeout = 2.0;  // [s] after the travel at the closing speeds, as the gripper's
  double settle_time = 0.3;    // [s] after the stall, still on the table
  // carrying, at the planner's speed limits
  double max_linear_speed = 0.05;  // [m/s]
  double max_angular_speed = 0.5;  // [rad/s]
  // the margin: k rises to the safety factor, where the task trial stops (its verdict needs no
  // more)
  double margin_rate = 1.0;  // [1/s] of k
  double safety_factor = 1.5;
};

struct TaskTrialSpec {
  core::ObjectSpec object;                          // size, mass, friction; X_WO: where it rests
  std::vector<core::Pose> X_WO_task;                // the task's object poses T
  std::vector<core::TaskWrenchSpec> user_wrenches;  // W's wrenches other than gravity
  core::Wrench weakest_O = core::Wrench::Zero();    // the margin's wrench, object frame
};

}  // namespace wg::sim
