// wrenchgrasp render: one offscreen image of a scenario's initial state from a camera.
#include <spdlog/spdlog.h>

#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/flags.h"
#include "core/error.h"
#include "core/scenario.h"
#include "image_io/png.h"
#include "render/scene_renderer.h"
#include "sim/simulation.h"

namespace wg::app {
namespace {
struct RenderCmdOptions {
  std::string scenario, camera, out;
  int width = 0, height = 0;
  bool shadows = false;
};

int RunRender(const RenderCmdOptions& o) {
  const core::Scenario scenario = core::LoadScenario(o.scenario);
  sim::Simulation sim(scenario);
  const std::string camera = o.camera.empty() ? scenario.camera.name : o.camera;
  if (!sim.HasCamera(camera))
    throw core::InputError("--camera", "", "the model has no camera named " + camera);
  const int w = o.width > 0 ? o.width : scenario.camera.width;
  const int h = o.height > 0 ? o.height : scenario.camera.height;
  render::SceneRenderer renderer(sim.model(), w, h);
  render::RenderOptions ro;
  ro.shadows = o.shadows;
  image_io::WritePng(renderer.Render(sim.data(), camera, ro), o.out, "--out");
  std::cout << "wrote " << o.out << " (" << w << "x" << h << ", camera " << camera << ")\n";
  return 0;
}
}  // namespace

void RegisterRender(CLI::App& root, Registry& registry) {
  auto o = std::make_shared<RenderCmdOptions>();
  CLI::App* sub =
      root.add_subcommand("render", "Render a scenario's initial state from a camera to a PNG.");
  sub->add_option("scenario", o->scenario, "Scenario file (YAML)")->required();
  sub->add_option("--camera", o->camera, "Camera name (default: the scenario's camera)");
  sub->add_option("--out", o->out, "Output PNG")->required()->check(OutputFile({".png"}));
  sub->add_option("--width", o->width, "Image width (default: the scenario camera's)")
      ->check(IntegerIn(16, kMaxImageWidth));
  sub->add_option("--height", o->height, "Image height")->check(IntegerIn(16, kMaxImageHeight));
  sub->add_flag("--shadows", o->shadows, "Render shadows");
  registry.emplace_back(sub, [o] { return RunRender(*o); });
}

}  // namespace wg::app
