// Minimal line charts as PNG (OpenCV drawing): axes with ticks, labelled series, a legend.
#pragma once

#include <string>
#include <vector>

namespace wg::render {

struct PlotSeries {
  std::string label;
  std::vector<double> y;
  int b = 0, g = 0, r = 0;  // colour
  bool dashed = false;
};

struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<double> x;
  std::vector<PlotSeries> series;
  std::vector<std::pair<double, std::string>> markers;  // vertical lines at x with a label
};

// Writes the chart to `path` (PNG, folder created); throws std::runtime_error on failure.
void SavePlot(const LinePlot& plot, const std::string& path, int width = 960, int height = 540);

}  // namespace wg::render
