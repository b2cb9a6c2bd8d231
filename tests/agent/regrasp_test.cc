// The regrasp's geometry (agent/regrasp.h), against poses worked out by hand.
#include "agent/regrasp.h"

#include <gtest/gtest.h>

#include <cmath>

namespace wg::agent {
namespace {

core::Pose Yawed(double yaw_deg, const Eigen::Vector3d& centre) {
  core::Pose X = core::Pose::Identity();
  X.linear() = Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = centre;
  return X;
}

TEST(Regrasp, TurnsSquareAFaceToTheWorldSmallestFirst) {
  const core::Pose X = Yawed(-38.8, {0.6, 0.03, 0.86});
  const std::vector<double> turns = PlacementTurns(X, 5);
  ASSERT_EQ(turns.size(), 4u);
  const double expected[] = {38.8, -51.2, 128.8, -141.2};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(turns[k], expected[k], 1e-9) << k;
  // every turn leaves the box's x axis along a world axis
  for (double t : turns) {
    const Eigen::Vector3d x = TurnedAboutZ(X, t).linear().col(0);
    EXPECT_NEAR(std::max(std::abs(x.x()), std::abs(x.y())), 1.0, 1e-9) << t;
  }
  // a box already square to the world is not turned by a few degrees
  const std::vector<double> square = PlacementTurns(Yawed(2, {0, 0, 0}), 5);
  ASSERT_EQ(square.size(), 3u);
  EXPECT_NEAR(square[0], 88, 1e-9);
  EXPECT_NEAR(square[1], -92, 1e-9);
  EXPECT_NEAR(square[2], 178, 1e-9);
}

TEST(Regrasp, TheFacesOfABoxLyingOnItsSideAreThoseOfItsHorizontalAxes) {
  // the box's z axis along world x, its y axis along world -y turned by 30 deg about z
  core::Pose X = core::Pose::Identity();
  X.linear() = Eigen::AngleAxisd(30 * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
               Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const std::vector<double> turns = PlacementTurns(X, 5);
  ASSERT_FALSE(turns.empty());
  EXPECT_NEAR(std::abs(turns[0]), 30, 1e-9);
}

TEST(Regrasp, ThePlacementLiftsTurnsAndSetsDownWhereTheBoxStood) {
  RegraspParams p;
  const core::Pose X0 = Yawed(-38.8, {0.6, 0.03, 0.86});
  const core::TaskSpec t = PlacementTask("box", 38.8, p);
  EXPECT_EQ(t.object, "box");
  ASSERT_EQ(t.wrenches.size(), 1u);
  EXPECT_TRUE(t.wrenches[0].gravity);
  const std::vector<core::Pose> poses = core::TaskObjectPoses(X0, t);
  ASSERT_EQ(poses.size(), 3u);
  EXPECT_NEAR((poses[0].translation() - X0.translation()).norm(), p.lift, 1e-12);
  EXPECT_LT(core::ComparePoses(poses[0], X0).rotation, 1e-12);
  EXPECT_NEAR(poses[1].translation().z() - X0.translation().z(), p.lift, 1e-12);
  EXPECT_LT(core::ComparePoses(poses[2], TurnedAboutZ(X0, 38.8)).rotation, 1e-12);
  EXPECT_NEAR(poses[2].translation().z() - X0.translation().z(), p.set_down, 1e-12);
  EXPECT_NEAR((poses[2].translation() - X0.translation()).head<2>().norm(), 0, 1e-12);
}

TEST(Regrasp, TheTaskFromThePlacedPoseEndsAtTheSameGoal) {
  // lift 5 cm, then the same turned -73 deg about world y (a rotate-y variant)
  core::TaskSpec task;
  task.object = "box";
  task.poses = {{Eigen::Vector3d(0, 0, 0.05), Eigen::Vector3d::UnitX(), 0, 0},
                {Eigen::Vector3d(0, 0, 0.05), Eigen::Vector3d::UnitY(), -73, 2.5}};
  const core::Pose X0 = Yawed(-38.8, {0.6074, 0.0363, 0.8633});
  // as placed: turned, and 1 mm and 0.5 deg off where the placement aimed
  core::Pose X_now = TurnedAboutZ(X0, 39.3);
  X_now.translation() += Eigen::Vector3d(0.001, -0.0005, 0.0002);
  const core::TaskSpec moved = TaskFromPlacedPose(task, X0, X_now);
  const std::vector<core::Pose> want = core::TaskObjectPoses(X0, task);
  const std::vector<core::Pose> got = core::TaskObjectPoses(X_now, moved);
  ASSERT_EQ(got.size(), 2u);
  // the goal is the goal, in position and orientation
  EXPECT_LT(core::ComparePoses(got[1], want[1]).position, 1e-12);
  EXPECT_LT(core::ComparePoses(got[1], want[1]).rotation, 1e-12);
  // the lift keeps its place in the world and the box's orientation as it stands now
  EXPECT_LT((got[0].translation() - want[0].translation()).norm(), 1e-12);
  EXPECT_LT(core::ComparePoses(got[0], X_now).rotation, 1e-12);
  EXPECT_EQ(moved.poses[1].duration, 2.5);
  // from where the task was stated, it is the task
  const std::vector<core::Pose> same = core::TaskObjectPoses(X0, TaskFromPlacedPose(task, X0, X0));
  for (size_t k = 0; k < same.size(); ++k) {
    EXPECT_LT(core::ComparePoses(same[k], want[k]).position, 1e-12);
    EXPECT_LT(core::ComparePoses(same[k], want[k]).rotation, 1e-12);
  }
}

}  // namespace
}  // namespace wg::agent
