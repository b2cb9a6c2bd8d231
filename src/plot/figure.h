// Charts as PNG files, drawn with PLplot's cairo driver (Debian libplplot-dev,
// plplot-driver-cairo): a figure of a given size in pixels holding panels placed in page
// coordinates, each a bar chart (optionally with intervals) or a grid of counts. The file appears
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

class Figure {
 public:
  // Checks `path` (a .png; core::RequireOutputFile, naming `source`) and starts the page.
  Figure(const std::string& path, int width, int height, const std::string& source);
  ~Figure();
  Figure(const Figure&) = delete;
  Figure& operator=(const Figure&) = delete;

  void Draw(const Rect& area, const BarChart& chart);
  void Draw(const Rect& area, const CountGrid& grid);
  // Text centred at the top of the page.
  void Title(const std::string& text);
  // Finishes the page and moves the PNG onto the path.
  void Commit();

 private:
  core::AtomicFile file_;
  std::unique_ptr<plstream> pls_;
};

// PLplot's text escape character is '#': a literal one is written "##".
std::string EscapeText(const std::string& text);

}  // namespace wg::plot
