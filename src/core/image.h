// 8-bit images with top-down rows (row 0 is the top of the picture).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wg::core {

struct Image {
  int width = 0;
  int height = 0;
  int channels = 3;                // 3 = RGB, 1 = gray
  std::vector<std::uint8_t> data;  // row-major, top row first

  Image() = default;
  Image(int w, int h, int c) : width(w), height(h), channels(c), data(std::size_t(w) * h * c, 0) {}
  std::uint8_t* Row(int y) { return data.data() + std::size_t(y) * width * channels; }
  const std::uint8_t* Row(int y) const { return data.data() + std::size_t(y) * width * channels; }
  bool empty() const { return data.empty(); }
};

}  // namespace wg::core
