// wrenchgrasp run: the whole sense-plan-act FSM of the embodied agent on the simulated workcell,
// with a JSON report whose physics verdict comes from the simulator's truth, not the agent's
// belief.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "agent/control_subsystem.h"
#include "app/commands.h"
#include "app/progress.h"
#include "app/run_services.h"
#include "core/error.h"
#include "core/scenario.h"
#include "render/video_recorder.h"
#include "sim/agent_hardware.h"

namespace wg::app {
namespace {

struct RunOptions {
  std::string scenario, video, video_camera, report, grasp_db_dir = "out/grasps";
  int seed = -1, jobs = 2;
  double hold = 1.0, max_time = 90.0, fps = 30, noise = 0;
  int width = 640, height = 480;
};

nlohmann::json PoseJson(const core::Pose& X) {
  const core::Vector7 v = core::Vector7FromPose(X);
  return {{"xyz", {v(0), v(1), v(2)}}, {"quat_wxyz", {v(3), v(4), v(5), v(6)}}};
}
nlohmann::json ErrorJson(const core::Pose& a, const core::Pose& b) {
  const auto e = core::ComparePoses(a, b);
  return {{"m", e.position}, {"deg", e.rotation * 180 / M_PI}};
}

int RunAgent(const RunOptions& o) {
  core::Scenario scenario = core::LoadScenario(o.scenario);
  if (o.seed >= 0) scenario.seed = o.seed;
  if (!scenario.task)
    throw core::InputError(scenario.file, "task", "a scenario for run needs a task");
  if (!(o.hold >= 0)) throw core::InputError("--hold", "", "must not be negative");
  const auto wall_start = std::chrono::steady_clock::now();
  sim::Simulation sim(scenario);
  sim::SimArm arm(sim);
  sim::SimHand hand(sim);
  agent::ManipulatorEffector e_man(arm);
  agent::GripperEffector e_gr(hand);
  render::CameraReceptorConfig cam_config;
  cam_config.noise_sigma = o.noise;
  cam_config.seed = std::uint64_t(scenario.seed);
  SimMarkerReceptor r_cam(sim, cam_config);
  DatabaseGraspSource grasps(o.grasp_db_dir, sim::GeneratorParams{}, o.jobs,
                             ProgressPrinter("B_gengr: generating grasps"));
  EnvironmentTaskPlanner planner(scenario, unsigned(scenario.seed));
  agent::ControlSubsystem c(scenario, r_cam, grasps, planner, e_man, e_gr);

  std::unique_ptr<render::VideoRecorder> video;
  if (!o.video.empty())
    video = std::make_unique<render::VideoRecorder>(
        sim.model(), o.video, o.video_camera.empty() ? scenario.camera.name : o.video_camera,
        o.width, o.height, o.fps);

  const std::string object = scenario.task->object;
  const core::Pose X_WO_true0 = sim.ObjectPose(object);
  std::map<std::string, core::Pose> X_WO_initial;  // every object's true pose at t = 0
  for (const auto& ob : scenario.objects) X_WO_initial[ob.name] = sim.ObjectPose(ob.name);
  std::optional<core::Pose> X_EO_grasp;
  double worst_drift_m = 0, worst_drift_deg = 0;
  double t_finished = -1, physics_seconds = 0;
  while (sim.time() < o.max_time) {
    c.Step(sim.time());
    if (c.memory().alpha && !X_EO_grasp)
      X_EO_grasp = sim.arm_state().X_WE.inverse() * sim.ObjectPose(object);
    if (X_EO_grasp) {
      const auto e =
          core::ComparePoses(*X_EO_grasp, sim.arm_state().X_WE.inverse() * sim.ObjectPose(object));
      worst_drift_m = std::max(worst_drift_m, e.position);
      worst_drift_deg = std::max(worst_drift_deg, e.rotation * 180 / M_PI);
    }
    if (c.finished() && t_finished < 0) t_finished = sim.time();
    if (t_finished >= 0 && sim.time() >= t_finished + o.hold - 1e-9) break;
    if (video) {
      char text[160];
      std::snprintf(text, sizeof(text), "%s   t = %.2f s", agent::BehaviourName(c.state()),
                    sim.time());
      video->Record(sim.data(), sim.time(), text);
    }
    const auto t0 = std::chrono::steady_clock::now();
    sim.Step();
    physics_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  if (video) video->Close();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (!c.finished()) {
    // the FSM is still in B_tkex at the time limit: a failure of the run, not of the input
    spdlog::error("the run did not finish within {} s of simulated time", o.max_time);
  }

  // ---- the report
  const agent::Memory& m = c.memory();
  nlohmann::json r;
  r["scenario"] = scenario.name;
  r["file"] = scenario.file;
  r["seed"] = scenario.seed;
  r["outcome"] = c.succeeded() ? "success" : "failure";
  if (const agent::BehaviourRecord* f = c.failure()) {
    r["failed_behaviour"] = agent::BehaviourName(f->behaviour);
    r["reason"] = f->reason();
    r["failure_time"] = f->t_end;
  } else if (!c.finished()) {
    r["failed_behaviour"] = agent::BehaviourName(c.state());
    r["reason"] = "did not finish within " + std::to_string(o.max_time) + " s of simulated time";
  }
  nlohmann::json seq = nlohmann::json::array(), timings = nlohmann::json::object();
  for (const auto& b : c.history()) {
    seq.push_back({{"behaviour", agent::BehaviourName(b.behaviour)},
                   {"t_start", b.t_start},
                   {"t_end", b.t_end},
                   {"status", b.StatusName()},
                   {"reason", b.reason()},
                   {"wall_seconds", b.wall_seconds}});
    timings[agent::BehaviourName(b.behaviour)] = b.wall_seconds;
  }
  r["behaviours"] = seq;
  r["timings"] = {
      {"behaviours_wall_seconds", timings},
      {"total_wall_seconds", wall},
      {"simulated_seconds", sim.time()},
      {"physics_real_time_factor", physics_seconds > 0 ? sim.time() / physics_seconds : 0.0}};
  // perception: estimated vs true
  nlohmann::json perception = nlohmann::json::array();
  for (const auto& e : m.environment.objects) {
    nlohmann::json j = {
        {"object", e.name}, {"localised", e.localised()}, {"markers_used", e.UsedIds()}};
    if (e.localised()) {
      j["estimated"] = PoseJson(e.X_WO);
      j["true"] = PoseJson(X_WO_initial.at(e.name));
      j["error"] = ErrorJson(e.X_WO, X_WO_initial.at(e.name));
    } else {
      j["reason"] = e.status.reason;
    }
    perception.push_back(j);
  }
  r["perception"] = perception;
  r["grasps"] = {{"G", m.G.size()},
                 {"G_best", m.G_best.size()},
                 {"M_best", m.M_best},
                 {"generated", m.grasps_generated},
                 {"database", grasps.DatabasePath(*scenario.FindObject(object))}};
  if (m.chosen >= 0) {
    const grasp::GraspRecord& g = m.G[m.chosen];
    const planning::GraspOutcome& out = m.planning.outcomes[m.planning.best];
    // the grasp's centre: the mean of its contact points, and its distance from the centre of mass
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& ct : g.contacts.contacts) centre += ct.p;
    if (!g.contacts.contacts.empty()) centre /= double(g.contacts.contacts.size());
    r["chosen_grasp"] = {
        {"id", g.id},
        {"M", m.M[m.chosen]},
        {"ik_cost", out.ik_cost},
        {"face", grasp::FaceName(g.candidate.face)},
        {"approach_z_O", {g.X_OE.linear()(0, 2), g.X_OE.linear()(1, 2), g.X_OE.linear()(2, 2)}},
        {"X_OE", PoseJson(g.X_OE)},
        {"contact_centre_O", {centre.x(), centre.y(), centre.z()}},
        {"com_distance", centre.norm()},
        {"force_closure", g.gws.force_closure}};
  }
  nlohmann::json outcomes = nlohmann::json::array();
  for (const auto& out : m.planning.outcomes)
    outcomes.push_back({{"grasp_id", out.grasp_id},
                        {"M", out.M},
                        {"ok", out.status.ok},
                        {"ik_cost", out.ik_cost},
                        {"failed_step", planning::StepName(out.failed_step)},
                        {"reason", out.status.reason}});
  r["planning"] = {{"outcomes", outcomes}};
  nlohmann::json actions = nlohmann::json::array();
  for (const auto& a : m.P.actions) actions.push_back(core::ActionName(a));
  r["plan"] = {{"actions", actions}, {"document", nlohmann::json::parse(core::PlanToJson(m.P))}};
  if (m.alpha) {
    nlohmann::json v = {{"alpha", std::vector<double>(m.alpha->data(), m.alpha->data() + 96)},
                        {"alpha_time", m.alpha_time},
                        {"d_max", scenario.verify_d_max}};
    if (m.beta) {
      v["beta"] = std::vector<double>(m.beta->data(), m.beta->data() + 96);
      v["distance"] = m.tactile_distance;
      v["passed"] = m.tactile_distance < scenario.verify_d_max;
    }
    r["verification"] = v;
  }
  // physics verdict from the simulator's truth
  const core::Pose X_WO_end = sim.ObjectPose(object);
  const core::Pose X_WO_goal = core::TaskObjectPoses(X_WO_true0, *scenario.task).back();
  nlohmann::json physics;
  // held: grasped, never more than 1 cm / 10 deg off its place in the hand, and where the task
  // wanted it at the end (within 3 cm: the impedance sag of a lift is ~1 cm)
  const bool held = X_EO_grasp && worst_drift_m < 0.01 && worst_drift_deg < 10 &&
                    core::ComparePoses(X_WO_end, X_WO_goal).position < 0.03;
  physics["held"] = held;
  physics["grasped"] = bool(X_EO_grasp);
  physics["object_to_hand_drift"] = {{"m", worst_drift_m}, {"deg", worst_drift_deg}};
  physics["final_pose_error"] = ErrorJson(X_WO_end, X_WO_goal);
  physics["object_final"] = PoseJson(X_WO_end);
  physics["lifted_m"] = X_WO_end.translation().z() - X_WO_true0.translation().z();
  r["physics"] = physics;
  if (video) r["video"] = {{"path", o.video}, {"frames", video->frames()}};

  if (!o.report.empty()) {
    const auto dir = std::filesystem::path(o.report).parent_path();
    if (!dir.empty()) std::filesystem::create_directories(dir);
    const std::string tmp = o.report + ".tmp";
    {
      std::ofstream out(tmp);
      out << r.dump(2) << "\n";
      if (!out) throw core::InputError("--report", "", "cannot write " + o.report);
    }
    std::filesystem::rename(tmp, o.report);
  }
  std::cout << "scenario " << scenario.name << ": " << r["outcome"].get<std::string>();
  if (r.contains("failed_behaviour"))
    std::cout << " in " << r["failed_behaviour"].get<std::string>() << ": "
              << r["reason"].get<std::string>();
  std::cout << "\n  behaviours:";
  for (const auto& b : c.history())
    std::cout << " " << agent::BehaviourName(b.behaviour) << "[" << b.t_start << "-" << b.t_end
              << " s, " << b.wall_seconds << " s wall]";
  std::cout << "\n  grasps: |G| = " << m.G.size() << ", |G_best| = " << m.G_best.size();
  if (r.contains("chosen_grasp"))
    std::cout << ", chosen " << r["chosen_grasp"]["id"] << " (face "
              << r["chosen_grasp"]["face"].get<std::string>() << ", M " << r["chosen_grasp"]["M"]
              << ", IK cost " << r["chosen_grasp"]["ik_cost"] << ")";
  std::cout << "\n  physics: held " << (held ? "yes" : "no") << ", drift " << worst_drift_m * 1e3
            << " mm / " << worst_drift_deg << " deg, final pose error "
            << physics["final_pose_error"]["m"].get<double>() * 1e3 << " mm / "
            << physics["final_pose_error"]["deg"].get<double>() << " deg\n";
  if (!o.report.empty()) std::cout << "  report: " << o.report << "\n";
  if (video) std::cout << "  video: " << o.video << " (" << video->frames() << " frames)\n";
  return c.succeeded() ? 0 : 1;
}

}  // namespace

void RegisterRun(CLI::App& root, Registry& registry) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* sub = root.add_subcommand(
      "run",
      "Run the embodied agent's whole sense-plan-act FSM on a scenario: B_env (markers -> object "
      "poses), "
      "B_gengr (grasp set from the database, generated when missing), B_plan (task-oriented "
      "selection, "
      "manipulation planning), B_tkex (execution), B_grver (tactile verification). Exit 0 when the "
      "task "
      "succeeded and verification passed, 1 when the FSM ended in failure, 2 for bad input.");
  sub->add_option("scenario", o->scenario, "Scenario file (YAML) with a task")->required();
  sub->add_option("--video", o->video, "Write an H.264 MP4 with the behaviour and time overlaid");
  sub->add_option("--video-camera", o->video_camera,
                  "Camera of the video (default: the scenario's camera)");
  sub->add_option("--fps", o->fps, "Video frames per simulated second")->capture_default_str();
  sub->add_option("--report", o->report, "Write the JSON report here");
  sub->add_option("--seed", o->seed, "Override the scenario's seed (planner, image noise)");
  sub->add_option("--grasp-db-dir", o->grasp_db_dir,
                  "Folder of the grasp databases (one file per object)")
      ->capture_default_str();
  sub->add_option("--jobs", o->jobs, "Threads for grasp generation")->capture_default_str();
  sub->add_option("--hold", o->hold,
                  "Seconds simulated after the FSM ends (for the physics verdict)")
      ->capture_default_str();
  sub->add_option("--max-time", o->max_time, "Simulated-time limit [s]")->capture_default_str();
  sub->add_option("--noise", o->noise, "Gaussian pixel noise of the camera [grey levels]")
      ->capture_default_str();
  registry.emplace_back(sub, [o] { return RunAgent(*o); });
}

}  // namespace wg::app
