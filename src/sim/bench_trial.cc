#include "sim/bench_trial.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>

#include "core/hold_criterion.h"
#include "sim/hand_simulation.h"
#include "sim/scene_composer.h"
#include "sim/trial_steps.h"

namespace wg::sim {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void Hold(HandSimulation& hs, double seconds) {
  const double dt = hs.model()->opt.timestep;
  for (double t = 0; t < seconds; t += dt) hs.Step();
}

// A force at the object's centre of mass, world axes, as a wrench.
core::Wrench WorldForce(const Eigen::Vector3d& f) {
  return (core::Wrench() << f, 0, 0, 0).finished();
}

// Steps 1-2 of the protocol: closing with the object held, then the release. `weight_cancel`
// adds -m g (shake test) from the start. Returns whether the grasp is made and stable.
bool CloseHeldAndRelease(HandSimulation& hs, const grasp::GraspRecord& g, const core::Pose& X_WO,
                         const BenchTrialParams& p, bool cancel_weight, ClosedGrasp& c) {
  hs.PlaceHand(X_WO * g.X_OE, g.q_pre);
  hs.HoldObject(true);
  const Eigen::Vector3d lift =
      cancel_weight ? Eigen::Vector3d(-hs.ObjectWeight()) : Eigen::Vector3d::Zero();
  hs.ApplyObjectWrench(lift, Eigen::Vector3d::Zero());
  c.stalled = CloseHand(hs, g, p.task);
  Hold(hs, p.hold_settle);
  c.contacts = int(hs.Contacts().size());
  c.normal_force = hs.TotalContactForce();
  c.finger_missing = FingerWithoutContact(hs);
  hs.HoldObject(false);
  HoldTracker tracker(hs);
  tracker.Reference();
  const double dt = hs.model()->opt.timestep;
  for (double t = 0; t < p.release_time; t += dt)
    tracker.Step(core::Wrench::Zero(), WorldForce(lift));
  c.release_drift_m = tracker.drift_m;
  c.release_drift_deg = tracker.drift_deg;
  c.unstable = c.release_drift_m > p.unstable_m || c.release_drift_deg > p.unstable_deg;
  return c.stalled && c.normal_force > 0 && !c.unstable;
}

std::string WhyNotMade(const ClosedGrasp& c) {
  if (!c.stalled) return "the fingers did not stall";
  if (c.normal_force <= 0) return "the fingers closed on nothing";
  return "unstable: moved in the hand after release";
}

bool WithinDex(const HoldTracker& t, bool) { return core::WithinDexHold(t.now_m, t.now_deg); }

// Step 4: k* over the margin wrenches, gravity cancelled.
void MeasureMargin(HandSimulation& hs, HoldTracker& tracker, const BenchTrialSpec& spec,
                   const BenchTrialParams& p, BenchTrialResult& r) {
  const double dt = hs.model()->opt.timestep;
  const Eigen::Vector3d weight = hs.ObjectWeight();
  for (double t = dt; t <= p.unload_time; t += dt)
    tracker.Step(core::Wrench::Zero(), WorldForce(-t / p.unload_time * weight));
  r.k_star = p.max_margin;
  for (const core::Wrench& w : spec.margin_wrenches_O) {
    double k = 0;
    bool slipped = false;
    for (; k < r.k_star; k += p.margin_rate * dt) {
      if (!tracker.Step(k * w, WorldForce(-weight))) {
        slipped = true;
        break;
      }
    }
    r.k_per_wrench.push_back(slipped ? k : r.k_star);
    if (slipped) {
      r.k_star = k;
      if (k == 0) return;
      break;  // the object left its place: later wrenches would test another grasp
    }
    for (double t = dt; t <= p.unload_time; t += dt)
      tracker.Step((1 - t / p.unload_time) * k * w, WorldForce(-weight));
  }
}

// The task scene of an object, compiled once per thread and copied for each trial: the trials of
// one case share their scene, and compiling it costs more than a short trial. A copy is a model
// identical to a fresh compile (mj_copyModel), so results do not change.
HandSimulation TaskScene(const core::ObjectSpec& object, double table_top_z,
                         const std::string& what) {
  thread_local std::map<std::string, std::unique_ptr<HandSimulation>> compiled;
  ComposedScene scene = ComposeHandTaskScene(object, table_top_z);
  auto it = compiled.find(scene.xml);
  if (it == compiled.end()) {
    if (compiled.size() >= 8) compiled.clear();  // a handful of cases per thread at a time
    const std::string key = scene.xml;
    it = compiled
             .emplace(key, std::make_unique<HandSimulation>(std::move(scene), what,
                                                            HandControllerParams{}))
             .first;
  }
  return HandSimulation(*it->second);
}

}  // namespace

BenchTrialResult RunBenchTrial(const BenchTrialSpec& spec, const grasp::GraspRecord& g,
                               const BenchTrialParams& p,
                               const std::function<void(HandSimulation&)>& observe) {
  const Clock::time_point wall0 = Clock::now();
  BenchTrialResult r;
  const core::ObjectSpec& object = spec.task.object;
  HandSimulation hs = TaskScene(object, LowestCornerZ(object), "benchmark trial of " + object.name);
  hs.SetObserver(observe);
  auto finish = [&](std::string reason) {
    r.reason = std::move(reason);
    r.simulated_seconds = hs.time();
    r.wall_seconds = SecondsSince(wall0);
    return r;
  };
  if (!CloseHeldAndRelease(hs, g, object.X_WO, p, false, r.closed))
    return finish(WhyNotMade(r.closed));
  HoldTracker tracker(hs);
  tracker.Reference();
  core::Pose X_WE = hs.HandPose();
  const std::string lost = CarryThroughTask(hs, tracker, spec.task, g, p.task, X_WE, WithinDex);
  r.drift_m = tracker.drift_m;
  r.drift_deg = tracker.drift_deg;
  r.held_dex = lost.empty();
  r.held_run = r.held_dex && core::WithinHold(r.drift_m, r.drift_deg);
  if (!r.held_run)
    return finish(lost.empty() ? "beyond the run's hold criterion during the task" : lost);
  MeasureMargin(hs, tracker, spec, p, r);
  return finish("");
}

ShakeResult RunShakeTest(const core::ObjectSpec& object, const grasp::GraspRecord& g,
                         const BenchTrialParams& p) {
  const Clock::time_point wall0 = Clock::now();
  ShakeResult r;
  // the table far below: the object hangs in the hand
  HandSimulation hs =
      TaskScene(object, LowestCornerZ(object) - 1.0, "shake test of " + object.name);
  auto finish = [&] {
    r.simulated_seconds = hs.time();
    r.wall_seconds = SecondsSince(wall0);
    return r;
  };
  if (!CloseHeldAndRelease(hs, g, object.X_WO, p, true, r.closed)) {
    r.lost_along = r.closed.unstable ? "release" : "closing";
    return finish();
  }
  HoldTracker tracker(hs);
  tracker.Reference();
  const Eigen::Vector3d weight = hs.ObjectWeight();
  const double f = p.shake_factor * weight.norm();
  const double dt = hs.model()->opt.timestep;
  static const char* kNames[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  bool run_ok = true;
  for (int d = 0; d < 6 && r.lost_along.empty(); ++d) {
    core::Wrench w_O = core::Wrench::Zero();
    w_O(d / 2) = d % 2 == 0 ? f : -f;
    for (double t = 0; t < p.shake_time; t += dt) {
      run_ok = tracker.Step(w_O, WorldForce(-weight)) && run_ok;
      if (!core::WithinDexHold(tracker.now_m, tracker.now_deg)) {
        r.lost_along = kNames[d];
        break;
      }
    }
  }
  r.drift_m = tracker.drift_m;
  r.drift_deg = tracker.drift_deg;
  r.held_dex = r.lost_along.empty();
  r.held_run = r.held_dex && run_ok;
  return finish();
}

std::vector<bool> GraspsClearOfTable(const core::ObjectSpec& object,
                                     const std::vector<grasp::GraspRecord>& grasps) {
  HandSimulation hs = TaskScene(object, LowestCornerZ(object), "table check of " + object.name);
  std::vector<bool> clear;
  clear.reserve(grasps.size());
  for (const grasp::GraspRecord& g : grasps) {
    const core::Pose X_WE = object.X_WO * g.X_OE;
    hs.PlaceHand(X_WE, g.q_pre);
    bool ok = !hs.HandTouchesTable();
    if (ok) {
      hs.PlaceHand(X_WE, g.q_gr);
      ok = !hs.HandTouchesTable();
    }
    clear.push_back(ok);
  }
  return clear;
}

}  // namespace wg::sim
