// The gray image the tag detector works on.
#pragma once

#include "core/image.h"

namespace wg::perception {

// ITU-R BT.601 luma of an RGB image, as OpenCV computes it: its fixed-point weights give
// round((299 R + 587 G + 114 B) / 1000) but for about 0.1 % of pixels, which are one level off.
// A gray image is returned unchanged; other channel counts throw std::invalid_argument.
core::Image ToGray(const core::Image& rgb);

}  // namespace wg::perception
