// wrenchgrasp sim: runs a scenario passively (arm holding q0 in joint impedance, hand at hand_q0,
// objects resting), optionally writing a video from a camera and the composed model.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/commands.h"
#include "core/error.h"
#include "core/scenario.h"
#include "render/scene_renderer.h"
#include "render/video_writer.h"
#include "sim/simulation.h"

namespace wg::app {
namespace {

struct SimOptions {
  std::string scenario;
  double duration = 5.0;
  std::string video;
  std::string video_camera;
  double fps = 30;
  int width = 640, height = 480;
  bool shadows = false;
  std::string save_model;
  bool json = false;
};

int RunSim(const SimOptions& o) {
  const core::Scenario scenario = core::LoadScenario(o.scenario);
  if (!(o.duration > 0)) throw core::InputError("--duration", "", "must be positive");
  if (!(o.fps > 0 && o.fps <= 1000)) throw core::InputError("--fps", "", "must be within (0, 1000]");
  sim::Simulation sim(scenario);
  if (!o.save_model.empty()) {
    sim::SaveComposedScene(sim.composed(), o.save_model);
    spdlog::info("saved the composed model to {}", o.save_model);
  }
  std::unique_ptr<render::SceneRenderer> renderer;
  std::unique_ptr<render::VideoWriter> video;
  const std::string camera = o.video_camera.empty() ? scenario.camera.name : o.video_camera;
  if (!o.video.empty()) {
    if (mj_name2id(sim.model(), mjOBJ_CAMERA, camera.c_str()) < 0)
      throw core::InputError("--video-camera", "", "the model has no camera named " + camera);
    renderer = std::make_unique<render::SceneRenderer>(sim.model(), o.width, o.height);
    video = std::make_unique<render::VideoWriter>(o.video, o.width, o.height, o.fps);
  }
  std::vector<core::Pose> object_start;
  for (const auto& obj : scenario.objects) object_start.push_back(sim.ObjectPose(obj.name));

  const long steps = std::lround(o.duration / sim.timestep());
  const long frames = std::lround(o.duration * o.fps);
  long next_frame = 0;
  double max_joint_error = 0;
  double physics_seconds = 0;
  const auto wall_start = std::chrono::steady_clock::now();
  for (long i = 0; i < steps; ++i) {
    if (video && next_frame < frames && sim.time() + 1e-9 >= next_frame / o.fps) {
      render::RenderOptions ro;
      ro.shadows = o.shadows;
      char text[64];
      std::snprintf(text, sizeof(text), "t = %.2f s", sim.time());
      ro.overlay = text;
      video->Write(renderer->Render(sim.data(), camera, ro));
      ++next_frame;
    }
    const auto t0 = std::chrono::steady_clock::now();
    sim.Step();
    physics_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    max_joint_error = std::max(max_joint_error, (sim.arm_state().q - scenario.robot.q0).cwiseAbs().maxCoeff());
  }
  if (video) video->Close();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  nlohmann::json report;
  report["scenario"] = scenario.name;
  report["duration"] = o.duration;
  report["steps"] = steps;
  report["wall_seconds"] = wall;
  report["real_time_factor"] = o.duration / wall;
  report["physics_real_time_factor"] = o.duration / physics_seconds;
  report["max_arm_joint_error_rad"] = max_joint_error;
  if (video) {
    report["video"] = o.video;
    report["video_frames"] = video->frames();
  }
  for (size_t k = 0; k < scenario.objects.size(); ++k) {
    const auto err = core::ComparePoses(object_start[k], sim.ObjectPose(scenario.objects[k].name));
    report["objects"][scenario.objects[k].name] = {{"drift_m", err.position},
                                                   {"drift_deg", err.rotation * 180 / M_PI}};
  }
  if (o.json) {
    std::cout << report.dump(2) << std::endl;
  } else {
    std::cout << "scenario " << scenario.name << ": " << o.duration << " s simulated in " << wall
              << " s wall (" << report["real_time_factor"].get<double>() << "x real time; physics alone "
              << report["physics_real_time_factor"].get<double>() << "x)\n"
              << "arm: largest joint deviation from q0 " << max_joint_error * 1e3 << " mrad\n";
    for (const auto& obj : scenario.objects)
      std::cout << "object " << obj.name << ": drift " << report["objects"][obj.name]["drift_m"].get<double>() * 1e3
                << " mm, " << report["objects"][obj.name]["drift_deg"].get<double>() << " deg\n";
    if (video) std::cout << "video: " << o.video << " (" << video->frames() << " frames)\n";
  }
  return 0;
}

}  // namespace

void RegisterSim(CLI::App& root, Registry& registry) {
  auto o = std::make_shared<SimOptions>();
  CLI::App* sub = root.add_subcommand(
      "sim", "Run a scenario's simulation without planning: the arm holds q0 in joint impedance, the hand "
             "holds hand_q0, objects rest; optionally write a video and the composed MuJoCo model.");
  sub->add_option("scenario", o->scenario, "Scenario file (YAML)")->required();
  sub->add_option("--duration", o->duration, "Simulated seconds")->capture_default_str();
  sub->add_option("--video", o->video, "Write an H.264 MP4 of the run");
  sub->add_option("--video-camera", o->video_camera, "Camera of the video (default: the scenario's camera)");
  sub->add_option("--fps", o->fps, "Video frames per simulated second")->capture_default_str();
  sub->add_option("--width", o->width, "Video width")->capture_default_str();
  sub->add_option("--height", o->height, "Video height")->capture_default_str();
  sub->add_flag("--shadows", o->shadows, "Render shadows (slower)");
  sub->add_option("--save-model", o->save_model, "Save the composed MJCF (and its textures beside it)");
  sub->add_flag("--json", o->json, "Print the run summary as one JSON document on stdout");
  registry.emplace_back(sub, [o] { return RunSim(*o); });
}

}  // namespace wg::app
