#include "core/wrench.h"

#include <gtest/gtest.h>

namespace wg::core {
namespace {

TEST(Wrench, ReexpressKeepsPowerAndMovesTheMoment) {
  // a 10 N force along z applied at A's origin, seen from B shifted by +1 m in x:
  // moment about B = r x f with r = -x, so tau_y = +10
  Pose X_AB = Pose::Identity();
  X_AB.translation() << 1, 0, 0;
  Wrench w_A;
  w_A << 0, 0, 10, 0, 0, 0;
  const Wrench w_B = ReexpressWrench(X_AB, w_A);
  EXPECT_NEAR(w_B(2), 10, 1e-12);
  EXPECT_NEAR(w_B(4), 10, 1e-12);
  // rotated frame: B rotated 90 deg about z, force along A's x appears along -y of B
  Pose X_AC = Pose::Identity();
  X_AC.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Wrench fx;
  fx << 1, 0, 0, 0, 0, 0;
  EXPECT_NEAR(ReexpressWrench(X_AC, fx)(1), -1, 1e-12);
}

}  // namespace
}  // namespace wg::core
