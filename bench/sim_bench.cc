// Simulation and rendering speed of the default scenario:
// real-time factor of physics + controllers headless, and 640x480 render frames/s with and
// without shadows, and a renderer's start-up. Run: build/bench/sim_bench
#include <benchmark/benchmark.h>

#include "core/scenario.h"
#include "render/scene_renderer.h"
#include "sim/simulation.h"

namespace {

const wg::core::Scenario& Default() {
  static const auto s = wg::core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
  return s;
}

// One simulated second per iteration; the counter is the real-time factor.
void BM_StepDefaultScenario(benchmark::State& state) {
  wg::sim::Simulation sim(Default());
  for (auto _ : state) sim.StepFor(1.0);
  state.counters["real_time_factor"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StepDefaultScenario)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

// Physics plus a 30 frames/s video render: the real-time factor with video.
void BM_StepWithVideoFrames(benchmark::State& state) {
  wg::sim::Simulation sim(Default());
  wg::render::SceneRenderer renderer(sim.model(), 640, 480);
  for (auto _ : state) {
    for (int f = 0; f < 30; ++f) {
      benchmark::DoNotOptimize(renderer.Render(sim.data(), "overview_cam"));
      sim.StepFor(1.0 / 30);
    }
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StepWithVideoFrames)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

void BM_Render640x480(benchmark::State& state) {
  wg::sim::Simulation sim(Default());
  wg::render::SceneRenderer renderer(sim.model(), 640, 480);
  wg::render::RenderOptions o;
  o.shadows = state.range(0) != 0;
  for (auto _ : state) benchmark::DoNotOptimize(renderer.Render(sim.data(), "scene_cam", o));
  state.counters["frames_per_s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(o.shadows ? "shadows" : "no shadows");
}
BENCHMARK(BM_Render640x480)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)
    ->UseRealTime();

// A renderer's start (OSMesa context, MuJoCo's GL context, the textures) and its first frame,
// with the mipmaps made on the CPU (what every command does) or by glGenerateMipmap.
void BM_RendererStartup(benchmark::State& state) {
  wg::sim::Simulation sim(Default());
  const auto mipmaps = state.range(0) ? wg::render::Mipmaps::kGl : wg::render::Mipmaps::kCpu;
  for (auto _ : state) {
    wg::render::SceneRenderer renderer(sim.model(), 640, 480, mipmaps);
    benchmark::DoNotOptimize(renderer.Render(sim.data(), "scene_cam"));
  }
  state.SetLabel(state.range(0) ? "mipmaps by glGenerateMipmap" : "mipmaps on the CPU");
}
BENCHMARK(BM_RendererStartup)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
