// What the control subsystem c_V needs from outside the agent, as interfaces so that the FSM is
// tested with fakes and wired to the simulator, the grasp database and the planner in the app:
// - the virtual receptor r_cam's output buffer: marker observations <mi, X_WM>;
// - the grasp set G of an object (read from the database; generated first when missing);
// - the manipulation task planner (paper IV-C steps 1-5) over G_best in the environment model.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/status.h"
#include "grasp/grasp.h"
#include "perception/environment_model.h"
#include "perception/marker_pose.h"
#include "planning/manipulation_planner.h"
#include "robot/tactile_pads.h"

namespace wg::agent {

// A grasp of G as the planner takes it, with its task-oriented quality M.
inline planning::SelectedGrasp PlannerGrasp(const grasp::GraspRecord& g, double M) {
  return {static_cast<int>(g.id), g.X_OE, g.q_pre, g.q_gr, M};
}

// Virtual receptor r_cam: one camera frame's markers, <mi, X_WM> with detection quality.
class MarkerReceptor {
 public:
  virtual ~MarkerReceptor() = default;
  virtual std::vector<perception::MarkerObservation> Sense() = 0;
};

struct GraspSet {
  core::Status status;  // fails with a reason (no database, generation impossible, ...)
  std::vector<grasp::GraspRecord> grasps;
  bool generated = false;  // the set was generated during this call
};

class GraspSource {
 public:
  virtual ~GraspSource() = default;
  // The grasp set of an object; `progress(done, total)` may be called while generating.
  virtual GraspSet Load(const core::ObjectSpec& object,
                        const std::function<void(int, int)>& progress) = 0;
};

// The manipulation planner: `grasps` are G_best in order of M, with the object pose and the other
// objects taken from the environment model; `task`'s poses are relative to the task object's pose
// there (the scenario's task, or a regrasp's placement or task from the placed pose); with
// `release` the hand lets go at the task's last pose and backs away (the placement); q_now and
// hand_now from the effectors' buffers.
class TaskPlanner {
 public:
  virtual ~TaskPlanner() = default;
  virtual planning::ManipulationResult Plan(const perception::EnvironmentModel& environment,
                                            const core::TaskSpec& task, bool release,
                                            const std::vector<planning::SelectedGrasp>& grasps,
                                            const core::Vector7& q_now,
                                            const Eigen::Vector4d& hand_now) = 0;
  // Whether each grasp can be reached at all in the environment: the hand at the object's pose
  // (in preshape and at contact) clear of the static workcell. Default: every grasp can.
  virtual std::vector<core::Status> CheckGrasps(
      const perception::EnvironmentModel& environment, const std::string& object,
      const std::vector<planning::SelectedGrasp>& grasps) {
    (void)environment, (void)object;
    return std::vector<core::Status>(grasps.size());
  }
};

// The physics check of a grasp before the agent commits to it: the hand-only task trial
// (sim/task_trial.h) of grasp `g` on `object` resting at the perceived X_WO, through `task`'s
// poses and wrenches; `weakest_O` is the wrench of W (object frame) with the grasp's lowest WQ.
struct TrialVerdict {
  bool passed = false;     // held the task, with the safety factor as margin
  bool held_task = false;  // held the task itself
  double k_star = 0;       // measured margin: extra multiples of the weakest wrench held
  double safety_factor = 0;
  double drift_m = 0, drift_deg = 0;  // worst object-to-hand drift through the task
  // the drift within the task's tolerance (ControlSubsystem: nothing corrects it in the run)
  bool within_tolerance = true;
  double normal_force = 0;  // [N] squeeze after closing
  int contacts = 0;
  // the tactile cells after closing, when the runner reads them: a grasp that leaves every pad
  // untouched cannot be verified by the pads (B_grver)
  std::optional<Eigen::Matrix<double, robot::tactile::kTactileCells, 1>> psi_closed;
  double closed_offset_m = 0, closed_offset_deg = 0;  // hand in O after closing vs the stored X_OE
  double simulated_seconds = 0, wall_seconds = 0;
  std::string reason;  // why it did not pass
};

class GraspTrialRunner {
 public:
  virtual ~GraspTrialRunner() = default;
  virtual TrialVerdict Trial(const core::ObjectSpec& object, const core::Pose& X_WO,
                             const core::TaskSpec& task, const grasp::GraspRecord& g,
                             const core::Wrench& weakest_O) = 0;
};

}  // namespace wg::agent
