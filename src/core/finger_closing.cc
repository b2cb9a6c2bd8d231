#include "core/finger_closing.h"

#include <algorithm>

#include "robot/barrett_hand.h"

namespace wg::core {

FingerClosing PlanFingerClosing(const Eigen::Vector4d& q_from, const Eigen::Vector4d& q_gr,
                                const FingerClosingParams& p) {
  using robot::barrett::kProximalMax;
  FingerClosing c;
  c.reach.q = q_from;
  c.reach.q(0) = q_gr(0);
  double longest = 0;
  for (int f = 1; f < 4; ++f) {
    c.reach.q(f) = std::max(q_from(f), q_gr(f) - p.reach_margin);
    longest = std::max(longest, c.reach.q(f) - q_from(f));
  }
  // equal travel times: each finger's speed in proportion to its travel; a finger that does not
  // move keeps the full speed (its profile is empty either way)
  c.reach.qdot(0) = p.spread_velocity;
  for (int f = 1; f < 4; ++f) {
    const double travel = c.reach.q(f) - q_from(f);
    c.reach.qdot(f) = travel > 0 ? p.velocity * travel / longest : p.velocity;
  }
  c.reach.current << p.spread_current, p.current, p.current, p.current;
  c.squeeze.q = q_gr;
  for (int f = 1; f < 4; ++f) c.squeeze.q(f) = std::min(kProximalMax, q_gr(f) + p.squeeze);
  c.squeeze.qdot << p.spread_velocity, p.velocity, p.velocity, p.velocity;
  c.squeeze.current = c.reach.current;
  return c;
}

}  // namespace wg::core
