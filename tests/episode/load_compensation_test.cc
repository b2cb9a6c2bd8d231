// The load-data determination in physics: after the Grasp the agent estimates the carried
// object's mass from its joint torques (the scenario's mass never reaches the estimate: the truth
// below is read from the scenario only to compare), the controller carries it without sagging,
// and the camera's in-hand correction brings the object itself to the task's pose.
#include <gtest/gtest.h>

#include <string>

#include "core/hold_criterion.h"
#include "core/scenario.h"
#include "episode/episode.h"
#include "episode/episode_report.h"

namespace wg::episode {
namespace {

constexpr double kMassTolerance = 0.05;  // relative

core::Scenario Scene(const std::string& name) {
  return core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/" + name + ".yaml");
}

EpisodeResult RunScene(const core::Scenario& s) {
  EpisodeOptions options;
  options.grasp_db_dir = WG_SCENARIO_GRASPS;
  return RunEpisode(s, options);
}

void ExpectMassEstimated(const EpisodeResult& r, double mass) {
  ASSERT_TRUE(r.load.has_value());
  const agent::LoadIdentification& id = r.load->identification;
  ASSERT_TRUE(id.attempted) << id.reason;
  ASSERT_TRUE(id.estimate.ok) << id.estimate.reason;
  EXPECT_NEAR(id.estimate.mass, mass, kMassTolerance * mass);
  EXPECT_DOUBLE_EQ(r.load->true_mass, mass);
  const nlohmann::json j = EpisodeReportJson(r).at("load");
  EXPECT_DOUBLE_EQ(j.at("mass_kg").get<double>(), id.estimate.mass);
  EXPECT_DOUBLE_EQ(j.at("true").at("mass_kg").get<double>(), mass);
  // the estimate kept came from a load hanging free, after one pass or more
  EXPECT_TRUE(id.hanging_free);
  EXPECT_GE(id.passes, 1);
  EXPECT_EQ(j.at("passes").get<int>(), id.passes);
}

// A grasp that held (the physics verdict) looks, to the wrist after the carry, like the same load
// hanging free where it was: its centre of mass within the hold criterion's bound, and the pads,
// which touched, decided the verification.
void ExpectRecheckSeesTheHeldLoad(const EpisodeResult& r) {
  ASSERT_TRUE(r.physics.held);
  ASSERT_TRUE(r.load.has_value() && r.load->recheck.has_value());
  const agent::LoadRecheck& c = *r.load->recheck;
  EXPECT_TRUE(c.hanging_free) << c.estimate.force_residual << " N, " << c.estimate.moment_residual
                              << " Nm";
  EXPECT_LT(c.com_shift_m, core::kHeldMaxDrift);
  const nlohmann::json report = EpisodeReportJson(r);
  EXPECT_EQ(report.at("load").at("recheck").at("hanging_free").get<bool>(), c.hanging_free);
  EXPECT_EQ(report.at("verification").at("decided_by").get<std::string>(), "pads");
}

// Without the load the 0.5 kg box sagged 9 mm under the grasping stiffness of 500 N/m; with it
// the object ends at the goal's height. With a top grasp the fingers cover the side markers, so
// the camera cannot see it in the hand: the pose is right only if the box does not move in the hand
// while the fingers close. Closed at one speed it turned 4 degrees and ended 9.3 mm from the goal
// (the first fingers pushed the box alone, core/finger_closing.h); closed in two moves the hand
// holds it as the database stored the grasp.
TEST(LoadCompensation, LiftUpEstimatesTheMassAndEndsAtTheGoalPose) {
  const core::Scenario s = Scene("lift_up");
  const EpisodeResult r = RunScene(s);
  ASSERT_TRUE(r.outcome.success) << r.outcome.failed_behaviour << ": " << r.outcome.reason;
  ExpectMassEstimated(r, 0.5);
  const core::Pose goal = core::TaskObjectPoses(r.X_WO_initial.at("box"), *s.task).back();
  EXPECT_NEAR(r.physics.X_WO_final.translation().z(), goal.translation().z(), 0.002);
  ASSERT_TRUE(r.grasp_execution.has_value());
  EXPECT_LT(r.grasp_execution->X_OE_error.position, 0.002);
  EXPECT_LT(r.grasp_execution->X_OE_error.rotation * 180 / M_PI, 0.5);
  EXPECT_LT(r.physics.final_pose_error.position, 0.002);
  EXPECT_LT(r.physics.final_pose_error.rotation * 180 / M_PI, 0.5);
  ExpectRecheckSeesTheHeldLoad(r);
}

// A heavier box of the same size (0.9 kg; its grasp set is made on first use): the estimate
// follows the physics, not a constant.
TEST(LoadCompensation, LiftUpOfAHeavierBoxEstimatesItsMass) {
  core::Scenario s = Scene("lift_up");
  s.objects[0].mass = 0.9;
  const EpisodeResult r = RunScene(s);
  ASSERT_TRUE(r.physics.grasped) << r.outcome.failed_behaviour << ": " << r.outcome.reason;
  ExpectMassEstimated(r, 0.9);
}

// The side grasp of lift_rotate leaves markers in view: the object is located in the hand and
// the carry corrected, so the rotated box ends within 2 mm and 0.5 degrees of the task's pose
// (12 mm and 5.8 degrees without the load and the correction).
TEST(LoadCompensation, LiftRotateEndsWithinTwoMillimetresAndHalfADegree) {
  const EpisodeResult r = RunScene(Scene("lift_rotate"));
  ASSERT_TRUE(r.outcome.success) << r.outcome.failed_behaviour << ": " << r.outcome.reason;
  ExpectMassEstimated(r, 0.5);
  ASSERT_TRUE(r.load->in_hand.has_value());
  EXPECT_TRUE(r.load->in_hand->corrected) << r.load->in_hand->reason;
  EXPECT_LT(r.physics.final_pose_error.position, 0.002);
  EXPECT_LT(r.physics.final_pose_error.rotation * 180 / M_PI, 0.5);
  ExpectRecheckSeesTheHeldLoad(r);
}

}  // namespace
}  // namespace wg::episode
