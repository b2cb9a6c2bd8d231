// The paper's cuboid (scenes/lift_up.yaml's box) as an ObjectSpec at the origin, for tests of the
// hand-only simulations.
#pragma once

#include "core/scenario.h"

namespace wg::testing {

inline core::ObjectSpec PaperCuboid() {
  core::ObjectSpec o;
  o.name = "box";
  o.size << 0.06, 0.06, 0.20;
  o.mass = 0.5;
  o.friction = 0.8;
  return o;
}

}  // namespace wg::testing
