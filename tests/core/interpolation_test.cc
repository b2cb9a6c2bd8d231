#include "core/interpolation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace wg::core {
namespace {

Pose MakePose(const Eigen::Vector3d& p, const Eigen::Vector3d& axis, double angle) {
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  X.translation() = p;
  return X;
}

// A hand 0.15 m above a box's centre turns it 82 degrees about world y after a 5 cm lift.
const Pose kX0 = MakePose({0.6, 0, 1.05}, {1, 0, 0}, M_PI);
const Pose kX1 = MakePose({0.6, 0, 1.10}, {0, 1, 0}, -82 * M_PI / 180) * kX0;
const Eigen::Vector3d kCentreInE(0, 0, 0.15);

TEST(InterpolatePose, EndsAtBothPosesWithOrWithoutAPivot) {
  for (const Eigen::Vector3d& pivot : {Eigen::Vector3d::Zero().eval(), kCentreInE}) {
    EXPECT_LT(ComparePoses(InterpolatePose(kX0, kX1, 0, pivot), kX0).position, 1e-12);
    EXPECT_LT(ComparePoses(InterpolatePose(kX0, kX1, 1, pivot), kX1).position, 1e-12);
    EXPECT_LT(ComparePoses(InterpolatePose(kX0, kX1, 1, pivot), kX1).rotation, 1e-12);
  }
}

TEST(InterpolatePose, ThePivotMovesStraightAndTheHandKeepsItsDistanceToIt) {
  const Eigen::Vector3d c0 = kX0 * kCentreInE, c1 = kX1 * kCentreInE;
  double sag_about_origin = 0;
  for (double u = 0; u <= 1.0; u += 0.05) {
    const Pose X = InterpolatePose(kX0, kX1, u, kCentreInE);
    EXPECT_LT((X * kCentreInE - ((1 - u) * c0 + u * c1)).norm(), 1e-12) << u;
    EXPECT_NEAR((X.translation() - X * kCentreInE).norm(), 0.15, 1e-12);
    // the same orientation as about the origin: the pivot changes only the position
    EXPECT_LT(ComparePoses(X, InterpolatePose(kX0, kX1, u)).rotation, 1e-12);
    const Pose Y = InterpolatePose(kX0, kX1, u);
    sag_about_origin =
        std::max(sag_about_origin, (Y * kCentreInE - ((1 - u) * c0 + u * c1)).norm());
  }
  // turning about the hand's origin swings the centre off its line by r (1 - cos(41 deg))
  EXPECT_NEAR(sag_about_origin, 0.15 * (1 - std::cos(41 * M_PI / 180)), 1e-3);
}

TEST(InterpolationTwist, EqualsTheDerivativeOfThePose) {
  const double T = 2.0, h = 1e-6;
  for (const Eigen::Vector3d& pivot : {Eigen::Vector3d::Zero().eval(), kCentreInE}) {
    for (double u : {0.1, 0.5, 0.9}) {
      const Pose A = InterpolatePose(kX0, kX1, u - h, pivot),
                 B = InterpolatePose(kX0, kX1, u + h, pivot);
      const Eigen::Vector3d v = (B.translation() - A.translation()) / (2 * h * T);
      const Eigen::AngleAxisd turn(B.linear() * A.linear().transpose());
      const Eigen::Vector3d w = turn.axis() * turn.angle() / (2 * h * T);
      const Vector6 twist = InterpolationTwist(kX0, kX1, u, T, pivot);
      EXPECT_LT((twist.head<3>() - v).norm(), 1e-6) << u;
      EXPECT_LT((twist.tail<3>() - w).norm(), 1e-6) << u;
    }
  }
}

}  // namespace
}  // namespace wg::core
