#include "plot/tool_force_plot.h"

#include "plot/figure.h"

namespace wg::plot {

void SaveToolForcePlot(const std::vector<double>& t, const std::vector<core::Wrench>& estimated,
                       const std::vector<core::Wrench>& measured,
                       const std::vector<std::pair<double, std::string>>& events,
                       const std::string& path, const std::string& source) {
  LineChart c;
  c.title = "Force on the tool in E: from joint torques (solid), wrist F/T sensor (dashed)";
  c.x_label = "t [s]";
  c.y_label = "F [N]";
  const int colour[3] = {1, 2, 0};  // x vermilion, y bluish green, z blue
  for (int axis = 0; axis < 3; ++axis) {
    const std::string name = std::string("f") + "xyz"[axis];
    Series est{"est " + name, t, {}, Series::kLine, colour[axis]};
    Series ft{"F/T " + name, t, {}, Series::kDashed, colour[axis]};
    for (const core::Wrench& w : estimated) est.y.push_back(w(axis));
    for (const core::Wrench& w : measured) ft.y.push_back(w(axis));
    c.series.push_back(std::move(est));
    c.series.push_back(std::move(ft));
  }
  if (!t.empty()) c.x_range = Range{t.front(), t.back() > t.front() ? t.back() : t.front() + 1};
  for (const auto& [time, name] : events) c.markers.push_back({time, name});
  Figure fig(path, 1200, 600, source);
  fig.Draw({0.08, 0.98, 0.13, 0.93}, c);
  fig.Commit();
}

}  // namespace wg::plot
