// Physics-based grasp success: does a stored grasp resist, in simulation, the force its GWS says it
// resists? The hand-only model with the object free (no gravity): the hand closes from the stored
// preshape at the stored pose with the real gripper model, then a force through the object's
// centre of mass, along a direction fixed in the object frame, rises at a constant rate until the
// object slips in the hand. The GWS predicts the breakaway force: WQ of the unit force (sum of
// normal forces <= 1 N) times the total normal force the hand applies at stall (the L1 GWS bounds
// the sum of normal forces to 1 N, so WQ has units of a multiplier per newton of squeeze).
#pragma once

#include <string>

#include "grasp/grasp.h"
#include "sim/hand_simulation.h"

namespace wg::sim {

struct GraspTrialParams {
  double close_velocity = 2.0;   // [rad/s], as the generator closes
  double close_current = 1.5;    // [A]
  double stall_speed = 0.05;     // [rad/s]
  double stall_time = 0.03;      // [s]
  double close_timeout = 2.0;    // [s]
  double settle_time = 0.2;      // [s] after stall, before pulling
  double ramp = 10.0;            // [N/s] of the pulling force
  double max_force = 60.0;       // [N]: a grasp holding this counts as holding it
  double slip_distance = 0.003;  // [m] object moved in the hand: slipped
  double slip_angle_deg = 3.0;   // [deg]
};

struct GraspTrial {
  int64_t grasp_id = 0;
  double normal_force = 0;  // [N] total hand-object normal force at stall
  double wq_unit = 0;  // WQ of a 1 N force along the pull direction (GWS of the stored contacts)
  double predicted_force = 0;  // wq_unit * normal_force [N]
  double slip_force = 0;       // [N] force at which the object slipped (max_force if it never did)
  bool held_to_max = false;
  bool valid = false;  // false: the object was lost while closing (reason says)
  std::string reason;
};

// Runs one trial. `pull_O` is the direction of the external force in the object frame (a unit
// vector, e.g. gravity in O for a lift). `hs` must be a free-object HandSimulation of the grasp's
// object. Throws std::runtime_error when the simulation diverges.
GraspTrial RunGraspTrial(HandSimulation& hs, const grasp::GraspRecord& grasp,
                         const Eigen::Vector3d& pull_O, const GraspTrialParams& params = {});

}  // namespace wg::sim
