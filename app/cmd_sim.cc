// wrenchgrasp sim: runs a scenario's simulation without planning. Passively (the arm holds q0 in
// joint impedance, the hand holds hand_q0, objects rest), or open-loop through a plan file
// (--script) executed by the virtual effectors e_man and e_gr, with a CSV log and a force plot.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "agent/gripper_effector.h"
#include "agent/manipulator_effector.h"
#include "agent/plan_executor.h"
#include "app/commands.h"
#include "app/flags.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/plan.h"
#include "core/scenario.h"
#include "plot/tool_force_plot.h"
#include "render/video_recorder.h"
#include "sim/agent_hardware.h"
#include "sim/simulation.h"

namespace wg::app {
namespace {

struct SimOptions {
  std::string scenario;
  double duration = 5.0;
  bool duration_given = false;
  std::string script;
  double hold = 1.0;
  double max_time = 120.0;
  std::string video, video_camera, save_model, log, plot;
  double fps = 30, log_rate = 100;
  int width = 640, height = 480;
  bool shadows = false, json = false;
};

// Per-sample record for the log and the plot.
struct Sample {
  double t;
  Eigen::Matrix<double, 7, 1> q, q_d;
  double tracking_error;
  Eigen::Vector4d hand_q, pads;
  core::Wrench estimated, truth;
  core::Pose X_WO;
};

void WriteLog(const std::vector<Sample>& samples, const std::string& path) {
  std::ostringstream out;
  out << "t";
  for (int i = 0; i < 7; ++i) out << ",q" << i;
  for (int i = 0; i < 7; ++i) out << ",q_d" << i;
  out << ",tracking_error,hand_spread,hand_f1,hand_f2,hand_f3,pad_palm,pad_f1,pad_f2,pad_f3";
  for (const char* p : {"est", "true"})
    for (const char* c : {"fx", "fy", "fz", "tx", "ty", "tz"}) out << "," << p << "_" << c;
  out << ",obj_x,obj_y,obj_z,obj_qw,obj_qx,obj_qy,obj_qz\n";
  out.precision(7);
  for (const Sample& s : samples) {
    out << s.t;
    for (int i = 0; i < 7; ++i) out << "," << s.q(i);
    for (int i = 0; i < 7; ++i) out << "," << s.q_d(i);
    out << "," << s.tracking_error;
    for (int i = 0; i < 4; ++i) out << "," << s.hand_q(i);
    for (int i = 0; i < 4; ++i) out << "," << s.pads(i);
    for (int i = 0; i < 6; ++i) out << "," << s.estimated(i);
    for (int i = 0; i < 6; ++i) out << "," << s.truth(i);
    const core::Vector7 v = core::Vector7FromPose(s.X_WO);
    for (int i = 0; i < 7; ++i) out << "," << v(i);
    out << "\n";
  }
  core::WriteFileAtomically(path, out.str(), "--log");
}

void WritePlot(const std::vector<Sample>& samples,
               const std::vector<std::pair<double, std::string>>& events, const std::string& path) {
  std::vector<double> t;
  std::vector<core::Wrench> estimated, measured;
  for (const Sample& s : samples) {
    t.push_back(s.t);
    estimated.push_back(s.estimated);
    measured.push_back(s.truth);
  }
  plot::SaveToolForcePlot(t, estimated, measured, events, path);
}

int RunSim(const SimOptions& o) {
  const core::Scenario scenario = core::LoadScenario(o.scenario);
  if (o.duration_given && !(o.duration > 0))
    throw core::InputError("--duration", "", "must be positive");
  if (!(o.fps > 0 && o.fps <= 1000))
    throw core::InputError("--fps", "", "must be within (0, 1000]");
  std::optional<core::Plan> plan;
  if (!o.script.empty()) plan = core::LoadPlan(o.script);
  sim::Simulation sim(scenario);
  if (plan) sim.CheckPlanJointTargets(*plan, o.script);
  if (!o.save_model.empty()) {
    sim::SaveComposedScene(sim.composed(), o.save_model);
    spdlog::info("saved the composed model to {}", o.save_model);
  }
  std::unique_ptr<render::VideoRecorder> video;
  if (!o.video.empty())
    video = std::make_unique<render::VideoRecorder>(
        sim.mutable_model(), o.video,
        o.video_camera.empty() ? scenario.camera.name : o.video_camera, o.width, o.height, o.fps,
        render::VideoStyle{o.shadows, false});
  // the task object (or the first object) is the one logged and judged
  std::string object;
  if (scenario.task)
    object = scenario.task->object;
  else if (!scenario.objects.empty())
    object = scenario.objects[0].name;
  std::vector<core::Pose> object_start;
  for (const auto& obj : scenario.objects) object_start.push_back(sim.ObjectPose(obj.name));

  // the virtual effectors drive the simulated hardware when a plan is given
  sim::SimArm arm(sim);
  sim::SimHand hand(sim);
  agent::ManipulatorEffector e_man(arm);
  agent::GripperEffector e_gr(hand);
  agent::PlanExecutor executor(e_man, e_gr);
  if (plan) executor.Start(*plan, sim.time());

  std::vector<Sample> samples;
  std::vector<std::pair<double, std::string>> events;
  const double dt = sim.timestep();
  const long log_every = std::max(1L, std::lround(1.0 / (o.log_rate * dt)));
  long step = 0;
  double end_time = plan ? (o.duration_given ? o.duration : o.max_time) : o.duration;
  double max_joint_error = 0;
  int last_action = -1;
  std::optional<core::Pose> X_EO_grasp;
  double physics_seconds = 0;
  const auto wall_start = std::chrono::steady_clock::now();
  agent::ExecutionStatus exec;
  while (sim.time() < end_time - 1e-9) {
    if (plan) {
      exec = executor.Step(sim.time());
      if (exec.action != last_action && exec.action >= 0 &&
          exec.state == agent::ExecutionState::kRunning) {
        last_action = exec.action;
        events.push_back({sim.time(), core::ActionName(plan->actions[exec.action])});
      }
      if (executor.grasp() && !X_EO_grasp && !object.empty())
        X_EO_grasp = sim.arm_state().X_WE.inverse() * sim.ObjectPose(object);
      if (exec.state != agent::ExecutionState::kRunning && !o.duration_given)
        end_time = std::min(end_time, sim.time() + o.hold);
    }
    if (video) {
      char text[128];
      std::snprintf(
          text, sizeof(text), "t = %.2f s%s%s", sim.time(), plan && last_action >= 0 ? "   " : "",
          plan && last_action >= 0 ? core::ActionName(plan->actions[last_action]).c_str() : "");
      video->Record(sim.data(), sim.time(), text);
    }
    if (step % log_every == 0 && (!o.log.empty() || !o.plot.empty())) {
      const sim::ArmState a = sim.arm_state();
      Sample s;
      s.t = sim.time();
      s.q = a.q;
      s.q_d = plan ? e_man.setpoint().q_d : scenario.robot.q0;
      s.tracking_error = (s.q_d - s.q).cwiseAbs().maxCoeff();
      s.hand_q = sim.hand_state().q;
      s.pads = sim.tactile().pad_force;
      s.estimated = plan ? e_man.EstimatedToolWrench() : core::Wrench::Zero();
      s.truth = sim.WristWrenchE();
      s.X_WO = object.empty() ? core::Pose::Identity() : sim.ObjectPose(object);
      samples.push_back(s);
    }
    const auto t0 = std::chrono::steady_clock::now();
    sim.Step();
    ++step;
    physics_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!plan)
      max_joint_error =
          std::max(max_joint_error, (sim.arm_state().q - scenario.robot.q0).cwiseAbs().maxCoeff());
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (!o.log.empty()) WriteLog(samples, o.log);
  if (!o.plot.empty()) WritePlot(samples, events, o.plot);
  // the video appears last, when nothing can fail any more; a sim::SimulationError in the loop
  // unwinds past this and the recorder removes the unfinished video
  if (video) video->Close();

  nlohmann::json report;
  report["scenario"] = scenario.name;
  report["simulated_seconds"] = sim.time();
  report["wall_seconds"] = wall;
  report["real_time_factor"] = sim.time() / wall;
  report["physics_real_time_factor"] = sim.time() / physics_seconds;
  if (!plan) report["max_arm_joint_error_rad"] = max_joint_error;
  if (video) report["video"] = {{"path", o.video}, {"frames", video->frames()}};
  for (size_t k = 0; k < scenario.objects.size(); ++k) {
    const core::Pose X = sim.ObjectPose(scenario.objects[k].name);
    const auto err = core::ComparePoses(object_start[k], X);
    report["objects"][scenario.objects[k].name] = {
        {"moved_m", err.position},
        {"rotated_deg", err.rotation * 180 / M_PI},
        {"lifted_m", X.translation().z() - object_start[k].translation().z()}};
  }
  int code = 0;
  if (plan) {
    if (exec.state == agent::ExecutionState::kRunning) {
      exec.state = agent::ExecutionState::kFailed;
      exec.reason =
          "the plan did not finish within " + std::to_string(end_time) + " s of simulated time";
    }
    const bool ok = exec.state == agent::ExecutionState::kSucceeded;
    code = ok ? 0 : 1;
    report["plan"] = {{"file", o.script},
                      {"actions", plan->actions.size()},
                      {"outcome", ok ? "success" : "failure"}};
    if (!ok) report["plan"]["failed_action"] = exec.action, report["plan"]["reason"] = exec.reason;
    if (X_EO_grasp) {
      const core::Pose X_EO_end = sim.arm_state().X_WE.inverse() * sim.ObjectPose(object);
      const auto drift = core::ComparePoses(*X_EO_grasp, X_EO_end);
      report["object_to_hand_drift"] = {{"m", drift.position},
                                        {"deg", drift.rotation * 180 / M_PI}};
    }
  }
  if (o.json) {
    std::cout << report.dump(2) << std::endl;
  } else {
    std::cout << "scenario " << scenario.name << ": " << sim.time() << " s simulated in " << wall
              << " s wall (" << report["real_time_factor"].get<double>()
              << "x real time; physics alone " << report["physics_real_time_factor"].get<double>()
              << "x)\n";
    if (!plan)
      std::cout << "arm: largest joint deviation from q0 " << max_joint_error * 1e3 << " mrad\n";
    for (const auto& obj : scenario.objects) {
      const auto& r = report["objects"][obj.name];
      std::cout << "object " << obj.name << ": moved " << r["moved_m"].get<double>() * 1e3
                << " mm (lifted " << r["lifted_m"].get<double>() * 1e3 << " mm), rotated "
                << r["rotated_deg"].get<double>() << " deg\n";
    }
    if (report.contains("object_to_hand_drift"))
      std::cout << "object-to-hand drift since Grasp: "
                << report["object_to_hand_drift"]["m"].get<double>() * 1e3 << " mm, "
                << report["object_to_hand_drift"]["deg"].get<double>() << " deg\n";
    if (plan)
      std::cout << "plan " << o.script << ": "
                << (code == 0 ? "every action ended without error" : "FAILED: " + exec.reason)
                << "\n";
    if (video) std::cout << "video: " << o.video << " (" << video->frames() << " frames)\n";
    if (!o.log.empty()) std::cout << "log: " << o.log << " (" << samples.size() << " rows)\n";
    if (!o.plot.empty()) std::cout << "plot: " << o.plot << "\n";
  }
  if (code != 0) spdlog::error("{}", exec.reason);
  return code;
}

}  // namespace

void RegisterSim(CLI::App& root, Registry& registry) {
  auto o = std::make_shared<SimOptions>();
  CLI::App* sub = root.add_subcommand(
      "sim",
      "Run a scenario's simulation without planning. Without --script the arm holds q0 in joint "
      "impedance, the hand holds hand_q0 and objects rest; with --script the plan is executed "
      "open-loop "
      "by the virtual effectors (exit 1 when an action fails, naming it and why).");
  sub->add_option("scenario", o->scenario, "Scenario file (YAML)")->required();
  sub->add_option("--duration", o->duration,
                  "Simulated seconds (default 5; with --script: until the plan ends + --hold)")
      ->check(FiniteAbove(0, 3600))
      ->each([o](const std::string&) { o->duration_given = true; });
  sub->add_option("--script", o->script,
                  "Plan to execute (YAML or JSON, the format of core/plan.h)");
  sub->add_option("--hold", o->hold, "With --script: seconds to keep simulating after the plan")
      ->capture_default_str()
      ->check(FiniteIn(0, 600));
  sub->add_option("--video", o->video, "Write an H.264 MP4 of the run")
      ->check(OutputFile({".mp4"}));
  sub->add_option("--video-camera", o->video_camera,
                  "Camera of the video (default: the scenario's camera)");
  sub->add_option("--fps", o->fps, "Video frames per simulated second")
      ->capture_default_str()
      ->check(FiniteAbove(0, 1000));
  sub->add_option("--width", o->width, "Video width")
      ->capture_default_str()
      ->check(IntegerIn(16, kMaxImageWidth));
  sub->add_option("--height", o->height, "Video height")
      ->capture_default_str()
      ->check(IntegerIn(16, kMaxImageHeight));
  sub->add_flag("--shadows", o->shadows, "Render shadows (slower)");
  sub->add_option("--save-model", o->save_model,
                  "Save the composed MJCF (and its textures beside it)")
      ->check(OutputFile({".xml"}));
  sub->add_option("--log", o->log,
                  "CSV log: t, q, q_d, tracking error, hand q, pad sums, wrenches, object pose")
      ->check(OutputFile({".csv"}));
  sub->add_option("--log-rate", o->log_rate, "Log samples per simulated second")
      ->capture_default_str()
      ->check(FiniteAbove(0, 1000));
  sub->add_option("--plot", o->plot, "PNG plot of the estimated tool force over time")
      ->check(OutputFile({".png"}));
  sub->add_flag("--json", o->json, "Print the run summary as one JSON document on stdout");
  registry.emplace_back(sub, [o] { return RunSim(*o); });
}

}  // namespace wg::app
