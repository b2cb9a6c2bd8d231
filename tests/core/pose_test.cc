#include "core/pose.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace wg::core {
namespace {

TEST(Pose, RpyRoundTripMatchesUrdfConvention) {
  // Rz(y) Ry(p) Rx(r) applied to x: a pure yaw of 90 deg maps x to y
  const Eigen::Matrix3d R = RotationFromRpy(0, 0, M_PI / 2);
  EXPECT_NEAR((R * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0, 1e-12);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d rpy(u(rng), u(rng), u(rng) * 2);
    const Eigen::Vector3d back = RpyFromRotation(RotationFromRpy(rpy.x(), rpy.y(), rpy.z()));
    EXPECT_NEAR((back - rpy).norm(), 0, 1e-9);
  }
}

TEST(Pose, Vector7RoundTripAndZeroQuaternion) {
  const Pose X = MakePose({0.1, -0.2, 0.3}, Eigen::Quaterniond(0.3, -0.5, 0.2, 0.7));
  const Pose Y = PoseFromVector7(Vector7FromPose(X));
  EXPECT_LT(ComparePoses(X, Y).position, 1e-12);
  EXPECT_LT(ComparePoses(X, Y).rotation, 1e-9);
  Vector7 bad;
  bad << 0, 0, 0, 0, 0, 0, 0;
  EXPECT_THROW(PoseFromVector7(bad), std::invalid_argument);
}

TEST(Pose, SkewIsTheCrossProduct) {
  const Eigen::Vector3d a(0.3, -1.2, 2.0), b(-0.7, 0.4, 1.1);
  EXPECT_TRUE((Skew(a) * b).isApprox(a.cross(b), 1e-15));
  EXPECT_TRUE(Skew(a).transpose().isApprox(-Skew(a), 1e-15));
}

TEST(Pose, RotationVectorIsTheTurnsAxisTimesItsAngle) {
  const Eigen::Matrix3d R_from = RotationFromRpy(0.2, -0.4, 1.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
  const Eigen::Matrix3d R_to = Eigen::AngleAxisd(0.7, axis).toRotationMatrix() * R_from;
  EXPECT_TRUE(RotationVector(R_from, R_to).isApprox(0.7 * axis, 1e-12));
  EXPECT_LT(RotationVector(R_from, R_from).norm(), 1e-15);
}

TEST(Pose, RotationDistanceIsTheRelativeAngle) {
  const Eigen::Matrix3d A = RotationFromRpy(0.2, 0.1, -0.3);
  for (double angle : {1e-7, 0.01, 1.0, 3.0}) {
    const Eigen::Matrix3d B = A * Eigen::AngleAxisd(angle, Eigen::Vector3d(1, 2, 3).normalized());
    EXPECT_NEAR(RotationDistance(A, B), angle, 1e-9);
  }
}

}  // namespace
}  // namespace wg::core
