#include "episode/run_services.h"

#include <filesystem>
#include <functional>

#include "agent/gripper_effector.h"
#include "core/error.h"
#include "planning/manipulation_planner.h"

namespace wg::episode {

std::vector<perception::MarkerObservation> SimMarkerReceptor::Sense() {
  last_ = receptor_.Sense(sim_.data());
  return last_.scan.markers;
}

std::string DatabaseGraspSource::DatabasePath(const core::ObjectSpec& object) const {
  return (std::filesystem::path(directory_) /
          grasp::GraspSetFileName(sim::MakeObjectKey(object, params_)))
      .string();
}

void DatabaseGraspSource::Prefetch(const core::ObjectSpec& object) {
  prefetched_path_ = DatabasePath(object);
  // everything by value: the future, a member, is destroyed (and waits for the thread) after the
  // members declared after it
  prefetched_ = std::async(std::launch::async,
                           [path = prefetched_path_, object, params = params_, planes = planes_] {
                             return sim::LoadCompleteGraspSet(path, object, params, planes);
                           });
}

agent::GraspSet DatabaseGraspSource::Load(const core::ObjectSpec& object,
                                          const std::function<void(int, int)>& progress) {
  agent::GraspSet set;
  const std::string path = DatabasePath(object);
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec) throw core::InputError("--grasp-db-dir", "", directory_ + ": " + ec.message());
  // "generated" when this call simulated candidates (a new set, or an interrupted one finished)
  bool simulated = false;
  sim::GenerateOptions options;
  options.jobs = jobs_;
  options.progress = [&](const sim::GenerateProgress& p) {
    simulated = simulated || p.done > p.resumed;
    if (progress_) progress_(p);
    progress(p.done, p.total);
  };
  try {
    std::optional<std::vector<grasp::GraspRecord>> read;
    if (prefetched_.valid() && prefetched_path_ == path) read = prefetched_.get();
    set.grasps = read ? std::move(*read)
                      : sim::LoadOrGenerateGraspSet(path, object, params_, options, planes_);
  } catch (const core::InputError&) {
    throw;  // a foreign, stale or corrupt database: bad input, exit 2
  } catch (const std::runtime_error& e) {
    set.status = core::Status::Fail(path + ": " + e.what());  // B_gengr ends with an error status
  }
  set.generated = simulated;
  if (only_ && set.status.ok) {
    std::vector<grasp::GraspRecord> kept;
    for (grasp::GraspRecord& g : set.grasps)
      if (g.id == *only_) kept.push_back(std::move(g));
    if (kept.empty())
      throw core::InputError("--grasp-id", "",
                             std::to_string(*only_) + " is not a grasp of " + path);
    set.grasps = std::move(kept);
  }
  return set;
}

EnvironmentTaskPlanner::EnvironmentTaskPlanner(const core::Scenario& scenario, unsigned seed)
    : scenario_(scenario),
      ik_(arm_,
          [&] {
            planning::LwrIkOptions o;
            o.free_joint = scenario.planner.free_joint;
            o.free_increment = scenario.planner.free_joint_increment;
            return o;
          }()),
      world_(planning::CollisionWorld::FromScenario(arm_, scenario)),
      seed_(seed) {}

void EnvironmentTaskPlanner::UpdateWorld(const perception::EnvironmentModel& environment) {
  // the environment model: every localised object at its perceived pose
  for (size_t i = 0; i < scenario_.objects.size(); ++i) {
    const perception::ObjectEstimate* e = environment.Find(scenario_.objects[i].name);
    if (e && e->localised()) world_.SetObjectPose(int(i), e->X_WO);
  }
}

std::vector<core::Status> EnvironmentTaskPlanner::CheckGrasps(
    const perception::EnvironmentModel& environment, const std::string& object,
    const std::vector<planning::SelectedGrasp>& grasps) {
  UpdateWorld(environment);
  const core::Pose X_WO = world_.objects().at(world_.FindObject(object)).X_WO;
  std::vector<core::Status> out;
  for (const auto& g : grasps) out.push_back(planning::CheckGraspInWorkcell(world_, ik_, X_WO, g));
  return out;
}

planning::ManipulationResult EnvironmentTaskPlanner::Plan(
    const perception::EnvironmentModel& environment, const core::TaskSpec& task, bool release,
    const std::vector<planning::SelectedGrasp>& grasps, const core::Vector7& q_now,
    const Eigen::Vector4d& hand_now) {
  UpdateWorld(environment);
  planning::ManipulationProblem problem =
      planning::ProblemFromTask(scenario_.file, task, world_, grasps);
  problem.release = release;
  problem.q_start = q_now;
  problem.hand_start = hand_now;
  planning::ManipulationOptions options;
  options.seed = seed_;
  const planning::ManipulationPlanner planner(world_, ik_, options);
  return planner.Plan(problem);
}

sim::TaskTrialSpec TaskTrialSpecOf(const core::TaskSpec& task, const core::ObjectSpec& object,
                                   const core::Pose& X_WO) {
  sim::TaskTrialSpec spec;
  spec.object = object;
  spec.object.X_WO = X_WO;
  spec.X_WO_task = core::TaskObjectPoses(X_WO, task);
  for (const core::TaskWrenchSpec& w : task.wrenches)
    if (!w.gravity) spec.user_wrenches.push_back(w);
  return spec;
}

SimGraspTrialRunner::SimGraspTrialRunner() {
  const planning::ManipulationOptions planner;  // the values EnvironmentTaskPlanner plans with
  params_.closing = planner.closing;
  params_.max_linear_speed = planner.task.max_linear_speed;
  params_.max_angular_speed = planner.task.max_angular_speed;
  params_.close_timeout = agent::GripperConfig{}.timeout;
}

agent::TrialVerdict SimGraspTrialRunner::Trial(const core::ObjectSpec& object,
                                               const core::Pose& X_WO, const core::TaskSpec& task,
                                               const grasp::GraspRecord& g,
                                               const core::Wrench& weakest_O) {
  sim::TaskTrialSpec spec = TaskTrialSpecOf(task, object, X_WO);
  spec.weakest_O = weakest_O;
  const sim::TaskTrialResult r = sim::RunTaskTrial(spec, g, params_);
  agent::TrialVerdict v;
  v.passed = r.passed;
  v.held_task = r.held_task;
  v.k_star = r.k_star;
  v.safety_factor = params_.safety_factor;
  v.drift_m = r.drift_m;
  v.drift_deg = r.drift_deg;
  v.normal_force = r.normal_force;
  v.contacts = r.contacts;
  v.psi_closed = r.pressure_closed;
  v.closed_offset_m = r.closed_vs_stored.position;
  v.closed_offset_deg = r.closed_vs_stored.rotation * 180 / M_PI;
  v.simulated_seconds = r.simulated_seconds;
  v.wall_seconds = r.wall_seconds;
  v.reason = r.reason;
  return v;
}

}  // namespace wg::episode
