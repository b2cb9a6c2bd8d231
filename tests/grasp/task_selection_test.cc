// Task wrench sets and task-oriented selection.
#include <gtest/gtest.h>

#include <stdexcept>

#include "grasp/quality.h"
#include "grasp/selection.h"
#include "grasp/task_wrenches.h"
#include "tests/grasp/grasp_fixtures.h"

namespace wg::grasp {
namespace {
using testing::W6;

core::Pose RotX(double deg) {
  core::Pose X = core::Pose::Identity();
  X.linear() = Eigen::AngleAxisd(deg * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X.translation() << 0.6, 0, 0.9;  // translation must not matter: torques are about the com
  return X;
}

TEST(TaskWrenches, GravityIsRotatedIntoTheObjectFrame) {
  // R_WO = Rx(90): R_WO^T (0, 0, -m g) = (0, -m g, 0), no torque about the com
  const WrenchMatrix W = GravityWrenches(0.5, {0, 0, -9.81}, {RotX(0), RotX(90)});
  ASSERT_EQ(W.cols(), 2);
  EXPECT_NEAR((W.col(0) - W6(0, 0, -4.905, 0, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((W.col(1) - W6(0, -4.905, 0, 0, 0, 0)).norm(), 0, 1e-12);
}

TEST(TaskWrenches, WorldWrenchesAtEveryPoseObjectWrenchesOnce) {
  TaskWrenchSpec spec;
  spec.mass = 1.0;
  spec.poses_WO = {RotX(0), RotX(90), RotX(180)};
  spec.user.push_back({W6(0, 0, 0, 0, 0, 2), WrenchFrame::kWorld});
  spec.user.push_back({W6(1, 0, 0, 0, 0, 0), WrenchFrame::kObject});
  const WrenchMatrix W = TaskWrenchSet(spec);
  ASSERT_EQ(W.cols(), 3 + 3 + 1);
  EXPECT_NEAR((W.col(2) - W6(0, 0, 9.81, 0, 0, 0)).norm(), 0, 1e-12);  // upside down
  // world torque about z seen in O rotated by 90 deg about x: R^T z = (0, 1, 0)... times 2
  EXPECT_NEAR((W.col(4) - W6(0, 0, 0, 0, 2, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((W.col(6) - W6(1, 0, 0, 0, 0, 0)).norm(), 0, 1e-12);
  // without poses: no gravity, world wrenches taken as given
  TaskWrenchSpec bare;
  bare.mass = 1.0;
  bare.user.push_back({W6(0, 1, 0, 0, 0, 0), WrenchFrame::kWorld});
  EXPECT_EQ(TaskWrenchSet(bare).cols(), 1);
}

TEST(TaskWrenches, TiltingTheObjectChangesWhichGraspHolds) {
  // the tripod under the object holds it upright (WQ > 0) but not upside down (WQ = 0)
  ContactSet tripod;
  tripod.params.mu = 0.5;
  for (int k = 0; k < 3; ++k) {
    const double th = 2 * M_PI * k / 3;
    tripod.contacts.push_back(
        Contact{{0.05 * std::cos(th), 0.05 * std::sin(th), -0.03}, {0, 0, 1}, {}, {}});
  }
  const WrenchSpace gws = BuildWrenchSpace(tripod);
  const WrenchMatrix upright = GravityWrenches(0.5, {0, 0, -9.81}, {RotX(0)});
  const WrenchMatrix flipped = GravityWrenches(0.5, {0, 0, -9.81}, {RotX(0), RotX(180)});
  EXPECT_NEAR(MinQuality(gws, upright), 1 / 4.905, 1e-9);
  EXPECT_EQ(MinQuality(gws, flipped), 0);
}

TEST(Selection, KeepsGraspsWithinGammaOfTheBest) {
  const Selection s = SelectGrasps({1.0, 0.95, 0.5, 0.9, 0.89}, 0.9);
  EXPECT_TRUE(s.status.ok);
  EXPECT_EQ(s.m_best, 1.0);
  EXPECT_EQ(s.indices, (std::vector<int>{0, 1, 3}));
  const Selection ties = SelectGrasps({0.5, 2.0, 2.0}, 1.0);
  EXPECT_EQ(ties.indices, (std::vector<int>{1, 2}));
}

TEST(Selection, FailsWhenNoGraspResistsAndRejectsBadGamma) {
  const Selection none = SelectGrasps({0.0, 0.0, std::nan("")}, 0.9);
  EXPECT_FALSE(none.status.ok);
  EXPECT_TRUE(none.indices.empty());
  EXPECT_FALSE(SelectGrasps({}, 0.9).status.ok);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(SelectGrasps({1.0, inf, inf}, 0.9).indices, (std::vector<int>{1, 2}));
  EXPECT_THROW(SelectGrasps({1.0}, 0.0), std::invalid_argument);
  EXPECT_THROW(SelectGrasps({1.0}, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace wg::grasp
