#include "render/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "core/atomic_file.h"

namespace wg::render {
namespace {
// a "nice" tick step (1, 2 or 5 x 10^k) giving about n ticks over span
double TickStep(double span, int n) {
  const double raw = span / std::max(1, n);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}
}  // namespace

void SavePlot(const LinePlot& plot, const std::string& path, int width, int height) {
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 80, right = 170, top = 40, bottom = 60;
  const cv::Rect area(left, top, width - left - right, height - top - bottom);
  double x0 = plot.x.empty() ? 0 : plot.x.front(), x1 = plot.x.empty() ? 1 : plot.x.back();
  double y0 = 1e300, y1 = -1e300;
  for (const auto& s : plot.series)
    for (double v : s.y)
      if (std::isfinite(v)) y0 = std::min(y0, v), y1 = std::max(y1, v);
  if (!(y1 > y0)) y0 -= 1, y1 += 1;
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad, y1 += pad;
  if (!(x1 > x0)) x1 = x0 + 1;
  auto px = [&](double x) { return int(area.x + (x - x0) / (x1 - x0) * area.width); };
  auto py = [&](double y) {
    return int(area.y + area.height - (y - y0) / (y1 - y0) * area.height);
  };
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  char buf[64];
  // grid and ticks
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = axis ? y0 : x0, hi = axis ? y1 : x1, step = TickStep(hi - lo, axis ? 6 : 10);
    for (double v = std::ceil(lo / step) * step; v <= hi; v += step) {
      std::snprintf(buf, sizeof(buf), "%g", std::abs(v) < 1e-12 ? 0.0 : v);
      if (axis) {
        cv::line(img, {area.x, py(v)}, {area.x + area.width, py(v)}, cv::Scalar(230, 230, 230));
        cv::putText(img, buf, {8, py(v) + 5}, font, 0.45, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
      } else {
        cv::line(img, {px(v), area.y}, {px(v), area.y + area.height}, cv::Scalar(230, 230, 230));
        cv::putText(img, buf, {px(v) - 10, area.y + area.height + 20}, font, 0.45,
                    cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
      }
    }
  }
  if (y0 < 0 && y1 > 0)
    cv::line(img, {area.x, py(0)}, {area.x + area.width, py(0)}, cv::Scalar(150, 150, 150));
  cv::rectangle(img, area, cv::Scalar(0, 0, 0));
  for (const auto& [x, label] : plot.markers) {
    if (x < x0 || x > x1) continue;
    cv::line(img, {px(x), area.y}, {px(x), area.y + area.height}, cv::Scalar(180, 120, 0), 1,
             cv::LINE_AA);
    cv::putText(img, label, {px(x) + 3, area.y + 14}, font, 0.4, cv::Scalar(180, 120, 0), 1,
                cv::LINE_AA);
  }
  int legend_y = top + 10;
  for (const auto& s : plot.series) {
    const cv::Scalar colour(s.b, s.g, s.r);
    for (size_t i = 1; i < std::min(s.y.size(), plot.x.size()); ++i) {
      if (s.dashed && (i / 8) % 2) continue;
      if (!std::isfinite(s.y[i - 1]) || !std::isfinite(s.y[i])) continue;
      cv::line(img, {px(plot.x[i - 1]), py(s.y[i - 1])}, {px(plot.x[i]), py(s.y[i])}, colour, 2,
               cv::LINE_AA);
    }
    cv::line(img, {width - right + 15, legend_y}, {width - right + 45, legend_y}, colour, 2,
             cv::LINE_AA);
    cv::putText(img, s.label, {width - right + 50, legend_y + 5}, font, 0.45, cv::Scalar(0, 0, 0),
                1, cv::LINE_AA);
    legend_y += 22;
  }
  cv::putText(img, plot.title, {left, 25}, font, 0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, plot.x_label, {area.x + area.width / 2 - 20, height - 15}, font, 0.5,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, plot.y_label, {8, top - 8}, font, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  core::AtomicFile file(path, "plot");
  if (!cv::imwrite(file.temp_path(), img)) throw std::runtime_error("cannot write plot " + path);
  file.Commit();
}

}  // namespace wg::render
