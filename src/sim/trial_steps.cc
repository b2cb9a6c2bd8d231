#include "sim/trial_steps.h"

#include <algorithm>
#include <cmath>

#include "core/hold_criterion.h"
#include "core/interpolation.h"
#include "core/plan.h"
#include "core/task_wrench_schedule.h"

namespace wg::sim {
namespace {

core::Wrench UserWrenchAt(const core::TaskWrenchSpec& w, double scale, bool object_frame) {
  const bool in_object = w.frame == "object";
  return in_object == object_frame ? core::Wrench(scale * w.wrench) : core::Wrench::Zero();
}

// One move of the fingers: runs until the travel at the commanded speeds has passed and every
// joint has stalled (true), or the close timeout after the travel has passed (false).
bool MoveFingers(HandSimulation& hs, const core::MoveGripperAction& move,
                 const TaskTrialParams& p) {
  HandCommand command;
  command.target = move.q;
  command.max_velocity = move.qdot;
  command.max_current = move.current;
  hs.hand().SetCommand(command);
  const double dt = hs.model()->opt.timestep;
  double still = 0;
  Eigen::Vector4d q_prev = hs.hand_state().q;
  // as the gripper effector: the time the travel takes at the commanded speeds, then the timeout
  const double travel =
      ((command.target - q_prev).cwiseAbs().array() / command.max_velocity.array()).maxCoeff();
  for (double t = 0; t < travel + p.close_timeout; t += dt) {
    hs.Step();
    const Eigen::Vector4d q = hs.hand_state().q;
    still = (q - q_prev).cwiseAbs().maxCoeff() / dt < p.stall_speed ? still + dt : 0;
    q_prev = q;
    if (t >= travel && still >= p.stall_time) return true;
  }
  return false;
}

}  // namespace

double LowestCornerZ(const core::ObjectSpec& o) {
  double z = INFINITY;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1 ? 0.5 : -0.5) * o.size.x(),
                                 (i & 2 ? 0.5 : -0.5) * o.size.y(),
                                 (i & 4 ? 0.5 : -0.5) * o.size.z());
    z = std::min(z, (o.X_WO * corner).z());
  }
  return z;
}

bool HoldTracker::Step(const core::Wrench& w_O, const core::Wrench& w_W) {
  const Eigen::Matrix3d R_WO = hs_.ObjectPose().linear();
  hs_.ApplyObjectWrench(R_WO * w_O.head<3>() + w_W.head<3>(), R_WO * w_O.tail<3>() + w_W.tail<3>());
  hs_.Step();
  const core::PoseError e = core::ComparePoses(X_EO0_, hs_.HandPose().inverse() * hs_.ObjectPose());
  now_m = e.position;
  now_deg = e.rotation * 180 / M_PI;
  drift_m = std::max(drift_m, now_m);
  drift_deg = std::max(drift_deg, now_deg);
  return core::WithinHold(now_m, now_deg);
}

bool CloseHand(HandSimulation& hs, const grasp::GraspRecord& g, const TaskTrialParams& p) {
  const core::FingerClosing closing = core::PlanFingerClosing(hs.hand_state().q, g.q_gr, p.closing);
  return MoveFingers(hs, closing.reach, p) && MoveFingers(hs, closing.squeeze, p);
}

std::string FingerWithoutContact(const HandSimulation& hs) {
  const std::vector<HandObjectContact> contacts = hs.Contacts();
  for (const char* finger : {"f1", "f2", "f3"}) {
    const std::string prefix = std::string("hand_") + finger + "_";
    const bool touches = std::any_of(contacts.begin(), contacts.end(), [&](const auto& c) {
      return c.hand_body.rfind(prefix, 0) == 0 && c.normal_force > 0;
    });
    if (!touches) return std::string("F") + finger[1];
  }
  return "";
}

std::string CarryThroughTask(HandSimulation& hs, HoldTracker& tracker, const TaskTrialSpec& spec,
                             const grasp::GraspRecord& g, const TaskTrialParams& p,
                             core::Pose& X_WE, bool (*keep_going)(const HoldTracker&, bool held)) {
  const double dt = hs.model()->opt.timestep;
  const core::Wrench none = core::Wrench::Zero();
  // the object turns about its centre, as the agent's carry moves it (MoveTaskAction::pivot_E)
  const Eigen::Vector3d pivot_E = g.X_OE.inverse().translation();
  for (std::size_t k = 0; k < spec.X_WO_task.size(); ++k) {
    const core::Pose X_next = spec.X_WO_task[k] * g.X_OE;
    const core::PoseError d = core::ComparePoses(X_WE, X_next);
    const double T = std::max({d.position / p.max_linear_speed, d.rotation / p.max_angular_speed,
                               core::kMinSegmentDuration});
    for (double t = dt; t <= T + 1e-12; t += dt) {
      hs.SetHandTarget(core::InterpolatePose(X_WE, X_next, t / T, pivot_E));
      if (!keep_going(tracker, tracker.Step(none, none)))
        return "slipped while moving to task pose " + std::to_string(k);
    }
    X_WE = X_next;
    for (std::size_t j = 0; j < spec.user_wrenches.size(); ++j) {
      const core::TaskWrenchSpec& w = spec.user_wrenches[j];
      for (double t = 0; t < core::kWrenchWindow; t += dt) {
        const double s = core::WrenchProfile(t);
        if (!keep_going(tracker, tracker.Step(UserWrenchAt(w, s, true), UserWrenchAt(w, s, false))))
          return "slipped under task wrench " + std::to_string(j) + " at task pose " +
                 std::to_string(k);
      }
    }
  }
  return "";
}

}  // namespace wg::sim
