#include "core/image.h"

namespace wg::core {

Image ToGray(const Image& rgb) {
  if (rgb.channels == 1) return rgb;
  Image gray(rgb.width, rgb.height, 1);
  const std::size_t n = std::size_t(rgb.width) * rgb.height;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = &rgb.data[i * rgb.channels];
    gray.data[i] = static_cast<std::uint8_t>((299 * p[0] + 587 * p[1] + 114 * p[2] + 500) / 1000);
  }
  return gray;
}

}  // namespace wg::core
