// Task-oriented grasp selection: G_best = {g : M_g >= gamma M_best}.
#pragma once

#include <vector>

#include "core/status.h"

namespace wg::grasp {

struct Selection {
  std::vector<int> indices;  // selected grasps, best M first (ties: lower index first)
  double m_best = 0;         // the largest finite-or-infinite M (NaN counts as 0)
  core::Status status;       // fails when there are no grasps or none resists the task (M_best = 0)
};

// Precondition: 0 < gamma <= 1; throws std::invalid_argument otherwise.
// A grasp with M = +infinity (empty task) is selected when M_best is +infinity.
Selection SelectGrasps(const std::vector<double>& M, double gamma);

}  // namespace wg::grasp
