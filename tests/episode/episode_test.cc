#include "episode/episode.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/workcell_edits.h"
#include "core/error.h"
#include "core/task_wrench_schedule.h"
#include "episode/episode_report.h"
#include "episode/run_services.h"
#include "sim/simulation_error.h"

namespace wg::episode {
namespace {

core::Scenario LiftUp() {
  return core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
}

// The run's prefetch of the grasp set gives Load the set it reads itself, grasp for grasp.
TEST(DatabaseGraspSource, APrefetchedSetIsTheSetLoadReads) {
  const core::ObjectSpec box = *LiftUp().FindObject("box");
  DatabaseGraspSource plain(WG_SCENARIO_GRASPS, sim::GeneratorParams{}, 1, nullptr);
  const agent::GraspSet read = plain.Load(box, [](int, int) {});
  DatabaseGraspSource early(WG_SCENARIO_GRASPS, sim::GeneratorParams{}, 1, nullptr);
  early.Prefetch(box);
  const agent::GraspSet prefetched = early.Load(box, [](int, int) {});
  ASSERT_TRUE(read.status.ok) << read.status.reason;
  ASSERT_TRUE(prefetched.status.ok) << prefetched.status.reason;
  EXPECT_FALSE(prefetched.generated);
  ASSERT_EQ(prefetched.grasps.size(), read.grasps.size());
  for (size_t i = 0; i < read.grasps.size(); ++i) {
    EXPECT_EQ(prefetched.grasps[i].id, read.grasps[i].id);
    EXPECT_TRUE(prefetched.grasps[i].X_OE.isApprox(read.grasps[i].X_OE, 0));
    EXPECT_EQ(prefetched.grasps[i].gws.normals, read.grasps[i].gws.normals);
  }
  // a second Load reads again (the prefetch is used once)
  EXPECT_EQ(early.Load(box, [](int, int) {}).grasps.size(), read.grasps.size());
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
  // each behaviour's real wall time holds its own computation and, for B_tkex, the physics of
  // the 8 simulated seconds it spans, so it is larger than its computation alone
  ASSERT_EQ(result.timings.behaviour_wall_seconds.size(), result.history.size());
  for (size_t i = 0; i < result.history.size(); ++i)
    EXPECT_GE(result.timings.behaviour_wall_seconds[i], result.history[i].wall_seconds) << i;
  const size_t tkex = result.history.size() - 2;
  ASSERT_EQ(result.history[tkex].behaviour, agent::Behaviour::kTaskExecution);
  EXPECT_GT(result.timings.behaviour_wall_seconds[tkex], 2 * result.history[tkex].wall_seconds);

  // the physics verdict
  const PhysicsVerdict& p = result.physics;
  EXPECT_TRUE(p.grasped);
  EXPECT_TRUE(p.held);
  EXPECT_LT(p.drift_m, 0.01);
  EXPECT_LT(p.final_pose_error.position, 0.03);
  EXPECT_GT(p.lifted_m, 0.05);
  // gravity only: no wrench applied by the episode, and a carry without dwells (one waypoint per
  // task pose, as before wrenches were applied)
  EXPECT_EQ(p.wrenches_scheduled, 0);
  EXPECT_TRUE(p.wrenches.empty());
  const int carry = core::CarryActionIndex(result.memory.P);
  ASSERT_GE(carry, 0);
  EXPECT_EQ(std::get<core::MoveTaskAction>(result.memory.P.actions[carry]).s_r.size(),
            result.scenario.task->poses.size());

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
  EXPECT_TRUE(r.at("physics").at("applied_wrenches").empty());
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

// The physics diverging after planning (a hidden stiff spring in the workcell, integrated
// explicitly) ends the episode with SimulationError, and the video it was recording is removed
// unfinished.
TEST(RunEpisode, ADivergingRunThrowsAndLeavesNoVideo) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("wg_episode_test_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  core::Scenario s = LiftUp();
  const std::string xml = testing::WithUnstableSpring(testing::ReadText(s.workcell));
  s.workcell = (dir / "workcell.xml").string();
  std::ofstream(s.workcell) << xml;
  EpisodeOptions options;
  options.grasp_db_dir = WG_SCENARIO_GRASPS;
  options.video = (dir / "out" / "run.mp4").string();
  EXPECT_THROW(RunEpisode(s, options), sim::SimulationError);
  EXPECT_FALSE(fs::exists(dir / "out"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), {}), 1);  // the workcell alone
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wg::episode
