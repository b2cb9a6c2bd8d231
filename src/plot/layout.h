// The pure geometry of a line chart, apart from drawing so it can be tested without a page:
// staggering marker labels into rows, the points a series can show on its axes, axis ranges and
// an estimate of a text's width.
#pragma once

#include <string>
#include <vector>

namespace wg::plot {

// Rows for the labels of markers at `position[i]` whose labels span [position[i], position[i] +
// width[i]] (one unit for both; the width includes any space between the line and the text), row
// 0 nearest the chart, each label joined to its marker by a leader through the rows below it.
// Taken from right to left, each label goes into the lowest row where it clears the labels already
// there by `min_gap` and covers no leader of a label in a higher row; since the labels already
// placed lie to its right, its own leader then crosses no label either. So labels closer than
// their widths stagger, and neither labels nor leaders overlap. Precondition: position.size() ==
// width.size(), widths >= 0.
std::vector<int> StaggerLabels(const std::vector<double>& position,
                               const std::vector<double>& width, double min_gap);

// The points of a series that can be drawn, in axis units (log10 of the value on a log axis), as
// runs of consecutive drawable points: a line is broken where a point is left out.
struct ShownPoints {
  std::vector<std::vector<double>> x, y;  // x[run][k], y[run][k]
  int not_positive = 0;                   // left out: <= 0 on a log axis
  int not_finite = 0;                     // left out: NaN or infinite
};
// Precondition: x.size() == y.size().
ShownPoints ShowablePoints(const std::vector<double>& x, const std::vector<double>& y, bool log_x,
                           bool log_y);

// The legend's text: the label, and how many points could not be shown and why, e.g.
// "k* (3 not shown: <= 0)".
std::string LegendLabel(const std::string& label, const ShownPoints& shown);

struct AxisRange {
  double lo = 0, hi = 1;
};
// The span of `values` (axis units) with 5 % margins; a single value or none gets a span of 1
// around it (around 0 for none).
AxisRange PaddedRange(const std::vector<double>& values);

// A tick step of 1, 2 or 5 times a power of ten, the smallest that puts at most `max_ticks` ticks
// on `span` (> 0); max_ticks below 1 counts as 1.
double NiceStep(double span, int max_ticks);

// An estimate of the width of `text` in the units of `char_height` (the height of a capital
// letter), for proportional sans-serif text: counts UTF-8 code points, not bytes, and errs wide so
// that labels placed with it do not touch.
double TextWidth(const std::string& text, double char_height);

}  // namespace wg::plot
