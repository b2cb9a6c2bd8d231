#include "render/tool_force_plot.h"

#include "render/plot.h"

namespace wg::render {

void SaveToolForcePlot(const std::vector<double>& t, const std::vector<core::Wrench>& estimated,
                       const std::vector<core::Wrench>& measured,
                       const std::vector<std::pair<double, std::string>>& events,
                       const std::string& path) {
  LinePlot p;
  p.title = "Force on the tool in E: from joint torques (solid), wrist F/T sensor (dashed)";
  p.x_label = "t [s]";
  p.y_label = "F [N]";
  const int colours[3][3] = {{220, 50, 50}, {40, 160, 40}, {40, 80, 220}};
  for (int c = 0; c < 3; ++c) {
    PlotSeries est{
        std::string("est f") + "xyz" [c], {}, colours[c][2], colours[c][1], colours[c][0], false};
    PlotSeries tru{
        std::string("F/T f") + "xyz" [c], {}, colours[c][2], colours[c][1], colours[c][0], true};
    for (const core::Wrench& w : estimated) est.y.push_back(w(c));
    for (const core::Wrench& w : measured) tru.y.push_back(w(c));
    p.series.push_back(est);
    p.series.push_back(tru);
  }
  p.x = t;
  p.markers = events;
  SavePlot(p, path);
}

}  // namespace wg::render
