// Perception benchmark: (1) localisation error of B_env over a sweep of the default cuboid's yaw
// and distance from the camera, printed as a table before (2) the timings per 640x480 frame of the
// render, the detection (+ pose estimation) at quad_decimate 1, 1.5 and 2, and both together.
// The last argument --timings-only leaves out (1).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "core/scenario.h"
#include "perception/environment_model.h"
#include "perception/pose_information.h"
#include "render/camera_receptor.h"
#include "sim/simulation.h"

namespace {

using namespace wg;
constexpr double kDeg = M_PI / 180.0;

struct Fixture {
  core::Scenario scenario = core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
  sim::Simulation sim{scenario};
};
Fixture& Shared() {
  static Fixture f;
  return f;
}

// The box stands on the table at points along the table-plane projection of the camera's view
// direction, at every 15 deg of yaw; errors by camera distance.
void LocalisationSweep(double noise, float quad_decimate) {
  Fixture& f = Shared();
  render::CameraReceptorConfig config;
  config.noise_sigma = noise;
  config.detector.quad_decimate = quad_decimate;
  render::CameraReceptor receptor(f.sim.model(), f.scenario, config);
  const core::Pose X_WC = receptor.CameraPose(f.sim.data());
  const Eigen::Vector3d p0 = f.scenario.objects[0].X_WO.translation();
  Eigen::Vector3d dir = p0 - X_WC.translation();
  dir.z() = 0;
  dir.normalize();
  std::printf("localisation sweep, noise sigma %.1f, quad_decimate %.1f: 24 yaws per distance\n",
              noise, quad_decimate);
  std::printf("%8s %6s %10s %10s %10s %10s %8s %8s\n", "dist[m]", "loc", "mean[mm]", "max[mm]",
              "mean[deg]", "max[deg]", "markers", "nees/6");
  for (double s : {-0.25, -0.15, -0.05, 0.05, 0.12}) {
    int localised = 0, n = 0, used = 0;
    double sum_p = 0, max_p = 0, sum_r = 0, max_r = 0, dist = 0, sum_nees = 0;
    for (int k = 0; k < 24; ++k) {
      core::Pose X_WO = core::Pose::Identity();
      X_WO.linear() = core::RotationFromRpy(0, 0, (15.0 * k + 3) * kDeg);
      X_WO.translation() = p0 + s * dir;
      f.sim.SetObjectPose(f.scenario.objects[0].name, X_WO);
      const render::CameraFrame frame = receptor.Sense(f.sim.data());
      const perception::EnvironmentModel env =
          perception::EstimateEnvironment(f.scenario.objects, frame.scan.markers);
      const perception::ObjectEstimate& e = env.objects[0];
      dist = (X_WO.translation() - X_WC.translation()).norm();
      ++n;
      if (!e.localised()) continue;
      ++localised;
      used += int(e.UsedIds().size());
      const core::PoseError err = core::ComparePoses(e.X_WO, X_WO);
      const perception::PoseTangent d = perception::PoseDifference(e.X_WO, X_WO);
      sum_nees += d.dot(e.information * d) / 6;
      sum_p += err.position;
      sum_r += err.rotation;
      max_p = std::max(max_p, err.position);
      max_r = std::max(max_r, err.rotation);
    }
    const int d = std::max(localised, 1);
    std::printf("%8.3f %3d/%2d %10.3f %10.3f %10.3f %10.3f %8.2f %8.2f\n", dist, localised, n,
                sum_p / d * 1e3, max_p * 1e3, sum_r / d / kDeg, max_r / kDeg, double(used) / d,
                sum_nees / d);
  }
  f.sim.SetObjectPose(f.scenario.objects[0].name, f.scenario.objects[0].X_WO);
}

void BM_Render(benchmark::State& state) {
  Fixture& f = Shared();
  render::SceneRenderer renderer(f.sim.model(), f.scenario.camera.width, f.scenario.camera.height);
  for (auto _ : state)
    benchmark::DoNotOptimize(renderer.Render(f.sim.data(), f.scenario.camera.name));
}
BENCHMARK(BM_Render)->Unit(benchmark::kMillisecond);

void BM_DetectAndEstimate(benchmark::State& state) {
  Fixture& f = Shared();
  render::CameraReceptor receptor(f.sim.model(), f.scenario);
  const render::CameraFrame frame = receptor.Sense(f.sim.data());
  perception::DetectorConfig config;
  config.quad_decimate = float(state.range(0)) / 10;  // the argument is 10 x the factor
  perception::TagDetector detector(config);
  const perception::TagSizes sizes = perception::TagSizesOf(f.scenario.objects);
  std::size_t found = 0;
  for (auto _ : state) {
    const auto dets = detector.Detect(frame.image);
    const auto scan = perception::EstimateMarkerPoses(dets, sizes, frame.intrinsics, frame.X_WC);
    found = scan.markers.size();
    benchmark::DoNotOptimize(scan);
  }
  state.counters["markers"] = double(found);
}
BENCHMARK(BM_DetectAndEstimate)->Arg(10)->Arg(15)->Arg(20)->Unit(benchmark::kMillisecond);

void BM_SenseAndLocalise(benchmark::State& state) {
  Fixture& f = Shared();
  render::CameraReceptor receptor(f.sim.model(), f.scenario);
  double render_ms = 0, detect_ms = 0;
  for (auto _ : state) {
    const render::CameraFrame frame = receptor.Sense(f.sim.data());
    benchmark::DoNotOptimize(
        perception::EstimateEnvironment(f.scenario.objects, frame.scan.markers));
    render_ms += frame.render_ms;
    detect_ms += frame.detect_ms;
  }
  state.counters["render_ms"] = render_ms / double(state.iterations());
  state.counters["detect_ms"] = detect_ms / double(state.iterations());
}
BENCHMARK(BM_SenseAndLocalise)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  // --timings-only: the timings without the sweeps before them (a minute of the run)
  const bool sweeps = !(argc > 1 && std::string(argv[argc - 1]) == "--timings-only");
  if (!sweeps) --argc;
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (sweeps) {
    for (float quad_decimate : {1.0f, 1.5f, 2.0f}) {
      LocalisationSweep(0.0, quad_decimate);
      LocalisationSweep(3.0, quad_decimate);
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
