// The detector's gray conversion against the BT.601 luma, pixel by pixel.
#include "perception/gray_image.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <stdexcept>

namespace wg::perception {
namespace {

TEST(GrayImage, EveryPixelIsTheBt601LumaToOneLevel) {
  std::mt19937 rng(20261217);
  std::uniform_int_distribution<int> byte(0, 255);
  // odd sizes: the rows' ends fall outside whole vector lanes
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{17, 5}, std::pair{1, 1}}) {
    core::Image rgb(w, h, 3);
    for (auto& v : rgb.data) v = std::uint8_t(byte(rng));
    rgb.data[0] = rgb.data[1] = rgb.data[2] = 255;  // white stays 255
    const core::Image gray = ToGray(rgb);
    ASSERT_EQ(gray.channels, 1);
    ASSERT_EQ(gray.width, w);
    ASSERT_EQ(gray.height, h);
    int off_by_one = 0;
    for (int i = 0; i < w * h; ++i) {
      const std::uint8_t* p = &rgb.data[3 * i];
      const int exact = (299 * p[0] + 587 * p[1] + 114 * p[2] + 500) / 1000;
      ASSERT_LE(std::abs(gray.data[i] - exact), 1) << "pixel " << i << " of " << w << " x " << h;
      off_by_one += gray.data[i] != exact;
    }
    // fixed-point weights differ from the exact rounding only next to a half level
    EXPECT_LT(off_by_one, w * h / 100 + 1) << w << " x " << h;
    EXPECT_EQ(gray.data[0], 255);
  }
}

TEST(GrayImage, AGrayImageComesBackUnchanged) {
  core::Image gray(5, 3, 1);
  for (std::size_t i = 0; i < gray.data.size(); ++i) gray.data[i] = std::uint8_t(17 * i);
  EXPECT_EQ(ToGray(gray).data, gray.data);
  EXPECT_TRUE(ToGray(core::Image(0, 0, 3)).empty());
  EXPECT_THROW(ToGray(core::Image(4, 4, 4)), std::invalid_argument);
}

}  // namespace
}  // namespace wg::perception
