// Seeded image noise, so that perception can be stressed reproducibly.
#pragma once

#include <cstdint>

#include "core/image.h"

namespace wg::perception {

// Adds zero-mean Gaussian noise of standard deviation `sigma` [grey levels] independently to every
// channel of every pixel, rounding and clamping to 0..255. The same seed and image give the same
// result on every run (std::mt19937_64; the normal deviates are drawn with Box-Muller here, not
// std::normal_distribution, whose algorithm differs between standard libraries).
// sigma <= 0 leaves the image unchanged.
void AddGaussianNoise(core::Image& image, double sigma, std::uint64_t seed);

}  // namespace wg::perception
