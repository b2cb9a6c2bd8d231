// Property test: ray-shooting WQ equals an independent LP optimum (GLPK, test-only dependency)
//   max a  s.t.  a w + sum_i l_i w_i = 0,  sum_i l_i <= 1,  l >= 0, a >= 0
// over the unpruned, unscaled primitive wrenches w_i of seeded random contact sets.
#include <glpk.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "grasp/quality.h"
#include "tests/grasp/grasp_fixtures.h"

namespace wg::grasp {
namespace {

// Returns the LP optimum, +infinity when unbounded, NaN when GLPK fails.
double LpQuality(const WrenchMatrix& prims, const core::Wrench& w) {
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MAX);
  const int n = static_cast<int>(prims.cols());
  glp_add_rows(lp, 7);
  for (int r = 1; r <= 6; ++r) glp_set_row_bnds(lp, r, GLP_FX, 0, 0);
  glp_set_row_bnds(lp, 7, GLP_UP, 0, 1);
  glp_add_cols(lp, n + 1);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0};
  for (int c = 1; c <= n + 1; ++c) {
    glp_set_col_bnds(lp, c, GLP_LO, 0, 0);
    const bool is_a = c == n + 1;
    glp_set_obj_coef(lp, c, is_a ? 1 : 0);
    for (int r = 1; r <= 6; ++r) {
      ia.push_back(r);
      ja.push_back(c);
      ar.push_back(is_a ? w(r - 1) : prims(r - 1, c - 1));
    }
    if (!is_a) {
      ia.push_back(7);
      ja.push_back(c);
      ar.push_back(1);
    }
  }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp params;
  glp_init_smcp(&params);
  params.msg_lev = GLP_MSG_OFF;
  params.presolve = GLP_OFF;
  double result = std::numeric_limits<double>::quiet_NaN();
  if (glp_simplex(lp, &params) == 0) {
    // polish the basis with exact rational arithmetic so the reference is not limited by
    // floating-point simplex tolerances
    glp_exact(lp, &params);
    const int status = glp_get_status(lp);
    if (status == GLP_OPT) result = glp_get_obj_val(lp);
    if (status == GLP_UNBND) result = std::numeric_limits<double>::infinity();
  }
  glp_delete_prob(lp);
  return result;
}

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
      const double lp = LpQuality(prims, w);
      ASSERT_FALSE(std::isnan(lp)) << "GLPK failed";
      const double ray = WrenchQuality(gws, w);
      EXPECT_NEAR(ray, lp, 1e-6 * std::max(1.0, lp)) << "trial " << trial << " query " << k;
      ++compared;
      positive += lp > 1e-6;
    }
  }
  std::printf("force closure %d of 150, positive optima %d of %d\n", force_closure, positive, compared);
  // the sample must exercise both kinds of grasp and both zero and positive optima
  EXPECT_GT(force_closure, 20);
  EXPECT_LT(force_closure, 130);
  EXPECT_GT(positive, compared / 5);
  EXPECT_LT(positive, compared);
}

}  // namespace
}  // namespace wg::grasp
