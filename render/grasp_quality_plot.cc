#include "render/grasp_quality_plot.h"

#include <algorithm>
#include <cmath>

#include "image_io/png.h"
#include "render/scene_renderer.h"
#include "sim/grasp_generator.h"

namespace wg::render {

void WriteGraspQualityPlot(const core::ObjectSpec& object, const std::vector<Eigen::Vector3d>& p_OE,
                           const std::vector<double>& M, double m_best, int width, int height,
                           const std::string& path) {
  std::vector<sim::PlotSphere> spheres;
  for (size_t i = 0; i < p_OE.size(); ++i) {
    const double r = m_best > 0 && std::isfinite(m_best) ? std::clamp(M[i] / m_best, 0.0, 1.0) : 0;
    sim::PlotSphere s;
    s.p_O = p_OE[i];
    // radius and colour by M / M_best: small blue (weak) to large red (best)
    s.radius = 0.002 + 0.010 * r;
    s.rgba << r, 0.2, 1 - r, 1;
    spheres.push_back(s);
  }
  sim::ModelPtr model =
      sim::ComposeGraspPlotModel(object, spheres, Eigen::Vector3d(1, -1.3, 0.9), width, height);
  sim::DataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  SceneRenderer renderer(model.get(), width, height);
  RenderOptions ro;
  ro.overlay = "M / M_best: sphere size and colour (blue 0 .. red 1)";
  image_io::WritePng(renderer.Render(data.get(), "plot_cam", ro), path, "--plot");
}

}  // namespace wg::render
