// Property test: ray-shooting WQ equals an independent LP optimum (GLPK, test-only dependency)
//   max a  s.t.  a w + sum_i l_i w_i = 0,  sum_i l_i <= 1,  l >= 0, a >= 0
// over the unpruned, unscaled primitive wrenches w_i of seeded random contact sets.
#include <glpk.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "grasp/quality.h"
#include "tests/grasp/grasp_fixtures.h"
#include "tests/grasp/lp_quality.h"

namespace wg::grasp {
namespace {

TEST(QualityLp, RayShootingEqualsTheLpOptimumOnRandomGrasps) {
  std::mt19937 rng(2024);
  std::normal_distribution<double> g(0, 1);
  const ContactModel models[] = {ContactModel::kPointWithFriction, ContactModel::kSoftFinger,
                                 ContactModel::kFrictionless};
  int force_closure = 0, compared = 0, positive = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const ContactSet set = testing::RandomGrasp(rng, 2 + trial % 4, models[trial % 3]);
    const WrenchSpace gws = BuildWrenchSpace(set);
    ASSERT_TRUE(gws.status.ok) << gws.status.reason;
    force_closure += gws.force_closure;
    WrenchMatrix prims(6, 0);
    for (const Contact& c : set.contacts) {
      const WrenchMatrix p = PrimitiveWrenches(c, set.params, set.com);
      prims.conservativeResize(6, prims.cols() + p.cols());
      prims.rightCols(p.cols()) = p;
    }
    for (int k = 0; k < 12; ++k) {
      core::Wrench w;
      w << g(rng), g(rng), g(rng), 0.05 * g(rng), 0.05 * g(rng), 0.05 * g(rng);
      // half the queries point against a primitive so that non-force-closure grasps get a > 0
      if (k % 2 == 1) w = -prims.col(k % prims.cols()) + 0.3 * w;
      const double lp = testing::LpQuality(prims, w, true);
      ASSERT_FALSE(std::isnan(lp)) << "GLPK failed";
      const double ray = WrenchQuality(gws, w);
      EXPECT_NEAR(ray, lp, 1e-6 * std::max(1.0, lp)) << "trial " << trial << " query " << k;
      ++compared;
      positive += lp > 1e-6;
    }
  }
  std::printf("force closure %d of 150, positive optima %d of %d\n", force_closure, positive,
              compared);
  // the sample must exercise both kinds of grasp and both zero and positive optima
  EXPECT_GT(force_closure, 20);
  EXPECT_LT(force_closure, 130);
  EXPECT_GT(positive, compared / 5);
  EXPECT_LT(positive, compared);
}

}  // namespace
}  // namespace wg::grasp
