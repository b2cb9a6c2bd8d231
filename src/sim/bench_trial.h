// The physics benchmark's trials (`bench grasps`): does a stored grasp hold its object through a
// task, and how much more of the task's wrenches does it take? Unlike the agent's task trial
// (sim/task_trial.h), the object is held fixed while the fingers close, so the contacts tested are
// the stored ones the predictions are computed from:
//   1. the object rests on a table at X_WO, held there (a fixture); the hand stands at
//      X_WE = X_WO X_OE in the stored preshape and closes as the agent's Grasp does until every
//      joint stalls, then holds `hold_settle` s;
//   2. the object is released (gravity on, resting on the table); if it moves more than
//      `unstable_m` or `unstable_deg` in the hand within `release_time` s, the trial is unstable;
//   3. the palm carries the object through the task's poses at the planner's speed limits, each
//      user wrench applied at each pose (ramped on, held, ramped off), as in `run`; the object-to-
//      hand drift is judged by the run's criterion (1 cm, 10 deg) and DexGraspBench's (5 cm, 15
//      deg);
//   4. at the last pose, once the task was held by the run's criterion: gravity is cancelled (an
//      opposite force at the centre of mass, ramped over `unload_time`) and each wrench of
//      `margin_wrenches_O` in turn is applied as k w with k rising from 0 at `margin_rate` per
//      second, until the run's criterion breaks or k reaches the cap; k* = the smallest k over the
//      wrenches (capped at `max_margin`); k falls back to 0 over `unload_time` between wrenches.
//      k* is the measured counterpart of a GWS prediction WQ(w) x squeeze, which is also the
//      multiplier of w alone.
// The shake test is DexGraspBench's: the same closing with the object held (no table, gravity
// cancelled), released, then a force of 10 m g along +x, -x, +y, -y, +z, -z of the object frame,
// 2 s each, one after the other; passed when the object stayed within 5 cm and 15 degrees.
// Deterministic: a trial depends only on its inputs.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/pose.h"
#include "core/scenario.h"
#include "core/wrench.h"
#include "grasp/grasp.h"
#include "sim/trial_params.h"

namespace wg::sim {

struct BenchTrialParams {
  TaskTrialParams task;        // closing and carrying (the caller passes the planner's values)
  double hold_settle = 0.3;    // [s] object still held after the stall
  double release_time = 0.2;   // [s] watched after the release
  double unstable_m = 0.002;   // [m] moved in the hand after release: unstable
  double unstable_deg = 2.0;   // [deg]
  double margin_rate = 2.0;    // [1/s] of k
  double max_margin = 4.0;     // k* cap
  double unload_time = 0.2;    // [s] gravity cancelled / a wrench removed over this
  double shake_factor = 10.0;  // shake force = this x m g
  double shake_time = 2.0;     // [s] per direction
};

struct BenchTrialSpec {
  TaskTrialSpec task;                           // weakest_O is not used
  std::vector<core::Wrench> margin_wrenches_O;  // the wrenches k* is measured against
};

struct ClosedGrasp {
  bool stalled = false;
  int contacts = 0;            // hand-object contacts after closing
  double normal_force = 0;     // [N] total, after closing
  std::string finger_missing;  // "F1".."F3" without contact, or ""
  bool unstable = false;       // moved beyond the release limits
  double release_drift_m = 0, release_drift_deg = 0;
};

struct BenchTrialResult {
  ClosedGrasp closed;
  bool held_run = false;              // through the task, by the run's criterion
  bool held_dex = false;              // ... by DexGraspBench's
  double drift_m = 0, drift_deg = 0;  // worst object-to-hand drift through the task (up to a loss)
  double k_star = 0;                  // 0 unless held_run
  std::vector<double> k_per_wrench;   // measured per margin wrench (the cap when not reached)
  double simulated_seconds = 0, wall_seconds = 0;
  std::string reason;  // why it did not hold, or ""
};

struct ShakeResult {
  ClosedGrasp closed;
  bool held_dex = false, held_run = false;
  double drift_m = 0, drift_deg = 0;
  // "+x" ... "-z" where the criterion broke first, "closing" or "release" when the grasp was not
  // made (bench trial's steps 1-2), "" when held
  std::string lost_along;
  double simulated_seconds = 0, wall_seconds = 0;
};

class HandSimulation;

// Throws SimulationError when the physics diverges. `observe` (may be empty) is called after every
// step (render/hand_trial_video.h records a video with it).
BenchTrialResult RunBenchTrial(const BenchTrialSpec& spec, const grasp::GraspRecord& grasp,
                               const BenchTrialParams& params,
                               const std::function<void(HandSimulation&)>& observe = {});
ShakeResult RunShakeTest(const core::ObjectSpec& object, const grasp::GraspRecord& grasp,
                         const BenchTrialParams& params);

// For each grasp: whether its hand, at the object resting at object.X_WO, stays clear of the
// table in both its preshape and its closed configuration (a grasp from below the table top is
// not feasible). One model for all grasps.
std::vector<bool> GraspsClearOfTable(const core::ObjectSpec& object,
                                     const std::vector<grasp::GraspRecord>& grasps);

}  // namespace wg::sim
