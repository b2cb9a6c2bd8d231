// Wiring of the agent's services to the simulator, the grasp database and the planner for a run
// of the agent (RunEpisode): the agent (src/agent) sees only the interfaces of agent/services.h.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "agent/services.h"
#include "core/scenario.h"
#include "planning/collision_world.h"
#include "planning/ik_lwr.h"
#include "render/camera_receptor.h"
#include "robot/arm_model.h"
#include "sim/grasp_generator.h"
#include "sim/simulation.h"
#include "sim/task_trial.h"

namespace wg::episode {

// r_cam on the simulated camera: renders the scenario's camera and detects the markers.
class SimMarkerReceptor : public agent::MarkerReceptor {
 public:
  SimMarkerReceptor(sim::Simulation& sim, const render::CameraReceptorConfig& config)
      : sim_(sim), receptor_(sim.model(), sim.scenario(), config) {}
  std::vector<perception::MarkerObservation> Sense() override;
  const render::CameraFrame& last_frame() const { return last_; }

 private:
  sim::Simulation& sim_;
  render::CameraReceptor receptor_;
  render::CameraFrame last_;
};

// G from a grasp database file per object (its name and a hash of what the set is made for), so
// objects of the same name but other geometry or friction never share a set.
class DatabaseGraspSource : public agent::GraspSource {
 public:
  // `progress` reports generation (the progress bar); the agent's own callback is also called.
  DatabaseGraspSource(std::string directory, sim::GeneratorParams params, int jobs,
                      sim::ProgressFn progress)
      : directory_(std::move(directory)),
        params_(std::move(params)),
        jobs_(jobs),
        progress_(std::move(progress)) {}
  agent::GraspSet Load(const core::ObjectSpec& object,
                       const std::function<void(int, int)>& progress) override;
  // The database file used for an object.
  std::string DatabasePath(const core::ObjectSpec& object) const;
  // G is this one grasp of the database (a grasp a `bench grasps` trial tested, say); a set
  // without it fails to load, naming the id.
  void KeepOnly(int64_t grasp_id) { only_ = grasp_id; }

 private:
  std::optional<int64_t> only_;
  std::string directory_;
  sim::GeneratorParams params_;
  int jobs_;
  sim::ProgressFn progress_;
};

// The manipulation planner on the environment model: the workcell, the objects at their
// perceived poses (objects that are not localised keep the scenario's pose: they are obstacles
// the planner is told about only as well as the scenario knows them).
class EnvironmentTaskPlanner : public agent::TaskPlanner {
 public:
  EnvironmentTaskPlanner(const core::Scenario& scenario, unsigned seed);
  planning::ManipulationResult Plan(const perception::EnvironmentModel& environment,
                                    const std::vector<planning::SelectedGrasp>& grasps,
                                    const core::Vector7& q_now,
                                    const Eigen::Vector4d& hand_now) override;
  std::vector<core::Status> CheckGrasps(
      const perception::EnvironmentModel& environment, const std::string& object,
      const std::vector<planning::SelectedGrasp>& grasps) override;

 private:
  void UpdateWorld(const perception::EnvironmentModel& environment);
  const core::Scenario& scenario_;
  robot::ArmModel arm_;
  planning::LwrIk ik_;
  planning::CollisionWorld world_;
  unsigned seed_;
};

// The task of a hand-only trial: `object` resting at X_WO, the scenario's task poses from there,
// and its user wrenches (gravity acts in the trial's physics). One construction for the agent's
// trial and the physics benchmark's.
sim::TaskTrialSpec TaskTrialSpecOf(const core::Scenario& scenario, const core::ObjectSpec& object,
                                   const core::Pose& X_WO);

// The hand-only task trial (sim/task_trial.h) with the scenario's task and the planner's closing
// and carrying constants, so that the trial grasps and moves as the executed plan will.
class SimGraspTrialRunner : public agent::GraspTrialRunner {
 public:
  explicit SimGraspTrialRunner(const core::Scenario& scenario);
  agent::TrialVerdict Trial(const core::ObjectSpec& object, const core::Pose& X_WO,
                            const grasp::GraspRecord& g, const core::Wrench& weakest_O) override;
  const sim::TaskTrialParams& params() const { return params_; }

 private:
  const core::Scenario& scenario_;
  sim::TaskTrialParams params_;
};

}  // namespace wg::episode
