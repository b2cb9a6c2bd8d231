#include "sim/task_trial.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/hold_criterion.h"
#include "sim/hand_simulation.h"
#include "sim/scene_composer.h"
#include "sim/trial_steps.h"

namespace wg::sim {
namespace {

bool WithinRunHold(const HoldTracker&, bool held) { return held; }

}  // namespace

TaskTrialResult RunTaskTrial(const TaskTrialSpec& spec, const grasp::GraspRecord& g,
                             const TaskTrialParams& p, const HandControllerParams& hand) {
  const auto wall0 = std::chrono::steady_clock::now();
  TaskTrialResult r;
  HandSimulation hs(ComposeHandTaskScene(spec.object, LowestCornerZ(spec.object)),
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
  const bool stalled = CloseHand(hs, g, p);
  for (double t = 0; t < p.settle_time; t += dt) hs.Step();
  r.normal_force = hs.TotalContactForce();
  r.contacts = int(hs.Contacts().size());
  r.pressure_closed = hs.tactile().pressure;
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

  HoldTracker tracker(hs);
  tracker.Reference();
  const std::string slipped = CarryThroughTask(hs, tracker, spec, g, p, X_WE, WithinRunHold);
  r.drift_m = tracker.drift_m;
  r.drift_deg = tracker.drift_deg;
  if (!slipped.empty()) return finish(slipped);
  r.held_task = true;
  const double max_m = core::kHeldMaxDrift / p.safety_factor;
  const double max_deg = core::kHeldMaxDriftDeg / p.safety_factor;
  if (!(r.drift_m < max_m && r.drift_deg < max_deg)) {
    char text[200];
    std::snprintf(text, sizeof(text),
                  "held the task but drifted %.1f mm / %.1f deg in the hand, beyond the hold "
                  "bounds over the safety factor %.2f (%.1f mm / %.1f deg)",
                  1e3 * r.drift_m, r.drift_deg, p.safety_factor, 1e3 * max_m, max_deg);
    return finish(text);
  }
  // the margin: extra copies of the weakest wrench, rising to the safety factor, no further: the
  // verdict needs no more, and the 2.5 s of physics beyond it were a third of the trial (the
  // benchmark's trial measures k* to its cap). The drift reported is the task's.
  r.k_star = p.safety_factor;
  for (double k = 1; k < p.safety_factor; k += p.margin_rate * dt) {
    if (!tracker.Step(core::Wrench((k - 1) * spec.weakest_O), core::Wrench::Zero())) {
      r.k_star = k;
      break;
    }
  }
  if (r.k_star < p.safety_factor) {
    char text[160];
    std::snprintf(text, sizeof(text), "held the task but slipped at k = %.2f < safety factor %.2f",
                  r.k_star, p.safety_factor);
    return finish(text);
  }
  return finish("");
}

}  // namespace wg::sim
