// wrenchgrasp perceive: one frame of the virtual receptor r_cam and the environment model B_env on
// a scenario's initial state, compared with the simulator's ground truth.
#include <spdlog/spdlog.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>

#include "app/commands.h"
#include "app/flags.h"
#include "core/error.h"
#include "core/scenario.h"
#include "image_io/png.h"
#include "perception/environment_model.h"
#include "render/camera_receptor.h"
#include "sim/simulation.h"

namespace wg::app {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

struct PerceiveOptions {
  std::string scenario, image;
  bool json = false;
  double noise = 0;
  std::optional<std::uint64_t> seed;
  float decimate = perception::DetectorConfig().quad_decimate;
  float search_decimate = perception::DetectorConfig().search_decimate;
};

nlohmann::json PoseJson(const core::Pose& X) {
  const core::Vector7 v = core::Vector7FromPose(X);
  return nlohmann::json(std::vector<double>(v.data(), v.data() + 7));
}

// The scenario object carrying marker `id` and the marker's spec; nullptr when none does.
const core::ObjectSpec* OwnerOf(const core::Scenario& s, int id, const core::MarkerSpec** marker) {
  for (const auto& o : s.objects)
    for (const auto& m : o.markers)
      if (m.id == id) {
        *marker = &m;
        return &o;
      }
  return nullptr;
}

// Detections (quad outline, id) and the estimated object frames (x red, y green, z blue, 5 cm),
// drawn by OpenCV onto a copy of the RGB frame (so colours are cv::Scalar(r, g, b)).
void DrawImage(const render::CameraFrame& frame, const perception::EnvironmentModel& env,
               const std::string& path) {
  core::Image picture = frame.image;
  cv::Mat rgb(picture.height, picture.width, CV_8UC3, picture.data.data());
  auto pt = [](const Eigen::Vector2d& p) { return cv::Point2d(p.x(), p.y()); };
  auto draw_quad = [&](const perception::TagDetection& d, const cv::Scalar& colour) {
    for (int i = 0; i < 4; ++i)
      cv::line(rgb, pt(d.corners[i]), pt(d.corners[(i + 1) % 4]), colour, 1, cv::LINE_AA);
    cv::putText(rgb, std::to_string(d.id), pt(d.center) + cv::Point2d(-6, 4),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1, cv::LINE_AA);
  };
  for (const auto& m : frame.scan.markers) draw_quad(m.detection, cv::Scalar(255, 220, 0));
  for (const auto& d : frame.scan.unknown) draw_quad(d, cv::Scalar(128, 128, 128));
  for (const auto& o : env.objects) {
    if (!o.localised()) continue;
    Eigen::Vector2d origin;
    if (!perception::ProjectWorldPoint(frame.intrinsics, frame.X_WC, o.X_WO.translation(), &origin))
      continue;
    const cv::Scalar colours[3] = {cv::Scalar(255, 0, 0), cv::Scalar(0, 200, 0),
                                   cv::Scalar(0, 0, 255)};
    for (int a = 0; a < 3; ++a) {
      Eigen::Vector2d tip;
      if (perception::ProjectWorldPoint(frame.intrinsics, frame.X_WC,
                                        o.X_WO * Eigen::Vector3d(0.05 * Eigen::Vector3d::Unit(a)),
                                        &tip))
        cv::arrowedLine(rgb, pt(origin), pt(tip), colours[a], 2, cv::LINE_AA, 0, 0.15);
    }
    cv::putText(rgb, o.name, pt(origin) + cv::Point2d(8, -8), cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  image_io::WritePng(picture, path, "--image");
}

int RunPerceive(const PerceiveOptions& o) {
  if (o.noise < 0) throw core::InputError("--noise", "", "must be >= 0");
  const core::Scenario scenario = core::LoadScenario(o.scenario);
  sim::Simulation sim(scenario);
  render::CameraReceptorConfig config;
  config.noise_sigma = o.noise;
  config.seed = o.seed ? *o.seed : std::uint64_t(scenario.seed);
  config.detector.quad_decimate = o.decimate;
  config.detector.search_decimate = o.search_decimate;
  render::CameraReceptor receptor(sim.model(), scenario, config);
  const render::CameraFrame frame = receptor.Sense(sim.data());
  const perception::EnvironmentModel env =
      perception::EstimateEnvironment(scenario.objects, frame.scan.markers);

  nlohmann::json doc;
  doc["scenario"] = scenario.name;
  const core::CameraIntrinsics& k = frame.intrinsics;
  doc["camera"] = {{"name", receptor.camera()},
                   {"width", k.width},
                   {"height", k.height},
                   {"fx", k.fx},
                   {"fy", k.fy},
                   {"cx", k.cx},
                   {"cy", k.cy},
                   {"X_WC", PoseJson(frame.X_WC)}};
  doc["noise"] = {{"sigma", config.noise_sigma}, {"seed", config.seed}};
  doc["markers"] = nlohmann::json::array();
  for (const auto& m : frame.scan.markers) {
    nlohmann::json j = {{"id", m.id},
                        {"size", m.size},
                        {"X_WM", PoseJson(m.X_WM)},
                        {"decision_margin", m.decision_margin},
                        {"hamming", m.hamming},
                        {"viewing_angle_deg", m.viewing_angle * kRadToDeg},
                        {"reprojection_error_px", m.reprojection_error},
                        {"object_space_error", m.object_space_error}};
    const core::MarkerSpec* spec = nullptr;
    if (const core::ObjectSpec* owner = OwnerOf(scenario, m.id, &spec)) {
      const core::Pose X_WM_true = sim.ObjectPose(owner->name) * spec->X_OM;
      const core::PoseError e = core::ComparePoses(m.X_WM, X_WM_true);
      j["object"] = owner->name;
      j["true_X_WM"] = PoseJson(X_WM_true);
      j["position_error_m"] = e.position;
      j["rotation_error_deg"] = e.rotation * kRadToDeg;
    }
    doc["markers"].push_back(j);
  }
  doc["unknown_tags"] = nlohmann::json::array();
  for (const auto& d : frame.scan.unknown) doc["unknown_tags"].push_back(d.id);
  doc["objects"] = nlohmann::json::array();
  bool all_localised = true;
  for (const auto& est : env.objects) {
    const core::Pose X_WO_true = sim.ObjectPose(est.name);
    nlohmann::json j = {
        {"name", est.name}, {"localised", est.localised()}, {"true_X_WO", PoseJson(X_WO_true)}};
    if (est.localised()) {
      const core::PoseError e = core::ComparePoses(est.X_WO, X_WO_true);
      j["X_WO"] = PoseJson(est.X_WO);
      j["position_error_m"] = e.position;
      j["rotation_error_deg"] = e.rotation * kRadToDeg;
    } else {
      all_localised = false;
      j["reason"] = est.status.reason;
    }
    j["markers_used"] = est.UsedIds();
    j["markers_rejected"] = nlohmann::json::array();
    for (const auto& u : est.markers)
      if (u.verdict != perception::MarkerVerdict::kUsed)
        j["markers_rejected"].push_back(
            {{"id", u.id}, {"verdict", perception::ToString(u.verdict)}, {"reason", u.reason}});
    doc["objects"].push_back(j);
  }
  doc["timings_ms"] = {{"render", frame.render_ms}, {"detection", frame.detect_ms}};
  if (!o.image.empty()) {
    DrawImage(frame, env, o.image);
    doc["image"] = o.image;
  }

  if (o.json) {
    std::cout << doc.dump(2) << "\n";
  } else {
    std::printf("camera %s %dx%d, fx %.1f, render %.1f ms, detection %.1f ms\n",
                receptor.camera().c_str(), k.width, k.height, k.fx, frame.render_ms,
                frame.detect_ms);
    for (const auto& m : doc["markers"]) {
      std::printf("marker %3d: margin %5.1f, view %5.1f deg", m["id"].get<int>(),
                  m["decision_margin"].get<double>(), m["viewing_angle_deg"].get<double>());
      if (m.contains("position_error_m"))
        std::printf(", error %.2f mm %.2f deg (%s)", m["position_error_m"].get<double>() * 1e3,
                    m["rotation_error_deg"].get<double>(), m["object"].get<std::string>().c_str());
      std::printf("\n");
    }
    for (const auto& est : env.objects) {
      if (est.localised()) {
        const core::PoseError e = core::ComparePoses(est.X_WO, sim.ObjectPose(est.name));
        std::printf("object %s: localised, error %.2f mm %.2f deg, markers used:", est.name.c_str(),
                    e.position * 1e3, e.rotation * kRadToDeg);
        for (int id : est.UsedIds()) std::printf(" %d", id);
        std::printf("\n");
      } else {
        std::printf("object %s: %s\n", est.name.c_str(), est.status.reason.c_str());
      }
      for (const auto& u : est.markers)
        if (u.verdict != perception::MarkerVerdict::kUsed)
          std::printf("  marker %d rejected: %s\n", u.id, u.reason.c_str());
    }
    if (!o.image.empty()) std::printf("wrote %s\n", o.image.c_str());
  }
  return all_localised ? 0 : 1;
}

}  // namespace

void RegisterPerceive(CLI::App& root, Registry& registry) {
  auto o = std::make_shared<PerceiveOptions>();
  CLI::App* sub = root.add_subcommand(
      "perceive",
      "Render the scenario's camera, detect the AprilTag markers and localise the objects (r_cam + "
      "B_env); compare with the true poses. Exit 1 when an object is not localised.");
  sub->add_option("scenario", o->scenario, "Scenario file (YAML)")->required();
  sub->add_flag("--json", o->json, "Print one JSON document on stdout");
  sub->add_option("--image", o->image,
                  "Write the camera image with detections and object frames (PNG)")
      ->check(OutputFile({".png"}));
  sub->add_option("--noise", o->noise, "Gaussian pixel noise sigma [grey levels] (default 0)")
      ->check(FiniteIn(0, 255));
  sub->add_option("--seed", o->seed, "Noise seed (default: the scenario's seed)")
      ->check(IntegerIn(0, kMaxSeed));
  sub->add_option("--decimate", o->decimate,
                  "libapriltag quad_decimate (default 1: full resolution; at most 8, beyond which "
                  "a 640 x 480 image has too few pixels left for a tag)")
      ->check(FiniteIn(1, 8));
  sub->add_option("--search-decimate", o->search_decimate,
                  "Search for tags on the image decimated by this factor, then find each one's "
                  "corners at --decimate in a window around it (default 2: half the time of one "
                  "full-resolution pass on the default camera; a tag too small for the search is "
                  "missed). At most --decimate: one pass at --decimate")
      ->check(FiniteIn(1, 8));
  registry.emplace_back(sub, [o] { return RunPerceive(*o); });
}

}  // namespace wg::app
