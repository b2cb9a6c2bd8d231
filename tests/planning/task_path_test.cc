// The task-space check: its greedy walk, and the search it falls back on, on the bare LWR (no
// scene): a configuration-space "wall" that the walk runs into but an early elbow motion avoids,
// and a target out of reach. Expectations come from forward kinematics (robot::Chain, independent
// of the IK) and from the check itself.
#include "planning/task_path.h"

#include <gtest/gtest.h>

#include <cmath>

#include "robot/arm_model.h"

namespace wg::planning {
namespace {

class TaskPath : public testing::Test {
 protected:
  TaskPath() : ik_(arm_) { q_start_ << 0, 0.5, 0, -1.4, 0, 1.24, 0; }

  core::Pose Start() const { return arm_.HandPose(q_start_); }
  core::Pose Lifted(double dz) const {
    core::Pose X = Start();
    X.translation().z() += dz;
    return X;
  }
  // Collision-like: above 5.25 cm of lift (between samples 10 and 11), the elbow must have turned
  // away (|q3| >= 0.3 rad).
  ConfigurationCheck Wall() const {
    const double z0 = Start().translation().z();
    return [this, z0](const core::Vector7& q) {
      const bool high = arm_.HandPose(q).translation().z() > z0 + 0.0525;
      return high && std::abs(q(2)) < 0.3 ? std::string("wall") : std::string();
    };
  }

  robot::ArmModel arm_;
  LwrIk ik_;
  core::Vector7 q_start_;
};

TEST_F(TaskPath, TheWalkStopsAtTheWallAndTheSearchGoesAroundIt) {
  TaskPathOptions walk_only;
  walk_only.search_on_failure = false;
  const core::Pose X_target = Lifted(0.10);
  const TaskPathResult walked = CheckTaskPath(ik_, core::Pose::Identity(), arm_.velocity_limits(),
                                              q_start_, Start(), {X_target}, {}, Wall(), walk_only);
  ASSERT_FALSE(walked.status.ok);
  EXPECT_NE(walked.status.reason.find("segment 0, sample 11/20: wall"), std::string::npos)
      << walked.status.reason;
  EXPECT_FALSE(walked.searched);

  const TaskPathOptions options;
  const TaskPathResult r = CheckTaskPath(ik_, core::Pose::Identity(), arm_.velocity_limits(),
                                         q_start_, Start(), {X_target}, {}, Wall(), options);
  ASSERT_TRUE(r.status.ok) << r.status.reason;
  EXPECT_TRUE(r.searched);
  const TaskPathSamples samples = SampleTaskPath(Start(), {X_target}, {}, options);
  ASSERT_EQ(r.q.size(), samples.X_WE.size() + 1);
  EXPECT_EQ(r.q.front(), q_start_);
  EXPECT_EQ(r.q_end, r.q.back());
  for (std::size_t j = 1; j < r.q.size(); ++j) {
    EXPECT_LE((r.q[j] - r.q[j - 1]).cwiseAbs().maxCoeff(), options.max_joint_jump + 1e-12) << j;
    EXPECT_LE(JointSpeedRatio(r.q[j] - r.q[j - 1], samples.dt[j - 1], arm_.velocity_limits()),
              options.joint_velocity_fraction)
        << j;
    EXPECT_EQ(Wall()(r.q[j]), "") << j;
    const core::PoseError e = core::ComparePoses(arm_.HandPose(r.q[j]), samples.X_WE[j - 1]);
    EXPECT_LT(e.position, 1e-9) << j;
    EXPECT_LT(e.rotation, 1e-9) << j;
    for (int i = 0; i < 7; ++i) {
      EXPECT_GE(r.q[j](i), ik_.lower()(i) + options.limit_margin) << j;
      EXPECT_LE(r.q[j](i), ik_.upper()(i) - options.limit_margin) << j;
    }
  }
  EXPECT_GE(std::abs(r.q_end(2)), 0.3);  // it went around, not through
  ASSERT_EQ(r.s_r.size(), 1u);
  EXPECT_NEAR(r.s_r[0].t, 0.10 / options.max_linear_speed, 1e-12);
}

TEST_F(TaskPath, AWallWithNoWayAroundFailsNamingTheCollision) {
  const double z0 = Start().translation().z();
  const ConfigurationCheck closed = [&](const core::Vector7& q) {
    return arm_.HandPose(q).translation().z() > z0 + 0.0525 ? std::string("ceiling") : "";
  };
  const TaskPathResult r = CheckTaskPath(ik_, core::Pose::Identity(), arm_.velocity_limits(),
                                         q_start_, Start(), {Lifted(0.10)}, {}, closed);
  ASSERT_FALSE(r.status.ok);
  EXPECT_TRUE(r.searched);
  EXPECT_FALSE(r.no_solution_at_a_sample);
  EXPECT_NE(r.status.reason.find("segment 0, sample 11/20"), std::string::npos) << r.status.reason;
  EXPECT_NE(r.status.reason.find("ceiling"), std::string::npos) << r.status.reason;
}

TEST_F(TaskPath, APoseOutOfReachFailsForEveryStart) {
  const TaskPathResult r =
      CheckTaskPath(ik_, core::Pose::Identity(), arm_.velocity_limits(), q_start_, Start(),
                    {Lifted(1.0)}, {}, [](const core::Vector7&) { return std::string(); });
  ASSERT_FALSE(r.status.ok);
  EXPECT_TRUE(r.no_solution_at_a_sample);
  EXPECT_NE(r.status.reason.find("out of the arm's reach"), std::string::npos) << r.status.reason;
}

TEST_F(TaskPath, AFreePathIsTheWalkUnchanged) {
  const auto free = [](const core::Vector7&) { return std::string(); };
  const TaskPathResult r = CheckTaskPath(ik_, core::Pose::Identity(), arm_.velocity_limits(),
                                         q_start_, Start(), {Lifted(0.10)}, {}, free);
  ASSERT_TRUE(r.status.ok) << r.status.reason;
  EXPECT_FALSE(r.searched);
  // the walk keeps the free joint where it was
  for (const core::Vector7& q : r.q) EXPECT_NEAR(q(2), q_start_(2), 1e-12);
}

}  // namespace
}  // namespace wg::planning
