#include "planning/reach.h"

#include <gtest/gtest.h>

#include "robot/arm_model.h"

namespace wg::planning {
namespace {

// models/lwr4plus.urdf: shoulder 0.3105 m above the base, upper arm 0.40 m, forearm 0.39 m,
// flange 0.078 m beyond the wrist centre.
constexpr double kShoulderHeight = 0.3105, kUpperArm = 0.40, kForearm = 0.39,
                 kWristToFlange = 0.078;

class ReachTest : public testing::Test {
 protected:
  // The hand pose whose wrist centre is `distance` from the shoulder along `direction`, with the
  // flange z along `direction` too.
  core::Pose HandPose(double distance, const Eigen::Vector3d& direction) const {
    const Eigen::Vector3d z = direction.normalized();
    core::Pose X_BF = core::Pose::Identity();
    X_BF.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), z).matrix();
    X_BF.translation() = Eigen::Vector3d(0, 0, kShoulderHeight) + distance * z + kWristToFlange * z;
    return X_BF * arm_.X_FE();
  }

  robot::ArmModel arm_;
  LwrIk ik_{arm_};
};

TEST_F(ReachTest, LengthsAreTheUrdfs) {
  EXPECT_NEAR(ik_.d_bs(), kShoulderHeight, 1e-12);
  EXPECT_NEAR(ik_.d_se(), kUpperArm, 1e-12);
  EXPECT_NEAR(ik_.d_ew(), kForearm, 1e-12);
  EXPECT_NEAR(ik_.d_wf(), kWristToFlange, 1e-12);
}

TEST_F(ReachTest, WristDistanceIsMeasuredFromTheShoulder) {
  const Eigen::Vector3d direction(1, -0.5, 0.3);
  EXPECT_NEAR(WristDistanceFromShoulder(ik_, HandPose(0.55, direction)), 0.55, 1e-9);
}

TEST_F(ReachTest, UpperArmPlusForearmIsTheLimit) {
  for (const Eigen::Vector3d& direction :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 1), Eigen::Vector3d(-1, 0.2, -0.4)}) {
    EXPECT_TRUE(WithinReach(ik_, HandPose(kUpperArm + kForearm - 1e-4, direction)).ok);
    const core::Status far = WithinReach(ik_, HandPose(kUpperArm + kForearm + 1e-4, direction));
    EXPECT_FALSE(far.ok);
    EXPECT_NE(far.reason.find("out of reach"), std::string::npos) << far.reason;
  }
}

}  // namespace
}  // namespace wg::planning
