// tag36h11 marker images made from libapriltag's own codes (no stored binary images).
#pragma once

#include "core/image.h"

namespace wg::sim {

// The full printed tag (10 x 10 cells: white ring, black ring, 6 x 6 data), gray, top row first,
// each cell `pixels_per_cell` pixels wide (nearest-neighbour: no blurred cell edges).
// Throws std::invalid_argument for an id outside 0..586.
core::Image Tag36h11Image(int id, int pixels_per_cell = 12);

// Printed width of a tag whose black square has edge `tag_size` (AprilTag's tagsize = 8 of 10
// cells).
inline double PrintedTagWidth(double tag_size) { return tag_size * 10.0 / 8.0; }

}  // namespace wg::sim
