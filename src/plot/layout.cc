#include "plot/layout.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

namespace wg::plot {

std::vector<int> StaggerLabels(const std::vector<double>& position,
                               const std::vector<double>& width, double min_gap) {
  assert(position.size() == width.size());
  std::vector<int> order(position.size());
  std::iota(order.begin(), order.end(), 0);
  // right to left; of equal positions the first label is placed first, so it ends up lowest
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return position[a] > position[b]; });
  std::vector<int> row(position.size(), -1);
  std::vector<double> row_start;  // the left end of the leftmost label placed in each row
  for (size_t k = 0; k < order.size(); ++k) {
    const int i = order[k];
    const double right = position[i] + width[i] + min_gap;
    int r = 0;
    const auto blocked = [&](int candidate) {
      if (candidate < int(row_start.size()) && row_start[candidate] < right) return true;
      for (size_t q = 0; q < k; ++q) {  // a leader of a higher row through this label's span
        const int j = order[q];
        if (row[j] > candidate && position[j] >= position[i] && position[j] < right) return true;
      }
      return false;
    };
    while (blocked(r)) ++r;
    if (r == int(row_start.size())) row_start.push_back(0);
    row_start[r] = position[i];
    row[i] = r;
  }
  return row;
}

ShownPoints ShowablePoints(const std::vector<double>& x, const std::vector<double>& y, bool log_x,
                           bool log_y) {
  assert(x.size() == y.size());
  ShownPoints s;
  bool in_run = false;
  for (size_t i = 0; i < x.size(); ++i) {
    const bool finite = std::isfinite(x[i]) && std::isfinite(y[i]);
    const bool positive = (!log_x || x[i] > 0) && (!log_y || y[i] > 0);
    if (!finite) ++s.not_finite;
    if (finite && !positive) ++s.not_positive;
    if (!finite || !positive) {
      in_run = false;
      continue;
    }
    if (!in_run) s.x.emplace_back(), s.y.emplace_back();
    in_run = true;
    s.x.back().push_back(log_x ? std::log10(x[i]) : x[i]);
    s.y.back().push_back(log_y ? std::log10(y[i]) : y[i]);
  }
  return s;
}

std::string LegendLabel(const std::string& label, const ShownPoints& shown) {
  std::string reasons;
  const auto add = [&](int n, const char* why) {
    if (n == 0) return;
    reasons += (reasons.empty() ? "" : ", ") + std::to_string(n) + " not shown: " + why;
  };
  add(shown.not_positive, "<= 0");
  add(shown.not_finite, "not finite");
  return reasons.empty() ? label : label + " (" + reasons + ")";
}

AxisRange PaddedRange(const std::vector<double>& values) {
  if (values.empty()) return {-0.5, 0.5};
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  if (!(*hi > *lo)) return {*lo - 0.5, *lo + 0.5};
  const double margin = 0.05 * (*hi - *lo);
  return {*lo - margin, *hi + margin};
}

double NiceStep(double span, int max_ticks) {
  const double raw = span / std::max(1, max_ticks);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw * (1 - 1e-12)) return m * decade;
  return 10 * decade;
}

double TextWidth(const std::string& text, double char_height) {
  int code_points = 0;
  for (const char c : text) code_points += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  // measured on PLplot's cairo driver: mixed text is about 0.66 character heights a glyph
  return 0.72 * char_height * code_points;
}

}  // namespace wg::plot
