#include "render/tactile_inset.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace wg::render {
namespace {

constexpr int kPalmRows[4] = {5, 7, 7, 5};  // cells per palm row, top row first (sim/tactile.h)
constexpr int kTipRows = 8, kTipColumns = 3;
constexpr int kPadGapCells = 1;  // between pads, in cells

struct Layout {
  int cell = 0;             // cell edge [px]
  int label = 0;            // height of the label line above the pads [px]
  int margin = 0;           // inside the panel and from the frame's edges [px]
  int bar_width = 0;        // colour bar [px]
  int bar_label_width = 0;  // its numbers [px]
  int pads_width() const { return (7 + 3 * kTipColumns + 3 * kPadGapCells) * cell; }
  int pads_height() const { return kTipRows * cell; }
  int width() const {
    return 2 * margin + pads_width() + kPadGapCells * cell + bar_width + bar_label_width;
  }
  int height() const { return 2 * margin + label + pads_height(); }
};

Layout LayoutFor(int frame_width) {
  Layout l;
  l.cell = std::max(3, frame_width / 80);
  l.label = 2 * l.cell;
  l.margin = l.cell;
  l.bar_width = l.cell;
  l.bar_label_width = 5 * l.cell;
  return l;
}

// Dark blue (nothing) through red and orange to pale yellow (saturated).
cv::Scalar HeatColour(double pressure) {
  const double u = std::clamp(pressure / kTactileFullScale, 0.0, 1.0);
  static const std::array<std::array<double, 3>, 4> stops = {
      {{20, 30, 110}, {200, 30, 40}, {250, 150, 20}, {255, 255, 200}}};
  const double s = u * (stops.size() - 1);
  const size_t i = std::min(size_t(s), stops.size() - 2);
  const double f = s - double(i);
  cv::Scalar c;
  for (int k = 0; k < 3; ++k) c[k] = stops[i][k] + f * (stops[i + 1][k] - stops[i][k]);
  return c;  // in the frame's channel order, RGB
}

void Cell(cv::Mat& m, int x, int y, int edge, double pressure) {
  cv::rectangle(m, cv::Rect(x, y, edge - 1, edge - 1), HeatColour(pressure), cv::FILLED);
}

void Text(cv::Mat& m, const char* text, int x, int y, double scale) {
  cv::putText(m, text, cv::Point(x, y), cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(235, 235, 235),
              1, cv::LINE_AA);
}

}  // namespace

InsetRect TactileInsetRect(int width, int height) {
  const Layout l = LayoutFor(width);
  if (l.width() + 2 * l.margin > width || l.height() + 2 * l.margin > height) return {};
  return {width - l.width() - l.margin, height - l.height() - l.margin, l.width(), l.height()};
}

void DrawTactileInset(core::Image& frame, const TactilePressures& pressure) {
  const InsetRect r = TactileInsetRect(frame.width, frame.height);
  if (r.empty() || frame.channels != 3) return;
  const Layout l = LayoutFor(frame.width);
  cv::Mat whole(frame.height, frame.width, CV_8UC3, frame.data.data());
  cv::Mat m = whole(cv::Rect(r.x, r.y, r.width, r.height));
  m.setTo(cv::Scalar(40, 40, 40));
  const double text_scale = 0.03 * l.cell;
  const int top = l.margin + l.label;
  int x = l.margin;
  // the palm: rows of 5, 7, 7, 5 cells centred in a 7-cell-wide block, centred in height
  Text(m, "palm", x, top - l.cell / 2, text_scale);
  int i = 0;
  for (int row = 0; row < 4; ++row) {
    const int y = top + (kTipRows - 4) / 2 * l.cell + row * l.cell;
    const int x0 = x + (7 - kPalmRows[row]) * l.cell / 2;
    for (int k = 0; k < kPalmRows[row]; ++k, ++i) Cell(m, x0 + k * l.cell, y, l.cell, pressure(i));
  }
  x += (7 + kPadGapCells) * l.cell;
  // the fingertips: cell 3 * row + column, row 0 nearest the finger's base, drawn at the bottom
  const char* names[3] = {"F1", "F2", "F3"};
  for (int f = 0; f < 3; ++f) {
    Text(m, names[f], x, top - l.cell / 2, text_scale);
    for (int row = 0; row < kTipRows; ++row)
      for (int c = 0; c < kTipColumns; ++c)
        Cell(m, x + c * l.cell, top + (kTipRows - 1 - row) * l.cell, l.cell,
             pressure(sim::kCellsPerPad * (f + 1) + kTipColumns * row + c));
    x += (kTipColumns + kPadGapCells) * l.cell;
  }
  // the colour scale, full scale at the top
  const int h = l.pads_height();
  for (int y = 0; y < h; ++y)
    cv::line(m, cv::Point(x, top + y), cv::Point(x + l.bar_width - 1, top + y),
             HeatColour(kTactileFullScale * (h - 1 - y) / (h - 1)));
  char full[16];
  std::snprintf(full, sizeof(full), "%.0f", kTactileFullScale);
  Text(m, full, x + l.bar_width + 2, top + l.cell, text_scale);
  Text(m, "0", x + l.bar_width + 2, top + h, text_scale);
  Text(m, "N/cm2", x - l.cell, top - l.cell / 2, text_scale);
}

}  // namespace wg::render
