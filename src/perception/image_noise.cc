#include "perception/image_noise.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace wg::perception {

void AddGaussianNoise(core::Image& image, double sigma, std::uint64_t seed) {
  if (!(sigma > 0)) return;
  std::mt19937_64 rng(seed);
  // uniform in (0, 1]: never 0, so that log() below is finite
  auto uniform = [&rng] { return (double(rng() >> 11) + 1.0) * (1.0 / 9007199254740992.0); };
  const std::size_t n = image.data.size();
  for (std::size_t i = 0; i < n; i += 2) {
    // Box-Muller: two independent standard normal deviates per pair of uniforms
    const double r = std::sqrt(-2.0 * std::log(uniform()));
    const double phi = 2.0 * M_PI * uniform();
    const double z[2] = {r * std::cos(phi), r * std::sin(phi)};
    for (std::size_t j = 0; j < 2 && i + j < n; ++j) {
      const double v = std::round(image.data[i + j] + sigma * z[j]);
      image.data[i + j] = static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0));
    }
  }
}

}  // namespace wg::perception
