#include "sim/task_trial.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/hold_criterion.h"
#include "core/interpolation.h"
#include "core/plan.h"
#include "core/task_wrench_schedule.h"
#include "sim/hand_simulation.h"
#include "sim/scene_composer.h"

namespace wg::sim {
namespace {

// The height of the object's lowest corner: where the table's top is.
double LowestPoint(const core::ObjectSpec& o) {
  double z = INFINITY;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1 ? 0.5 : -0.5) * o.size.x(),
                                 (i & 2 ? 0.5 : -0.5) * o.size.y(),
                                 (i & 4 ? 0.5 : -0.5) * o.size.z());
    z = std::min(z, (o.X_WO * corner).z());
  }
  return z;
}

// Follows the object in the hand against the reference taken after closing.
class Trial {
 public:
  Trial(HandSimulation& hs, TaskTrialResult& r) : hs_(hs), r_(r) {}
  void Reference() { X_EO0_ = hs_.HandPose().inverse() * hs_.ObjectPose(); }
  // One step with the object-frame wrench w_O (plus the world-frame wrench w_W) applied; false once
  // the object has left its place in the hand.
  bool Step(const core::Wrench& w_O, const core::Wrench& w_W) {
    const Eigen::Matrix3d R_WO = hs_.ObjectPose().linear();
    hs_.ApplyObjectWrench(R_WO * w_O.head<3>() + w_W.head<3>(),
                          R_WO * w_O.tail<3>() + w_W.tail<3>());
    hs_.Step();
    const core::PoseError e =
        core::ComparePoses(X_EO0_, hs_.HandPose().inverse() * hs_.ObjectPose());
    r_.drift_m = std::max(r_.drift_m, e.position);
    r_.drift_deg = std::max(r_.drift_deg, e.rotation * 180 / M_PI);
    return core::WithinHold(e.position, e.rotation * 180 / M_PI);
  }

 private:
  HandSimulation& hs_;
  TaskTrialResult& r_;
  core::Pose X_EO0_ = core::Pose::Identity();
};

bool Close(HandSimulation& hs, const grasp::GraspRecord& g, const TaskTrialParams& p) {
  HandCommand close;
  close.target(0) = g.q_gr(0);
  for (int f = 1; f < 4; ++f) close.target(f) = std::min(g.q_gr(f) + p.squeeze, kProximalMax);
  close.max_velocity << p.spread_velocity, p.close_velocity, p.close_velocity, p.close_velocity;
  close.max_current << p.spread_current, p.close_current, p.close_current, p.close_current;
  hs.hand().SetCommand(close);
  const double dt = hs.model()->opt.timestep;
  double still = 0;
  Eigen::Vector4d q_prev = hs.hand_state().q;
  for (double t = 0; t < p.close_timeout; t += dt) {
    hs.Step();
    const Eigen::Vector4d q = hs.hand_state().q;
    still = (q - q_prev).cwiseAbs().maxCoeff() / dt < p.stall_speed ? still + dt : 0;
    q_prev = q;
    if (still >= p.stall_time) return true;
  }
  return false;
}

// The first finger ("F1", "F2", "F3") with no contact on the object, or "".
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

core::Wrench UserWrenchAt(const core::TaskWrenchSpec& w, double scale, bool object_frame) {
  const bool in_object = w.frame == "object";
  return in_object == object_frame ? core::Wrench(scale * w.wrench) : core::Wrench::Zero();
}

}  // namespace

TaskTrialResult RunTaskTrial(const TaskTrialSpec& spec, const grasp::GraspRecord& g,
                             const TaskTrialParams& p, const HandControllerParams& hand) {
  const auto wall0 = std::chrono::steady_clock::now();
  TaskTrialResult r;
  HandSimulation hs(ComposeHandTaskScene(spec.object, LowestPoint(spec.object)),
                    "task trial of " + spec.object.name, hand);
  const double dt = hs.model()->opt.timestep;
  auto finish = [&](std::string reason) {
    r.reason = std::move(reason);
    r.passed = r.reason.empty();
    r.simulated_seconds = hs.time();
    r.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return r;
  };
  core::Pose X_WE = spec.object.X_WO * g.X_OE;
  hs.PlaceHand(X_WE, g.q_pre);
  const bool stalled = Close(hs, g, p);
  for (double t = 0; t < p.settle_time; t += dt) hs.Step();
  r.normal_force = hs.TotalContactForce();
  r.contacts = int(hs.Contacts().size());
  r.closed_vs_stored = core::ComparePoses(hs.ObjectPose().inverse() * hs.HandPose(), g.X_OE);
  r.closed = stalled && r.normal_force > 0.05;
  if (!r.closed)
    return finish(stalled ? "the fingers closed on nothing" : "the fingers did not stall");
  // as the agent's Grasp action demands: every finger touches the object (closing on an object
  // that stands free can push it out of one finger's reach)
  const std::string missing = FingerWithoutContact(hs);
  if (!missing.empty()) {
    r.closed = false;
    return finish("finger " + missing + " has no contact after closing");
  }

  Trial trial(hs, r);
  trial.Reference();
  const core::Wrench none = core::Wrench::Zero();
  for (std::size_t k = 0; k < spec.X_WO_task.size(); ++k) {
    const core::Pose X_next = spec.X_WO_task[k] * g.X_OE;
    const core::PoseError d = core::ComparePoses(X_WE, X_next);
    const double T = std::max({d.position / p.max_linear_speed, d.rotation / p.max_angular_speed,
                               core::kMinSegmentDuration});
    for (double t = dt; t <= T + 1e-12; t += dt) {
      hs.SetHandTarget(core::InterpolatePose(X_WE, X_next, t / T));
      if (!trial.Step(none, none))
        return finish("slipped while moving to task pose " + std::to_string(k));
    }
    X_WE = X_next;
    for (std::size_t j = 0; j < spec.user_wrenches.size(); ++j) {
      const core::TaskWrenchSpec& w = spec.user_wrenches[j];
      for (double t = 0; t < core::kWrenchWindow; t += dt) {
        const double s = core::WrenchProfile(t);
        if (!trial.Step(UserWrenchAt(w, s, true), UserWrenchAt(w, s, false)))
          return finish("slipped under task wrench " + std::to_string(j) + " at task pose " +
                        std::to_string(k));
      }
    }
  }
  r.held_task = true;
  // the margin: extra copies of the weakest wrench, rising (the drift reported is the task's)
  const double task_drift_m = r.drift_m, task_drift_deg = r.drift_deg;
  r.k_star = p.max_margin;
  for (double k = 1; k < p.max_margin; k += p.margin_rate * dt) {
    if (!trial.Step(core::Wrench((k - 1) * spec.weakest_O), none)) {
      r.k_star = k;
      break;
    }
  }
  r.drift_m = task_drift_m;
  r.drift_deg = task_drift_deg;
  if (r.k_star < p.safety_factor) {
    char text[160];
    std::snprintf(text, sizeof(text), "held the task but slipped at k = %.2f < safety factor %.2f",
                  r.k_star, p.safety_factor);
    return finish(text);
  }
  return finish("");
}

}  // namespace wg::sim
