// The task's user wrenches act on the carried object in the physics: the shipped push scenario
// lists its push at its pose with the schedule's window, and the force MuJoCo integrates
// (xfrc_applied of the object's body, at its centre of mass) is the stated one; a push the grasp
// can take leaves it held, one far beyond it pushes the object out of the hand (held: false).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "core/task_wrench_schedule.h"
#include "episode/episode.h"
#include "episode/episode_report.h"

namespace wg::episode {
namespace {

core::Scenario PushScenario(double push_y) {
  core::Scenario s = core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up_push.yaml");
  s.task->wrenches.at(1).wrench(1) = push_y;
  return s;
}

struct Sample {
  double t = 0;
  core::Wrench xfrc = core::Wrench::Zero();  // xfrc_applied of the object's body
  double com_offset = 0;                     // |xipos - xpos|: where MuJoCo applies it
};

// grasp_trials: B_plan's hand-only task trial (off: the agent takes the paper's choice unchecked,
// so that a push beyond the grasp reaches the physics)
EpisodeResult RunRecording(const core::Scenario& s, std::vector<Sample>* samples,
                           bool grasp_trials = true) {
  EpisodeOptions options;
  options.grasp_trials = grasp_trials;
  options.grasp_db_dir = WG_SCENARIO_GRASPS;
  options.on_step = [samples](const sim::Simulation& sim) {
    const int b = mj_name2id(sim.model(), mjOBJ_BODY, "box");
    Sample x;
    x.t = sim.time();
    for (int i = 0; i < 6; ++i) x.xfrc(i) = sim.data()->xfrc_applied[6 * b + i];
    x.com_offset = (Eigen::Map<const Eigen::Vector3d>(sim.data()->xipos + 3 * b) -
                    Eigen::Map<const Eigen::Vector3d>(sim.data()->xpos + 3 * b))
                       .norm();
    samples->push_back(x);
  };
  return RunEpisode(s, options);
}

const Sample& At(const std::vector<Sample>& samples, double t) {
  for (const Sample& s : samples)
    if (s.t >= t - 1e-9) return s;
  return samples.back();
}

const AppliedWrench& OnlyWrench(const EpisodeResult& r) {
  EXPECT_EQ(r.physics.wrenches_scheduled, 1);
  EXPECT_EQ(r.physics.wrenches.size(), 1u);
  return r.physics.wrenches.at(0);
}

TEST(TaskWrenches, ThePushActsAtItsPoseWithTheStatedForceAndIsJudged) {
  std::vector<Sample> samples;
  const EpisodeResult r = RunRecording(PushScenario(10), &samples);
  const AppliedWrench& a = OnlyWrench(r);
  EXPECT_EQ(a.window.pose, 0);
  EXPECT_EQ(a.window.wrench, 1);  // task.wrenches[1]; [0] is gravity
  EXPECT_EQ(a.frame, "world");
  EXPECT_TRUE(a.started && a.completed);
  EXPECT_NEAR(a.window.t_end - a.window.t_start, core::kWrenchWindow, 1e-9);
  EXPECT_NEAR(a.peak_force, 10, 1e-9);
  // after the grasp, and inside B_tkex (so inside the interval the verdict judges)
  ASSERT_TRUE(r.memory.alpha_time >= 0);
  EXPECT_GT(a.window.t_start, r.memory.alpha_time);
  const agent::BehaviourRecord* tkex = nullptr;
  for (const auto& b : r.history)
    if (b.behaviour == agent::Behaviour::kTaskExecution) tkex = &b;
  ASSERT_NE(tkex, nullptr);
  EXPECT_LT(a.window.t_end, tkex->t_end);
  // the window opens when the carry's setpoint reaches the task pose: the carry's first waypoint
  // ends there, and the dwell after it is as long as the window
  const int carry = core::CarryActionIndex(r.memory.P);
  ASSERT_GE(carry, 0);
  const auto& move = std::get<core::MoveTaskAction>(r.memory.P.actions[carry]);
  ASSERT_EQ(move.s_r.size(), 2u);
  EXPECT_NEAR(move.s_r[1].t, core::kWrenchWindow, 1e-9);

  // what MuJoCo integrates: nothing before, the ramp, the full push mid-window, nothing after
  const Sample& before = At(samples, a.window.t_start - 0.1);
  const Sample& ramp = At(samples, a.window.t_start + 0.25);
  const Sample& mid = At(samples, 0.5 * (a.window.t_start + a.window.t_end));
  const Sample& after = At(samples, a.window.t_end + 0.1);
  EXPECT_TRUE(before.xfrc.isZero());
  EXPECT_NEAR((ramp.xfrc.head<3>() - Eigen::Vector3d(0, 5, 0)).norm(), 0, 0.02);
  EXPECT_NEAR((mid.xfrc.head<3>() - Eigen::Vector3d(0, 10, 0)).norm(), 0, 1e-9);
  EXPECT_TRUE(mid.xfrc.tail<3>().isZero());
  EXPECT_TRUE(after.xfrc.isZero());
  // MuJoCo applies xfrc_applied at the body's centre of mass (xipos), here the body frame O
  EXPECT_LT(mid.com_offset, 1e-12);

  // the verdict is judged under the push: held only when the window's drift stayed within limits
  const PhysicsVerdict& p = r.physics;
  // the window's drift is against the pose just before it, the verdict's against the grasp: by the
  // triangle inequality the first is at most twice the second
  EXPECT_LE(a.drift_m, 2 * p.drift_m + 1e-12);
  if (a.drift_m >= 0.01 || a.drift_deg >= 10) {
    EXPECT_FALSE(p.held);
  }
  const nlohmann::json report = EpisodeReportJson(r);
  const nlohmann::json& w = report.at("physics").at("applied_wrenches").at(0);
  EXPECT_EQ(w.at("pose"), 0);
  EXPECT_EQ(w.at("wrench"), 1);
  EXPECT_EQ(w.at("frame"), "world");
  EXPECT_EQ(w.at("force"), nlohmann::json({0.0, 10.0, 0.0}));
  EXPECT_EQ(w.at("t_start"), a.window.t_start);
  EXPECT_EQ(w.at("t_end"), a.window.t_end);
  EXPECT_EQ(w.at("drift").at("m"), a.drift_m);
  EXPECT_EQ(w.at("peak_force"), a.peak_force);
  std::cout << "10 N push: held " << p.held << ", window drift " << a.drift_m * 1e3 << " mm / "
            << a.drift_deg << " deg\n";
}

TEST(TaskWrenches, APushTheGraspCanTakeLeavesItHeld) {
  std::vector<Sample> samples;
  const EpisodeResult r = RunRecording(PushScenario(3), &samples);
  const AppliedWrench& a = OnlyWrench(r);
  EXPECT_TRUE(a.completed);
  EXPECT_NEAR(a.peak_force, 3, 1e-9);
  EXPECT_LT(a.drift_m, 0.002);
  EXPECT_TRUE(r.physics.held);
  EXPECT_TRUE(r.outcome.success) << r.outcome.failed_behaviour << ": " << r.outcome.reason;
}

TEST(TaskWrenches, A150NewtonPushPushesTheObjectOutOfTheHand) {
  std::vector<Sample> samples;
  // with the trial on, the agent refuses every grasp (B_plan); without it the push is applied
  const EpisodeResult refused = RunRecording(PushScenario(150), &samples);
  EXPECT_EQ(refused.outcome.failed_behaviour, "B_plan") << refused.outcome.reason;
  EXPECT_FALSE(refused.physics.held);
  samples.clear();
  const EpisodeResult r = RunRecording(PushScenario(150), &samples, false);
  const AppliedWrench& a = OnlyWrench(r);
  EXPECT_TRUE(a.started);
  EXPECT_TRUE(a.completed);  // the push runs to its end even after the agent has failed
  EXPECT_GT(a.drift_m, 0.01);
  // but stops acting once the object has left the hand, within the window
  ASSERT_TRUE(a.t_released.has_value());
  EXPECT_GT(*a.t_released, a.window.t_start);
  EXPECT_LT(*a.t_released, a.window.t_end);
  EXPECT_EQ(EpisodeReportJson(r).at("physics").at("applied_wrenches").at(0).at("released_t"),
            *a.t_released);
  EXPECT_FALSE(r.physics.held);
  EXPECT_FALSE(r.outcome.success);
  std::cout << "150 N push: peak " << a.peak_force << " N, window drift " << a.drift_m * 1e3
            << " mm, " << r.outcome.failed_behaviour << ": " << r.outcome.reason << "\n";
}

}  // namespace
}  // namespace wg::episode
