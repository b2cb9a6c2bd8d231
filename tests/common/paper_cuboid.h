// The paper's cuboid (scenes/lift_up.yaml's box) and another as ObjectSpecs at the origin, for
// tests and benchmarks of the hand-only simulations.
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

// A box of three different edges, whose only rotations onto itself are the four of D2 (the
// paper's box, with its square section, has eight).
inline core::ObjectSpec ThreeEdgeCuboid() {
  core::ObjectSpec o = PaperCuboid();
  o.name = "three_edge_box";
  o.size << 0.07, 0.09, 0.16;
  o.mass = 0.4;
  o.friction = 0.7;
  return o;
}

}  // namespace wg::testing
