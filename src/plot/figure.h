// Charts as PNG files, drawn with PLplot's cairo driver (Debian libplplot-dev,
// plplot-driver-cairo): a figure of a given size in pixels holding panels placed in page
// coordinates, each a bar chart (optionally with intervals), a grid of counts or a line chart
// (lines, dashed lines or points, linear or log axes, labelled vertical markers). The file appears
// whole or not at all (core::AtomicFile): it is written when Commit() is called, discarded when the
// figure is destroyed before. PLplot keeps global state: draw figures from one thread at a time.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/atomic_file.h"

class plstream;

namespace wg::plot {

// A panel's area as fractions of the page: x from the left, y from the bottom, within [0, 1].
struct Rect {
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
};

struct Bar {
  std::string label;
  double value = 0;
  std::optional<double> lo, hi;  // an interval drawn as an error bar (e.g. a confidence interval)
  std::string annotation;        // text above the bar (e.g. "7/10"); empty: none
};

struct BarChart {
  std::string title, x_label, y_label;
  std::vector<Bar> bars;
  std::optional<double> y_max;  // default: the largest value or interval end, plus a margin
  double y_min = 0;
};

// A matrix of counts: cells shaded by value relative to the largest, each labelled with its value.
struct CountGrid {
  std::string title, row_label, column_label;
  std::vector<std::string> rows, columns;
  std::vector<std::vector<double>> values;  // values[row][column]
};

// A colour-blind-safe palette (Okabe and Ito, "Color Universal Design", 2008): blue, vermilion,
// bluish green, reddish purple, orange, sky blue, black, yellow. Series::color indexes it, modulo
// its size.
constexpr int kPaletteSize = 8;

struct Series {
  enum Style { kLine, kDashed, kPoints };
  std::string label;
  std::vector<double> x, y;  // same size; points that an axis cannot show are left out and counted
  Style style = kLine;
  int color = 0;  // index into the palette
};

// A vertical line at x, its label above the chart (staggered into rows where labels would touch).
struct Marker {
  double x = 0;
  std::string label;
};

struct Range {
  double lo = 0, hi = 1;  // in data units, also on a log axis (then both > 0)
};

// Lines and scatter plots (a scatter plot is a chart of kPoints series). On a log axis the values
// <= 0 cannot be shown: they are left out and their number is given in the legend, as are NaN and
// infinite values. Without a range an axis spans the shown points with 5 % margins.
struct LineChart {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  std::vector<Series> series;
  std::vector<Marker> markers;
  std::optional<Range> x_range, y_range;
  bool diagonal = false;  // draw y = x (predicted against measured, ROC curves)
  // Right of the box (taking its width from the area), or inside a corner on a white background.
  enum LegendPlace { kRight, kInsideTopLeft, kInsideBottomRight };
  LegendPlace legend = kRight;
};

class Figure {
 public:
  // Checks `path` (a .png; core::RequireOutputFile, naming `source`) and starts the page.
  Figure(const std::string& path, int width, int height, const std::string& source);
  ~Figure();
  Figure(const Figure&) = delete;
  Figure& operator=(const Figure&) = delete;

  void Draw(const Rect& area, const BarChart& chart);
  void Draw(const Rect& area, const CountGrid& grid);
  // `area` holds the plot box, the marker labels' rows above it and, when any series has a label
  // and the legend is kRight, the legend right of it; the axis labels and the title go outside,
  // as for a BarChart. Ticks are spaced so that their labels do not touch.
  // Throws core::InputError (naming the figure's source) for a log range that is not positive.
  void Draw(const Rect& area, const LineChart& chart);
  // Text centred at the top of the page.
  void Title(const std::string& text);
  // Finishes the page and moves the PNG onto the path.
  void Commit();

 private:
  std::string source_;
  core::AtomicFile file_;
  std::unique_ptr<plstream> pls_;
};

// PLplot's text escape character is '#': a literal one is written "##".
std::string EscapeText(const std::string& text);

}  // namespace wg::plot
