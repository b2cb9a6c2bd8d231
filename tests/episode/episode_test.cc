#include "episode/episode.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/error.h"
#include "episode/episode_report.h"

namespace wg::episode {
namespace {

core::Scenario LiftUp() {
  return core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
}

// One run of the lift-up scenario shared by the tests (a run takes tens of seconds).
class LiftUpEpisode : public testing::Test {
 protected:
  static void SetUpTestSuite() {
    EpisodeOptions options;
    options.grasp_db_dir = WG_SCENARIO_GRASPS;
    result_ = std::make_unique<EpisodeResult>(RunEpisode(LiftUp(), options));
  }
  static void TearDownTestSuite() { result_.reset(); }
  static std::unique_ptr<EpisodeResult> result_;
};
std::unique_ptr<EpisodeResult> LiftUpEpisode::result_;

TEST_F(LiftUpEpisode, Succeeds) {
  const EpisodeOutcome& o = result_->outcome;
  EXPECT_TRUE(o.success) << o.failed_behaviour << ": " << o.reason;
  EXPECT_TRUE(o.finished);
  EXPECT_TRUE(o.failed_behaviour.empty());
  EXPECT_FALSE(o.failure_time.has_value());
  ASSERT_FALSE(result_->history.empty());
  EXPECT_EQ(result_->history.back().behaviour, agent::Behaviour::kSuccess);
}

TEST_F(LiftUpEpisode, TheObjectIsHeldAndLifted) {
  const PhysicsVerdict& p = result_->physics;
  EXPECT_TRUE(p.grasped);
  EXPECT_TRUE(p.held);
  EXPECT_LT(p.drift_m, 0.01);
  EXPECT_LT(p.final_pose_error.position, 0.03);
  EXPECT_GT(p.lifted_m, 0.05);
}

TEST_F(LiftUpEpisode, TheChosenGraspIsOnTheTopFace) {
  const agent::Memory& m = result_->memory;
  ASSERT_GE(m.chosen, 0);
  ASSERT_LT(size_t(m.chosen), m.G.size());
  EXPECT_STREQ(grasp::FaceName(m.G[m.chosen].candidate.face), "+z");
  EXPECT_FALSE(m.G_best.empty());
}

TEST_F(LiftUpEpisode, TheReportSaysWhatTheStructsSay) {
  const nlohmann::json r = EpisodeReportJson(*result_);
  EXPECT_EQ(r.at("outcome"), "success");
  EXPECT_EQ(r.at("physics").at("held"), result_->physics.held);
  EXPECT_EQ(r.at("chosen_grasp").at("face"), "+z");
  EXPECT_EQ(r.at("grasps").at("database"), result_->grasp_database);
  EXPECT_EQ(r.at("behaviours").size(), result_->history.size());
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
