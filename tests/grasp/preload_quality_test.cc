// The preload-bounded quality against hand-derived optima: two opposing soft-finger contacts on the
// z axis, each pressing with its preload F, friction mu, torsion coefficient c.
#include "grasp/preload_quality.h"

#include <gtest/gtest.h>

namespace wg::grasp {
namespace {

ContactSet Pinch(double mu) {
  ContactSet s;
  s.params.mu = mu;
  s.params.cone_edges = 8;
  s.params.torsion = 0.005;
  s.contacts.push_back({Eigen::Vector3d(0, 0, 0.03), Eigen::Vector3d(0, 0, -1), {}, {}});
  s.contacts.push_back({Eigen::Vector3d(0, 0, -0.03), Eigen::Vector3d(0, 0, 1), {}, {}});
  return s;
}

core::Wrench W(double fx, double fy, double fz, double tx, double ty, double tz) {
  return (core::Wrench() << fx, fy, fz, tx, ty, tz).finished();
}

TEST(PreloadQuality, TangentialForceIsResistedByBothFrictionBudgets) {
  // along the first cone edge (x, the default tangent of +-z): each contact gives mu F
  EXPECT_NEAR(PreloadWrenchQuality(Pinch(0.5), {10, 10}, W(1, 0, 0, 0, 0, 0)), 2 * 0.5 * 10, 1e-9);
  // doubling every preload doubles the multiplier; one preload alone halves the friction
  EXPECT_NEAR(PreloadWrenchQuality(Pinch(0.5), {20, 20}, W(1, 0, 0, 0, 0, 0)), 20, 1e-9);
  EXPECT_NEAR(PreloadWrenchQuality(Pinch(0.5), {10, 0}, W(1, 0, 0, 0, 0, 0)), 0, 1e-9);
}

TEST(PreloadQuality, APushAlongTheAxisIsBoundedByTheOpposingPreload) {
  // a push along -z is resisted by the lower contact pushing up, up to its preload (the upper one
  // cannot pull); the multiplier of a 2 N push is F / 2
  EXPECT_NEAR(PreloadWrenchQuality(Pinch(0.5), {10, 6}, W(0, 0, -2, 0, 0, 0)), 3, 1e-9);
}

TEST(PreloadQuality, TwistAboutTheContactAxisNeedsTorsion) {
  // no lever arm about z: only the soft fingers' torsion c F_n per contact resists
  EXPECT_NEAR(PreloadWrenchQuality(Pinch(0.5), {10, 10}, W(0, 0, 0, 0, 0, 0.01)),
              2 * 0.005 * 10 / 0.01, 1e-9);
}

TEST(PreloadQuality, MinimumOverTheTaskSetAndDegenerateInput) {
  WrenchMatrix set(6, 2);
  set.col(0) = W(1, 0, 0, 0, 0, 0);
  set.col(1) = W(0, 0, -2, 0, 0, 0);
  EXPECT_NEAR(PreloadMinQuality(Pinch(0.5), {10, 6}, set), 3, 1e-9);
  EXPECT_EQ(PreloadMinQuality(Pinch(0.5), {10, 6}, WrenchMatrix(6, 0)), kPreloadQualityCap);
  EXPECT_EQ(PreloadWrenchQuality(ContactSet{}, {}, W(1, 0, 0, 0, 0, 0)), 0);
  EXPECT_EQ(PreloadWrenchQuality(Pinch(0.5), {10}, W(1, 0, 0, 0, 0, 0)), 0);  // size mismatch
  EXPECT_EQ(PreloadWrenchQuality(Pinch(0.5), {10, 10}, W(0, 0, 0, 0, 0, 0)), kPreloadQualityCap);
}

}  // namespace
}  // namespace wg::grasp
