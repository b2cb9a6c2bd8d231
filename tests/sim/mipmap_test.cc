// The CPU mipmaps of render/textures.h against what a GL_LINEAR blit of each level makes:
// level sizes, box means for even sizes, the bilinear taps for odd ones, constants kept.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "render/textures.h"

namespace wg::render {
namespace {

std::vector<std::uint8_t> RandomRgb(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> level(0, 255);
  std::vector<std::uint8_t> rgb(size_t(width) * height * 3);
  for (auto& v : rgb) v = std::uint8_t(level(rng));
  return rgb;
}

TEST(Mipmaps, LevelSizesHalveDownToOnePixel) {
  // the default scene's tag (12 pixels x 10 cells) and floor textures, and a long strip
  const std::vector<std::uint8_t> tag(120 * 120 * 3, 200);
  std::vector<int> widths;
  for (const RgbLevel& l : MipmapChain(tag.data(), 120, 120)) {
    EXPECT_EQ(l.width, l.height);
    EXPECT_EQ(l.rgb.size(), size_t(l.width) * l.height * 3);
    widths.push_back(l.width);
  }
  EXPECT_EQ(widths, (std::vector<int>{60, 30, 15, 7, 3, 1}));
  const std::vector<std::uint8_t> floor(256 * 256 * 3, 0);
  EXPECT_EQ(MipmapChain(floor.data(), 256, 256).size(), 8u);
  const std::vector<std::uint8_t> strip(8 * 1 * 3, 0);
  const std::vector<RgbLevel> s = MipmapChain(strip.data(), 8, 1);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s.back().width, 1);
  EXPECT_EQ(s.back().height, 1);
  EXPECT_TRUE(MipmapChain(strip.data(), 1, 1).empty());
}

TEST(Mipmaps, AConstantImageStaysConstantAtEveryLevel) {
  std::vector<std::uint8_t> rgb(45 * 31 * 3);
  for (size_t i = 0; i < rgb.size(); i += 3) rgb[i] = 17, rgb[i + 1] = 128, rgb[i + 2] = 254;
  for (const RgbLevel& l : MipmapChain(rgb.data(), 45, 31))
    for (size_t i = 0; i < l.rgb.size(); i += 3) {
      ASSERT_EQ(l.rgb[i], 17);
      ASSERT_EQ(l.rgb[i + 1], 128);
      ASSERT_EQ(l.rgb[i + 2], 254);
    }
}

TEST(Mipmaps, EvenSizesAreTheRoundedMeanOfTwoByTwoPixels) {
  const int w = 16, h = 10;
  const std::vector<std::uint8_t> rgb = RandomRgb(w, h, 7);
  const RgbLevel half = HalveRgb(rgb.data(), w, h);
  ASSERT_EQ(half.width, 8);
  ASSERT_EQ(half.height, 5);
  for (int y = 0; y < half.height; ++y)
    for (int x = 0; x < half.width; ++x)
      for (int c = 0; c < 3; ++c) {
        double sum = 0;
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) sum += rgb[((2 * y + dy) * w + 2 * x + dx) * 3 + c];
        EXPECT_EQ(half.rgb[(y * half.width + x) * 3 + c], std::lround(sum / 4))
            << x << "," << y << " channel " << c;
      }
}

TEST(Mipmaps, OddSizesSampleBilinearlyAtThePixelCentres) {
  // 3 -> 1: the centre of the only pixel falls on the middle pixel's centre
  const std::vector<std::uint8_t> three = {10, 20, 30, 100, 110, 120, 250, 240, 230};
  const RgbLevel one = HalveRgb(three.data(), 3, 1);
  EXPECT_EQ(one.rgb, (std::vector<std::uint8_t>{100, 110, 120}));
  // 5 -> 2: pixel 0's centre falls at 1.25 pixels, 0.75 past pixel 0's centre (0.5): a quarter
  // of pixel 0 and three quarters of pixel 1; pixel 1's at 3.75, 0.25 past pixel 3's centre:
  // three quarters of pixel 3 and a quarter of pixel 4
  const std::vector<std::uint8_t> five = {0, 0, 0, 200, 0, 0, 40, 0, 0, 80, 0, 0, 160, 0, 0};
  const RgbLevel two = HalveRgb(five.data(), 5, 1);
  ASSERT_EQ(two.width, 2);
  EXPECT_EQ(two.rgb[0], 150);  // 0.25 * 0 + 0.75 * 200
  EXPECT_EQ(two.rgb[3], 100);  // 0.75 * 80 + 0.25 * 160
}

TEST(Mipmaps, AnEmptyImageIsRefused) {
  const std::uint8_t pixel[3] = {0, 0, 0};
  EXPECT_THROW(HalveRgb(pixel, 0, 4), std::invalid_argument);
}

}  // namespace
}  // namespace wg::render
