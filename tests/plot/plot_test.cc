// The PLplot figures write real PNG files of the asked size, whole or not at all.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/statistics.h"
#include "plot/figure.h"
#include "plot/tool_force_plot.h"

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

// A predicted-against-measured scatter on log axes (with values <= 0 that cannot be shown), ROC
// curves with the chance diagonal, and lines with markers whose labels collide.
LineChart Scatter() {
  LineChart c;
  c.title = "predicted against measured k*";
  c.x_label = "measured k*";
  c.y_label = "predicted";
  c.log_x = c.log_y = true;
  c.diagonal = true;
  Series m{"M x squeeze", {}, {}, Series::kPoints, 0}, e{"epsilon", {}, {}, Series::kPoints, 1};
  for (int i = 0; i < 40; ++i) {
    const double k = std::pow(10.0, -1 + 3.0 * i / 39);
    m.x.push_back(k), m.y.push_back(k * (1 + 0.4 * std::sin(i)));
    e.x.push_back(k), e.y.push_back(i % 9 == 0 ? 0.0 : 0.3 * k * (1.5 + std::cos(3 * i)));
  }
  c.series = {m, e};
  c.legend = LineChart::kInsideTopLeft;  // points near the diagonal leave the corners free
  return c;
}

LineChart Roc() {
  LineChart c;
  c.title = "ROC for task success";
  c.x_label = "false positive rate";
  c.y_label = "true positive rate";
  c.x_range = Range{0, 1};
  c.y_range = Range{0, 1};
  c.diagonal = true;
  std::vector<double> score;
  std::vector<bool> positive;
  for (int i = 0; i < 60; ++i)
    score.push_back(std::sin(1.7 * i) + (i % 2)), positive.push_back(i % 2);
  const core::RocCurve good = core::ComputeRoc(score, positive);
  for (double& s : score) s = std::cos(2.3 * s);
  const core::RocCurve poor = core::ComputeRoc(score, positive);
  c.series = {{"M (AUC 0.83)", good.fpr, good.tpr, Series::kLine, 0},
              {"volume (AUC 0.52)", poor.fpr, poor.tpr, Series::kDashed, 1}};
  c.legend = LineChart::kInsideBottomRight;  // a useful ROC curve runs above the diagonal
  return c;
}

LineChart Lines() {
  LineChart c;
  c.title = "lines with markers";
  c.x_label = "t [s]";
  c.y_label = "F [N]";
  Series a{"solid", {}, {}, Series::kLine, 2}, b{"dashed", {}, {}, Series::kDashed, 3};
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.05 * i;
    a.x.push_back(t), a.y.push_back(std::sin(t));
    b.x.push_back(t), b.y.push_back(i == 100 ? NAN : std::cos(t));
  }
  c.series = {a, b};
  c.markers = {{0, "MoveGripper"}, {0.6, "MoveJoint"}, {5, "MoveTask"},
               {8.3, "Grasp"},     {8.3, "MoveTask"},  {20, "outside the range"}};
  return c;
}

TEST(LineChart, WritesPngsOfLinesScatterOnLogAxesAndRoc) {
  const fs::path dir = fs::path(WG_PLOT_TEST_OUT);
  const fs::path png = dir / "line_chart_gallery.png";
  {
    Figure fig(png.string(), 1600, 1000, "test");
    fig.Title("line chart gallery");
    fig.Draw({0.06, 0.62, 0.58, 0.88}, Lines());
    fig.Draw({0.06, 0.4, 0.08, 0.45}, Scatter());
    fig.Draw({0.52, 0.8, 0.08, 0.45}, Roc());
    fig.Draw({0.75, 0.95, 0.58, 0.88}, LineChart{});  // empty: axes only
    fig.Commit();
  }
  const PngHeader header = ReadPngHeader(png);
  EXPECT_TRUE(header.signature);
  EXPECT_EQ(header.width, 1600u);
  EXPECT_EQ(header.height, 1000u);
  EXPECT_GT(fs::file_size(png), 20000u);
}

TEST(LineChart, ALogRangeThatIsNotPositiveIsBadInputNamingTheField) {
  const fs::path dir = TempPng("range");
  fs::create_directories(dir);
  {
    Figure fig((dir / "bad.png").string(), 400, 300, "summary.png");
    LineChart c = Scatter();
    c.x_range = Range{0, 10};
    try {
      fig.Draw({0.1, 0.9, 0.1, 0.9}, c);
      ADD_FAILURE() << "no error";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("x_range"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("summary.png"), std::string::npos) << e.what();
    }
    c = Lines();
    c.y_range = Range{1, 1};
    EXPECT_THROW(fig.Draw({0.1, 0.9, 0.1, 0.9}, c), core::InputError);
  }
  EXPECT_TRUE(fs::is_empty(dir));  // nothing committed
  fs::remove_all(dir);
}

TEST(ToolForcePlot, WritesTheForcesWithEventMarkers) {
  const fs::path png = fs::path(WG_PLOT_TEST_OUT) / "tool_force_plot.png";
  std::vector<double> t;
  std::vector<core::Wrench> est, ft;
  for (int i = 0; i <= 1000; ++i) {
    t.push_back(0.01 * i);
    core::Wrench w = core::Wrench::Zero();
    w(2) = i > 500 ? 5 : 0;
    est.push_back(w);
    w(2) += 0.2;
    ft.push_back(w);
  }
  SaveToolForcePlot(t, est, ft,
                    {{0, "MoveGripper"}, {0.6, "MoveJoint"}, {5, "Grasp"}, {5, "MoveTask"}},
                    png.string());
  const PngHeader header = ReadPngHeader(png);
  EXPECT_TRUE(header.signature);
  EXPECT_EQ(header.width, 1200u);
  EXPECT_EQ(header.height, 600u);
}

TEST(Figure, HashesAreEscapedForPlplot) { EXPECT_EQ(EscapeText("a #1 ## b"), "a ##1 #### b"); }

}  // namespace
}  // namespace wg::plot
