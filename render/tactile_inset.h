// The inset of a video frame that shows the BarrettHand's four tactile pads (palm, F1, F2, F3; 24
// cells each, sim/tactile.h) as small heat maps with their labels and a colour scale, so a viewer
// sees where the hand presses and how the pressure shifts while a grasp holds or slips.
#pragma once

#include <Eigen/Core>

#include "core/image.h"
#include "sim/tactile.h"

namespace wg::render {

using TactilePressures = Eigen::Matrix<double, sim::kTactileCells, 1>;  // [N/cm^2], pad-major

// The colour scale's top: the 12-bit cell's saturation (4095 counts of 1/256 N/cm^2).
constexpr double kTactileFullScale = sim::kPressureMaxCount * sim::kPressureLsb;  // [N/cm^2]

struct InsetRect {
  int x = 0, y = 0, width = 0, height = 0;  // pixels, top-left origin
  bool empty() const { return width <= 0 || height <= 0; }
};

// Where the inset goes in a frame of this size: the bottom-right corner, cells scaled with the
// width; empty when the frame is too small to hold it.
InsetRect TactileInsetRect(int width, int height);

// Draws the inset into an RGB frame (only inside TactileInsetRect): the palm's rows of 5, 7, 7, 5
// cells and each fingertip's 8 rows of 3 (the tip at the top), coloured from 0 to
// kTactileFullScale.
void DrawTactileInset(core::Image& frame, const TactilePressures& pressure);

}  // namespace wg::render
