// One run of the embodied agent on the simulated workcell: the scenario's objects, camera, arm
// and hand in MuJoCo, the agent's FSM wired to them, the grasp database and the planner, stepped
// in lockstep (one control step per physics step) until the FSM ends and the object has been
// held for a while; the verdict comes from the simulator's truth, not the agent's belief.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "agent/control_subsystem.h"
#include "core/pose.h"
#include "core/scenario.h"
#include "episode/physics_verdict.h"
#include "sim/grasp_generator.h"
#include "sim/simulation.h"

namespace wg::episode {

struct EpisodeOptions {
  std::string grasp_db_dir = "out/grasps";  // one grasp database file per object
  int jobs = 2;                             // threads for grasp generation
  double hold = 1.0;       // simulated seconds after the FSM ends, for the physics verdict
  double max_time = 90.0;  // simulated-time limit [s]
  double noise = 0;        // Gaussian pixel noise of the camera [grey levels]
  // B_plan re-simulates the planner's choice in the hand-only task trial before committing
  // (false: the paper's choice, unchecked).
  bool grasp_trials = true;
  // When no grasp of G yields a plan that passes its trial, B_plan may set the object down turned
  // and plan again (agent/regrasp.h).
  bool regrasp = true;
  // G is only this grasp of the object's database (see DatabaseGraspSource::KeepOnly).
  std::optional<int64_t> only_grasp;
  // The video: none when `video` is empty; the scenario's camera when `video_camera` is empty.
  std::string video, video_camera;
  double fps = 30;
  int width = 640, height = 480;
  // Called while a missing grasp set is generated (the caller's progress bar); may be empty.
  sim::ProgressFn progress;
  // Called once per step with the state the next physics step starts from (the agent's commands
  // and the task's wrench set), for tests and tools that watch the physics; may be empty.
  std::function<void(const sim::Simulation&)> on_step;
};

// How the FSM ended. A run that did not finish within max_time is a failure of the behaviour it
// was in.
struct EpisodeOutcome {
  bool success = false;
  bool finished = false;         // the FSM reached success or failure within max_time
  std::string failed_behaviour;  // empty on success
  std::string reason;
  std::optional<double> failure_time;  // simulated [s], when a behaviour failed
};

struct EpisodeTimings {
  double total_wall_seconds = 0;
  double simulated_seconds = 0;
  double physics_real_time_factor = 0;  // simulated time over the wall time of physics steps
  // Per record of the history: the real wall time while that behaviour was the agent's, its own
  // computation plus the physics, rendering and bookkeeping of the steps it was active in (a
  // behaviour's own wall_seconds counts only its transition functions).
  std::vector<double> behaviour_wall_seconds;
};

struct VideoSummary {
  std::string path;
  int frames = 0;
};

// The grasp as executed against the stored one, from the simulator's truth at the moment the
// Grasp action took alpha: the hand pose in the object frame and the hand parts touching.
struct GraspExecution {
  core::PoseError X_OE_error;                          // true X_OE against the stored X_OE
  Eigen::Vector3d offset_E = Eigen::Vector3d::Zero();  // the true E's origin in the stored E [m]
  std::vector<std::string> parts_touching;             // "palm", "f1", "f2", "f3"
  std::vector<std::string> stored_parts;               // the parts of the stored contacts
};

// The agent's load-data determination against the truth: the object's mass from the scenario and
// its centre of mass in E from the simulator at the end of the still phase (for the report only;
// the agent never sees them).
struct LoadCheck {
  agent::LoadIdentification identification;
  double true_mass = 0;                                  // [kg]
  Eigen::Vector3d true_com_E = Eigen::Vector3d::Zero();  // [m]
  // the camera's in-hand localisation of the same still phase against the true X_OE
  std::optional<agent::InHandLocalisation> in_hand;
  core::Pose true_X_OE = core::Pose::Identity();
  std::optional<agent::LoadRecheck> recheck;  // the wrist's look after the carry, once it ran
};

struct EpisodeResult {
  core::Scenario scenario;  // as run
  EpisodeOutcome outcome;
  std::vector<agent::BehaviourRecord> history;
  agent::Memory memory;                            // the agent's internal memory at the end
  std::string grasp_database;                      // the database file of the task's object
  std::map<std::string, core::Pose> X_WO_initial;  // every object's true pose at t = 0
  // every object's true pose when B_env last perceived it (t = 0, or after a regrasp's placement)
  std::map<std::string, core::Pose> X_WO_perceived;
  PhysicsVerdict physics;
  std::optional<GraspExecution> grasp_execution;  // when the Grasp action ran
  std::optional<LoadCheck> load;                  // when the load-data determination ended
  EpisodeTimings timings;
  std::optional<VideoSummary> video;
};

// Throws core::InputError when the scenario has no task, options.hold < 0, the video camera is
// unknown or the grasp database is foreign or unreadable; std::runtime_error when no encoder can
// write the video; sim::SimulationError when the physics diverges or overflows a buffer, which is
// never an outcome (the unfinished video is removed). Expected failures of the run (nothing seen,
// no plan, slipped) are outcomes.
EpisodeResult RunEpisode(const core::Scenario& scenario, const EpisodeOptions& options);

}  // namespace wg::episode
