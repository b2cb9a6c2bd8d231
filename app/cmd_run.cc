// wrenchgrasp run: the whole sense-plan-act FSM of the embodied agent on the simulated workcell,
// with a JSON report whose physics verdict comes from the simulator's truth, not the agent's
// belief.
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/flags.h"
#include "app/progress.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/scenario.h"
#include "episode/episode.h"
#include "episode/episode_report.h"

namespace wg::app {
namespace {

struct RunOptions {
  std::string scenario, report;
  int seed = -1;
  int64_t grasp_id = 0;
  episode::EpisodeOptions episode;
};

void PrintSummary(const episode::EpisodeResult& e, const nlohmann::json& r,
                  const std::string& report) {
  std::cout << "scenario " << e.scenario.name << ": " << r["outcome"].get<std::string>();
  if (r.contains("failed_behaviour"))
    std::cout << " in " << r["failed_behaviour"].get<std::string>() << ": "
              << r["reason"].get<std::string>();
  std::cout << "\n  behaviours:";
  for (const auto& b : e.history)
    std::cout << " " << agent::BehaviourName(b.behaviour) << "[" << b.t_start << "-" << b.t_end
              << " s, " << b.wall_seconds << " s wall]";
  std::cout << "\n  grasps: |G| = " << e.memory.G.size()
            << ", |G_best| = " << e.memory.G_best.size();
  if (r.contains("chosen_grasp"))
    std::cout << ", chosen " << r["chosen_grasp"]["id"] << " (face "
              << r["chosen_grasp"]["face"].get<std::string>() << ", M " << r["chosen_grasp"]["M"]
              << ", IK cost " << r["chosen_grasp"]["ik_cost"] << ")";
  const episode::PhysicsVerdict& p = e.physics;
  std::cout << "\n  physics: held " << (p.held ? "yes" : "no") << ", drift " << p.drift_m * 1e3
            << " mm / " << p.drift_deg << " deg, final pose error "
            << r["physics"]["final_pose_error"]["m"].get<double>() * 1e3 << " mm / "
            << r["physics"]["final_pose_error"]["deg"].get<double>() << " deg\n";
  if (!report.empty()) std::cout << "  report: " << report << "\n";
  if (e.video) std::cout << "  video: " << e.video->path << " (" << e.video->frames << " frames)\n";
}

int RunAgent(RunOptions o) {
  core::Scenario scenario = core::LoadScenario(o.scenario);
  if (o.seed >= 0) scenario.seed = o.seed;
  if (o.grasp_id > 0) {
    o.episode.only_grasp = o.grasp_id;
    o.episode.grasp_trials = false;
    o.episode.regrasp = false;
  }
  o.episode.progress = ProgressPrinter("B_gengr: generating grasps");
  // a sim::SimulationError escapes to main (exit 3): no verdict, so no report, and the video is
  // removed unfinished
  const episode::EpisodeResult e = episode::RunEpisode(scenario, o.episode);
  const nlohmann::json r = episode::EpisodeReportJson(e);
  if (!o.report.empty()) core::WriteFileAtomically(o.report, r.dump(2) + "\n", "--report");
  PrintSummary(e, r, o.report);
  return e.outcome.success ? 0 : 1;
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
      "succeeded and verification passed, 1 when the FSM ended in failure, 2 for bad input, 3 when "
      "the simulation diverged or overflowed (no report then).");
  sub->add_option("scenario", o->scenario, "Scenario file (YAML) with a task")->required();
  sub->add_option("--video", o->episode.video,
                  "Write an H.264 MP4 with the behaviour and time overlaid")
      ->check(OutputFile({".mp4"}));
  sub->add_option("--video-camera", o->episode.video_camera,
                  "Camera of the video (default: the scenario's camera)");
  sub->add_option("--fps", o->episode.fps, "Video frames per simulated second")
      ->capture_default_str()
      ->check(FiniteAbove(0, 1000));
  sub->add_option("--width", o->episode.width, "Video width")
      ->capture_default_str()
      ->check(IntegerIn(16, kMaxImageWidth));
  sub->add_option("--height", o->episode.height, "Video height")
      ->capture_default_str()
      ->check(IntegerIn(16, kMaxImageHeight));
  sub->add_option("--report", o->report, "Write the JSON report here")
      ->check(OutputFile({".json"}));
  sub->add_option("--seed", o->seed, "Override the scenario's seed (planner, image noise)")
      ->check(IntegerIn(0, kMaxSeed));
  sub->add_option("--grasp-db-dir", o->episode.grasp_db_dir,
                  "Folder of the grasp databases (one file per object)")
      ->capture_default_str()
      ->check(OutputFolder());
  sub->add_option("--jobs", o->episode.jobs, "Threads for grasp generation")
      ->capture_default_str()
      ->check(IntegerIn(1, kMaxJobs));
  sub->add_option("--hold", o->episode.hold,
                  "Seconds simulated after the FSM ends (for the physics verdict)")
      ->capture_default_str()
      ->check(FiniteIn(0, 600));
  sub->add_option("--max-time", o->episode.max_time, "Simulated-time limit [s]")
      ->capture_default_str()
      ->check(FiniteAbove(0, 3600));
  sub->add_option("--noise", o->episode.noise, "Gaussian pixel noise of the camera [grey levels]")
      ->capture_default_str()
      ->check(FiniteIn(0, 255));
  sub->add_flag(
      "--no-grasp-trials", [o](std::int64_t) { o->episode.grasp_trials = false; },
      "B_plan commits to the planner's choice without the hand-only task trial (the "
      "paper's agent)");
  sub->add_flag(
      "--no-regrasp", [o](std::int64_t) { o->episode.regrasp = false; },
      "When no grasp of G yields a plan, fail in B_plan instead of setting the object down "
      "turned about world z and planning the task again from there");
  sub->add_option("--grasp-id", o->grasp_id,
                  "Use only this grasp of the object's database (e.g. one a `bench grasps` trial "
                  "tested, to compare the whole agent with it); implies --no-grasp-trials and "
                  "--no-regrasp (the trial tested the grasp where the object stands)")
      ->check(CLI::PositiveNumber);
  registry.emplace_back(sub, [o] { return RunAgent(*o); });
}

}  // namespace wg::app
