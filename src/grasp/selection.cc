#include "grasp/selection.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wg::grasp {

Selection SelectGrasps(const std::vector<double>& M, double gamma) {
  if (!(gamma > 0 && gamma <= 1)) throw std::invalid_argument("gamma must be in (0, 1]");
  Selection sel;
  if (M.empty()) {
    sel.status = core::Status::Fail("no grasps to select from");
    return sel;
  }
  auto value = [&](int i) { return std::isnan(M[i]) ? 0.0 : M[i]; };
  for (int i = 0; i < static_cast<int>(M.size()); ++i) sel.m_best = std::max(sel.m_best, value(i));
  if (!(sel.m_best > 0)) {
    sel.status = core::Status::Fail("no grasp resists the task wrenches (M_best = 0)");
    return sel;
  }
  // gamma * inf = inf keeps exactly the unbounded grasps
  const double threshold = gamma * sel.m_best;
  for (int i = 0; i < static_cast<int>(M.size()); ++i) {
    if (value(i) >= threshold) sel.indices.push_back(i);
  }
  std::stable_sort(sel.indices.begin(), sel.indices.end(),
                   [&](int a, int b) { return value(a) > value(b); });
  return sel;
}

}  // namespace wg::grasp
