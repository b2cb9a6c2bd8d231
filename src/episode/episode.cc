#include "episode/episode.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <future>
#include <memory>

#include "core/error.h"
#include "episode/run_services.h"
#include "episode/task_wrench_applier.h"
#include "render/gl_context.h"
#include "render/video_recorder.h"
#include "sim/agent_hardware.h"

namespace wg::episode {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The run's video shows the contact forces and the applied task wrench as MuJoCo's arrows, and
// the tactile pads as an inset, so a viewer sees why a grasp held or slipped.
std::unique_ptr<render::VideoRecorder> MakeVideo(sim::Simulation& sim, const EpisodeOptions& o) {
  if (o.video.empty()) return nullptr;
  render::VideoStyle style;
  style.forces = true;
  return std::make_unique<render::VideoRecorder>(
      sim.mutable_model(), o.video,
      o.video_camera.empty() ? sim.scenario().camera.name : o.video_camera, o.width, o.height,
      o.fps, style);
}

void RecordFrame(render::VideoRecorder* video, const sim::Simulation& sim,
                 const agent::ControlSubsystem& c) {
  if (!video || !video->Due(sim.time())) return;
  char text[160];
  std::snprintf(text, sizeof(text), "%s%s   t = %.2f s", agent::BehaviourName(c.state()),
                c.placing() ? " (regrasp: placing)" : "", sim.time());
  const render::TactilePressures pressure = sim.tactile().pressure;
  video->Record(sim.data(), sim.time(), text, &pressure);
}

EpisodeOutcome Outcome(const agent::ControlSubsystem& c, double max_time) {
  EpisodeOutcome out;
  out.success = c.succeeded();
  out.finished = c.finished();
  if (const agent::BehaviourRecord* f = c.failure()) {
    out.failed_behaviour = agent::BehaviourName(f->behaviour);
    out.reason = f->reason();
    out.failure_time = f->t_end;
  } else if (!c.finished()) {
    out.failed_behaviour = agent::BehaviourName(c.state());
    out.reason = "did not finish within " + std::to_string(max_time) + " s of simulated time";
  }
  return out;
}

GraspExecution CompareWithStoredGrasp(const sim::Simulation& sim, const agent::Memory& m,
                                      const std::string& object) {
  const grasp::GraspRecord& g = m.G[m.chosen];
  GraspExecution e;
  const core::Pose X_OE_true = sim.ObjectPose(object).inverse() * sim.arm_state().X_WE;
  e.X_OE_error = core::ComparePoses(X_OE_true, g.X_OE);
  e.offset_E = (g.X_OE.inverse() * X_OE_true).translation();
  e.parts_touching = sim.HandPartsTouching(object);
  for (const char* part : {"palm", "f1", "f2", "f3"})
    if (std::find(g.parts.begin(), g.parts.end(), part) != g.parts.end())
      e.stored_parts.push_back(part);
  return e;
}

LoadCheck CheckLoad(const sim::Simulation& sim, const agent::LoadIdentification& id,
                    const std::optional<agent::InHandLocalisation>& in_hand,
                    const std::string& object) {
  LoadCheck l;
  l.identification = id;
  l.true_mass = sim.scenario().FindObject(object)->mass;
  // O is at the object's centre of mass
  l.true_com_E = (sim.arm_state().X_WE.inverse() * sim.ObjectPose(object)).translation();
  l.in_hand = in_hand;
  l.true_X_OE = sim.ObjectPose(object).inverse() * sim.arm_state().X_WE;
  return l;
}

}  // namespace

EpisodeResult RunEpisode(const core::Scenario& scenario, const EpisodeOptions& o) {
  if (!scenario.task)
    throw core::InputError(scenario.file, "task", "a scenario for run needs a task");
  if (!(o.hold >= 0)) throw core::InputError("--hold", "", "must not be negative");
  const auto wall_start = Clock::now();
  // OSMesa and libLLVM load on another thread while the grasp set opens and the scene compiles
  std::future<void> gl_loaded = std::async(std::launch::async, render::PreloadGl);
  DatabaseGraspSource grasps(o.grasp_db_dir, sim::GeneratorParams{}, o.jobs, o.progress);
  if (const core::ObjectSpec* object = scenario.FindObject(scenario.task->object))
    grasps.Prefetch(*object);
  sim::Simulation sim(scenario);
  sim::SimArm arm(sim);
  sim::SimHand hand(sim);
  agent::ManipulatorEffector e_man(arm);
  agent::GripperEffector e_gr(hand);
  render::CameraReceptorConfig cam_config;
  cam_config.noise_sigma = o.noise;
  cam_config.seed = std::uint64_t(scenario.seed);
  gl_loaded.wait();
  SimMarkerReceptor r_cam(sim, cam_config);
  if (o.only_grasp) grasps.KeepOnly(*o.only_grasp);
  EnvironmentTaskPlanner planner(scenario, unsigned(scenario.seed));
  SimGraspTrialRunner trials;
  agent::ControlConfig config;
  config.regrasp.enabled = o.regrasp;
  agent::ControlSubsystem c(scenario, r_cam, grasps, planner, e_man, e_gr, config,
                            o.grasp_trials ? &trials : nullptr);
  std::unique_ptr<render::VideoRecorder> video = MakeVideo(sim, o);

  EpisodeResult r;
  r.scenario = scenario;
  const std::string object = scenario.task->object;
  for (const auto& ob : scenario.objects) r.X_WO_initial[ob.name] = sim.ObjectPose(ob.name);
  r.X_WO_perceived = r.X_WO_initial;
  bool looked_again = false;
  HandDriftMonitor drift;
  TaskWrenchApplier wrenches(sim, *scenario.task);
  double t_finished = -1, physics_seconds = 0;
  std::vector<double> step_seconds;  // per history record: wall time of the steps it was active
  // lockstep: one control step of the agent, then one physics step
  while (sim.time() < o.max_time) {
    c.Step(sim.time());
    const auto t_step = Clock::now();
    // after a regrasp's placement B_env looks again, and B_plan takes the pose it saw in the same
    // step: the truth that look is judged against
    if (!looked_again && c.memory().regrasp && c.memory().regrasp->X_WO_placed) {
      looked_again = true;
      for (const auto& ob : scenario.objects) r.X_WO_perceived[ob.name] = sim.ObjectPose(ob.name);
    }
    const size_t active = c.history().empty() ? 0 : c.history().size() - 1;
    if (step_seconds.size() <= active) step_seconds.resize(active + 1, 0.0);
    // the physics judges the task's own grasp and carry, not a regrasp's placement before them
    const bool task = c.executing_task();
    if (task && c.memory().alpha && !r.grasp_execution)
      r.grasp_execution = CompareWithStoredGrasp(sim, c.memory(), object);
    if (task && c.executor().load() && !r.load)
      r.load = CheckLoad(sim, *c.executor().load(), c.executor().in_hand(), object);
    if (task && r.load && !r.load->recheck && c.executor().load_recheck())
      r.load->recheck = c.executor().load_recheck();
    drift.Update(task && c.memory().alpha.has_value(), sim.arm_state().X_WE,
                 sim.ObjectPose(object));
    if (task) wrenches.Step(c.executor());
    if (c.finished() && t_finished < 0) t_finished = sim.time();
    // a wrench window that has begun is judged to its end, even past the hold
    if (t_finished >= 0 && sim.time() >= t_finished + o.hold - 1e-9 && !wrenches.active()) break;
    if (o.on_step) o.on_step(sim);
    RecordFrame(video.get(), sim, c);
    const auto t0 = Clock::now();
    sim.Step();
    physics_seconds += SecondsSince(t0);
    // the hold after the FSM has ended belongs to no behaviour
    if (!c.finished()) step_seconds[active] += SecondsSince(t_step);
  }
  if (video) video->Close();
  r.timings.total_wall_seconds = SecondsSince(wall_start);
  r.timings.simulated_seconds = sim.time();
  r.timings.physics_real_time_factor = physics_seconds > 0 ? sim.time() / physics_seconds : 0.0;
  if (!c.finished()) {
    // the FSM is still in B_tkex at the time limit: a failure of the run, not of the input
    spdlog::error("the run did not finish within {} s of simulated time", o.max_time);
  }

  r.outcome = Outcome(c, o.max_time);
  r.history = c.history();
  step_seconds.resize(r.history.size(), 0.0);
  for (size_t i = 0; i < r.history.size(); ++i)
    r.timings.behaviour_wall_seconds.push_back(r.history[i].wall_seconds + step_seconds[i]);
  r.memory = c.TakeMemory();
  r.grasp_database = grasps.DatabasePath(*scenario.FindObject(object));
  const core::Pose& X_WO_true0 = r.X_WO_initial.at(object);
  const core::Pose X_WO_goal = core::TaskObjectPoses(X_WO_true0, *scenario.task).back();
  r.physics = JudgePhysics(drift, X_WO_true0, sim.ObjectPose(object), X_WO_goal, wrenches.applied(),
                           wrenches.scheduled());
  if (video) r.video = VideoSummary{o.video, video->frames()};
  return r;
}

}  // namespace wg::episode
