// The LP formulation of WQ, independent of the ray-shooting code: the reference of the property
// test and the LP baseline of the GWS benchmark.
//   max a  s.t.  -a w = sum_i lambda_i w_i  (written as a w + sum_i lambda_i w_i = 0),
//                sum_i lambda_i <= 1,  lambda >= 0,  a >= 0.
#pragma once

#include <glpk.h>

#include <limits>
#include <vector>

#include "core/wrench.h"
#include "grasp/contact_model.h"

namespace wg::grasp::testing {

// Returns the optimum, +infinity when unbounded, NaN when GLPK fails. `exact` polishes the basis
// with GLPK's rational simplex, so the reference is not limited by floating-point tolerances.
inline double LpQuality(const WrenchMatrix& prims, const core::Wrench& w, bool exact) {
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
    if (exact) glp_exact(lp, &params);
    const int status = glp_get_status(lp);
    if (status == GLP_OPT) result = glp_get_obj_val(lp);
    if (status == GLP_UNBND) result = std::numeric_limits<double>::infinity();
  }
  glp_delete_prob(lp);
  return result;
}

}  // namespace wg::grasp::testing
