#include "episode/episode.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "episode/episode_report.h"

namespace wg::episode {
namespace {

core::Scenario LiftUp() {
  return core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
}

// One run checked as structs and as its report (ctest runs each test in its own process, and a
// run takes tens of seconds).
TEST(RunEpisode, LiftUpSucceedsHeldWithATopGrasp) {
  EpisodeOptions options;
  options.grasp_db_dir = WG_SCENARIO_GRASPS;
  const EpisodeResult result = RunEpisode(LiftUp(), options);

  const EpisodeOutcome& o = result.outcome;
  EXPECT_TRUE(o.success) << o.failed_behaviour << ": " << o.reason;
  EXPECT_TRUE(o.finished);
  EXPECT_TRUE(o.failed_behaviour.empty());
  EXPECT_FALSE(o.failure_time.has_value());
  ASSERT_FALSE(result.history.empty());
  EXPECT_EQ(result.history.back().behaviour, agent::Behaviour::kGraspVerification);
  EXPECT_STREQ(result.history.back().StatusName(), "ok");

  // the physics verdict
  const PhysicsVerdict& p = result.physics;
  EXPECT_TRUE(p.grasped);
  EXPECT_TRUE(p.held);
  EXPECT_LT(p.drift_m, 0.01);
  EXPECT_LT(p.final_pose_error.position, 0.03);
  EXPECT_GT(p.lifted_m, 0.05);

  // the grasp the scenario expects: on the top face
  const agent::Memory& m = result.memory;
  ASSERT_GE(m.chosen, 0);
  ASSERT_LT(size_t(m.chosen), m.G.size());
  EXPECT_STREQ(grasp::FaceName(m.G[m.chosen].candidate.face), "+z");
  EXPECT_FALSE(m.G_best.empty());

  // the report says what the structs say
  const nlohmann::json r = EpisodeReportJson(result);
  EXPECT_EQ(r.at("outcome"), "success");
  EXPECT_EQ(r.at("physics").at("held"), p.held);
  EXPECT_EQ(r.at("chosen_grasp").at("face"), "+z");
  EXPECT_EQ(r.at("grasps").at("database"), result.grasp_database);
  EXPECT_EQ(r.at("behaviours").size(), result.history.size());
  EXPECT_FALSE(r.contains("video"));
}

TEST(RunEpisode, RejectsAScenarioWithoutATask) {
  core::Scenario s = LiftUp();
  s.task.reset();
  EXPECT_THROW(RunEpisode(s, {}), core::InputError);
}

TEST(RunEpisode, RejectsANegativeHold) {
  EpisodeOptions options;
  options.hold = -1;
  EXPECT_THROW(RunEpisode(LiftUp(), options), core::InputError);
}

}  // namespace
}  // namespace wg::episode
