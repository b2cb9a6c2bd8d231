// BiRRT in the workcell: a statistical success test on seeded random queries with every path
// re-checked at a 4x finer resolution, determinism, a goal inside the table, and the timing's
// velocity bound.
#include "planning/joint_planner.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/scenario.h"
#include "planning/collision_world.h"

namespace wg::planning {
namespace {

const std::string kScenario = std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml";

class Planner : public ::testing::Test {
 protected:
  Planner()
      : arm_([] {
          robot::ArmModelConfig c;
          c.hand_required = true;
          return robot::ArmModel(c);
        }()),
        world_(CollisionWorld::FromScenario(arm_, core::LoadScenario(kScenario))),
        valid_([this](const core::Vector7& q) { return world_.IsFree(q, hand_); }),
        planner_(arm_.lower(), arm_.upper(), valid_, {},
                 [this](const core::Vector7& q) { return world_.Check(q, hand_).Describe(); }) {}

  core::Vector7 RandomFree(std::mt19937& rng) const {
    for (;;) {
      core::Vector7 q;
      for (int j = 0; j < 7; ++j)
        q(j) = std::uniform_real_distribution<double>(arm_.lower()(j), arm_.upper()(j))(rng);
      if (valid_(q)) return q;
    }
  }

  robot::ArmModel arm_;
  CollisionWorld world_;
  HandConfig hand_ = (HandConfig() << 0, 0.3, 0.3, 0.3).finished();
  JointPlanner::ValidityFn valid_;
  JointPlanner planner_;
};

TEST_F(Planner, HundredSeededQueriesSucceedAndStayCollisionFreeAtFinerResolution) {
  std::mt19937 rng(2024);
  int ok = 0, invalid = 0;
  const double fine = planner_.options().resolution / 4;
  for (int i = 0; i < 100; ++i) {
    const core::Vector7 start = RandomFree(rng), goal = RandomFree(rng);
    const JointPath p = planner_.Plan(start, goal, 100 + i);
    if (!p.status.ok) continue;
    ++ok;
    ASSERT_GE(p.waypoints.size(), 2u);
    EXPECT_TRUE(p.waypoints.front().isApprox(start));
    EXPECT_TRUE(p.waypoints.back().isApprox(goal));
    if (!planner_.CheckPath(p.waypoints, fine)) ++invalid;
  }
  EXPECT_GE(ok, 97);
  EXPECT_EQ(invalid, 0);
  RecordProperty("successes", ok);
  std::printf("%d of 100 queries solved, %d invalid at 4x finer resolution\n", ok, invalid);
}

TEST_F(Planner, SameSeedSamePath) {
  std::mt19937 rng(5);
  const core::Vector7 start = RandomFree(rng), goal = RandomFree(rng);
  const JointPath a = planner_.Plan(start, goal, 42);
  const JointPath b = planner_.Plan(start, goal, 42);
  ASSERT_TRUE(a.status.ok) << a.status.reason;
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  for (std::size_t i = 0; i < a.waypoints.size(); ++i)
    EXPECT_EQ(a.waypoints[i], b.waypoints[i]) << "waypoint " << i;
}

TEST_F(Planner, GoalInsideTheTableIsRejectedWithAReason) {
  const core::Scenario s = core::LoadScenario(kScenario);
  core::Vector7 goal = core::Vector7::Zero();
  goal(1) = 2.0;  // the forearm through the table top
  const JointPath p = planner_.Plan(s.robot.q0, goal, 1);
  EXPECT_FALSE(p.status.ok);
  EXPECT_NE(p.status.reason.find("goal configuration in collision"), std::string::npos)
      << p.status.reason;
  EXPECT_NE(p.status.reason.find("table_top"), std::string::npos) << p.status.reason;
  core::Vector7 beyond = s.robot.q0;
  beyond(0) = 3.1;
  const JointPath l = planner_.Plan(s.robot.q0, beyond, 1);
  EXPECT_NE(l.status.reason.find("outside the joint limits"), std::string::npos);
}

TEST_F(Planner, TimingRespectsHalfTheVelocityLimits) {
  std::mt19937 rng(11);
  const core::Vector7 v_max = arm_.velocity_limits();
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<core::Vector7> w;
    for (int k = 0; k < 2 + trial % 5; ++k) {
      core::Vector7 q;
      for (int j = 0; j < 7; ++j)
        q(j) = std::uniform_real_distribution<double>(arm_.lower()(j), arm_.upper()(j))(rng);
      w.push_back(q);
    }
    const std::vector<core::JointWaypoint> s = TimeJointPath(w, v_max);
    ASSERT_EQ(s.size(), w.size() - 1);
    EXPECT_TRUE(s.back().qdot.isZero());
    for (std::size_t i = 0; i < s.size(); ++i) {
      EXPECT_TRUE(s[i].q.isApprox(w[i + 1]));
      EXPECT_GT(s[i].t, 0);
    }
    EXPECT_LE(PeakVelocityRatio(w.front(), s, v_max), 0.5 + 1e-9);
    // and the bound is not wasteful: the slowest joint of some segment gets near it
    EXPECT_GE(PeakVelocityRatio(w.front(), s, v_max), 0.3);
  }
}

TEST_F(Planner, TimedPathIsCollisionFreeAsTheEffectorPlaysIt) {
  std::mt19937 rng(3);
  int checked = 0;
  for (int i = 0; i < 5; ++i) {
    const core::Vector7 start = RandomFree(rng), goal = RandomFree(rng);
    const JointPath p = planner_.Plan(start, goal, 7 + i);
    if (!p.status.ok) continue;
    const TimedJointPath t =
        TimeAndCheck(p.waypoints, arm_.velocity_limits(), valid_, planner_.options().resolution);
    ASSERT_TRUE(t.status.ok) << t.status.reason;
    bool all_valid = SampleJointTrajectory(start, t.segments, planner_.options().resolution / 4,
                                           [&](int, const core::Vector7& q) { return valid_(q); });
    EXPECT_TRUE(all_valid) << "query " << i << ", straightened " << t.straightened;
    ++checked;
  }
  EXPECT_GE(checked, 4);
}

}  // namespace
}  // namespace wg::planning
