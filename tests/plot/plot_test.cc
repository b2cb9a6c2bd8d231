// The PLplot figures write real PNG files of the asked size, whole or not at all.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>

#include "plot/figure.h"

namespace wg::plot {
namespace {

namespace fs = std::filesystem;

struct PngHeader {
  bool signature = false;
  uint32_t width = 0, height = 0;
};

uint32_t BigEndian(const unsigned char* p) {
  return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

// The PNG signature, then the first chunk, which must be IHDR: length 13, width, height.
PngHeader ReadPngHeader(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 24> b{};
  in.read(reinterpret_cast<char*>(b.data()), b.size());
  PngHeader h;
  if (!in) return h;
  const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  h.signature = std::equal(sig, sig + 8, b.begin()) && BigEndian(&b[8]) == 13 &&
                std::string(b.begin() + 12, b.begin() + 16) == "IHDR";
  h.width = BigEndian(&b[16]);
  h.height = BigEndian(&b[20]);
  return h;
}

fs::path TempPng(const std::string& name) {
  return fs::temp_directory_path() / ("wg_plot_" + std::to_string(getpid()) + "_" + name);
}

TEST(Figure, WritesAPngOfTheAskedSize) {
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{1200, 600}, std::pair{333, 777}}) {
    const fs::path png = TempPng(std::to_string(w) + ".png");
    {
      Figure fig(png.string(), w, h, "test");
      fig.Title("rates #1");
      BarChart c;
      c.title = "bars";
      c.bars = {{"a", 0.5, 0.3, 0.7, "5/10"}, {"b", 1.0, 0.7, 1.0, "10/10"}};
      fig.Draw({0.1, 0.5, 0.1, 0.9}, c);
      CountGrid g;
      g.rows = {"r1", "r2"};
      g.columns = {"c1", "c2"};
      g.values = {{4, 0}, {2, 2}};
      fig.Draw({0.6, 0.95, 0.1, 0.9}, g);
      fig.Commit();
    }
    const PngHeader header = ReadPngHeader(png);
    EXPECT_TRUE(header.signature) << png;
    EXPECT_EQ(header.width, uint32_t(w));
    EXPECT_EQ(header.height, uint32_t(h));
    EXPECT_GT(fs::file_size(png), 1000u);
    fs::remove(png);
  }
}

TEST(Figure, NothingIsLeftWhenNotCommitted) {
  const fs::path dir = TempPng("dir");
  fs::create_directories(dir);
  {
    Figure fig((dir / "never.png").string(), 200, 100, "test");
    fig.Draw({0.1, 0.9, 0.1, 0.9}, BarChart{});
  }
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(Figure, HashesAreEscapedForPlplot) { EXPECT_EQ(EscapeText("a #1 ## b"), "a ##1 #### b"); }

}  // namespace
}  // namespace wg::plot
