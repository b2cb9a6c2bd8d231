// The steps the hand-only trials share (sim/task_trial.h for the agent, sim/bench_trial.h for the
// physics benchmark), so that both close, carry and load a grasp the same way.
#pragma once

#include <string>

#include "core/pose.h"
#include "grasp/grasp.h"
#include "sim/hand_simulation.h"
#include "sim/trial_params.h"

namespace wg::sim {

// The height of the object's lowest corner at its pose: where the table's top is.
double LowestCornerZ(const core::ObjectSpec& object);

// Follows the object in the hand against the reference taken once the grasp is made, and keeps
// the worst drift seen.
class HoldTracker {
 public:
  explicit HoldTracker(HandSimulation& hs) : hs_(hs) {}
  void Reference() { X_EO0_ = hs_.HandPose().inverse() * hs_.ObjectPose(); }
  // One step with the object-frame wrench w_O plus the world-frame wrench w_W acting on the
  // object; returns whether the object is still within the run's hold criterion.
  bool Step(const core::Wrench& w_O, const core::Wrench& w_W);
  double drift_m = 0, drift_deg = 0;  // worst since Reference()
  double now_m = 0, now_deg = 0;      // after the last step

 private:
  HandSimulation& hs_;
  core::Pose X_EO0_ = core::Pose::Identity();
};

// Closes the hand from where it is on the grasp's q_gr as the agent's plan does, in the two moves
// of core::PlanFingerClosing; true once every joint has stalled after each move.
bool CloseHand(HandSimulation& hs, const grasp::GraspRecord& g, const TaskTrialParams& p);

// The first finger ("F1", "F2", "F3") with no contact on the object, or "".
std::string FingerWithoutContact(const HandSimulation& hs);

// Carries the object from the hand pose X_WE through the task's poses at the planner's speed
// limits, each user wrench applied at each pose (core/task_wrench_schedule.h). `keep_going`
// decides after each step whether to go on (the tracker's verdict is passed). Returns "" or
// where it stopped; X_WE ends at the last pose reached.
std::string CarryThroughTask(HandSimulation& hs, HoldTracker& tracker, const TaskTrialSpec& spec,
                             const grasp::GraspRecord& g, const TaskTrialParams& p,
                             core::Pose& X_WE, bool (*keep_going)(const HoldTracker&, bool held));

}  // namespace wg::sim
