// The simulated KUKA LWR 4+ controller (the real effector E_man), with the KUKA controller's modes:
// - joint impedance: tau = K (q_d - q) + D (qdot_d - qdot) + b(q, qdot), b = MuJoCo's bias forces
// of
//   the arm's joints (gravity, Coriolis), which include the known hand as tool load but not a
//   grasped object (a separate free body), as the KUKA's model compensates the configured tool
//   only;
// - Cartesian impedance about a commanded pose of the hand frame E:
//   tau = J^T (K_c e - D_c v) + N (K_n (q_n - q) - D_n qdot) + b, e = [p_d - p; axis-angle of R_d
//   R^T];
// - torque pass-through: tau = tau_cmd + b.
// In every mode b also holds the gravity torques of the commanded load data (a mass with its
// centre of mass in E, as the KUKA controller's configured load), -J_c^T m g; the wrench estimate
// from tau_measured - tau_model then excludes the load, as the KUKA's does.
// Damping follows KUKA's normalised damping ratio: D_i = 2 zeta sqrt(K_i M_ii) (joint) and
// D_c = 2 zeta sqrt(K_c Lambda_ii) with the operational-space inertia Lambda (Cartesian).
// Limits: torques are clamped to the KUKA maxima by the actuators' ctrlrange; a joint faster than
// its KUKA velocity limit is braked by a viscous term kVelocityLimitDamping (qdot - qdot_max).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/pose.h"

namespace wg::sim {

using Vector7 = Eigen::Matrix<double, 7, 1>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

enum class ArmMode { kJointImpedance, kCartesianImpedance, kTorque };

// KUKA LWR 4+ joint velocity limits [rad/s] (110, 110, 128, 128, 204, 184, 184 deg/s).
const Vector7& ArmVelocityLimits();

struct ArmCommand {
  ArmMode mode = ArmMode::kJointImpedance;
  Vector7 q_d = Vector7::Zero();
  Vector7 qdot_d = Vector7::Zero();
  Vector7 joint_stiffness =
      (Vector7() << 1000, 1000, 800, 800, 400, 300, 200).finished();  // Nm/rad
  double joint_damping_ratio = 0.7;
  core::Pose X_WE_d = core::Pose::Identity();  // hand frame E in the world
  Vector6 twist_d = Vector6::Zero();           // [v; omega] of E in the world (feed-forward)
  Vector6 cartesian_stiffness = (Vector6() << 1000, 1000, 1000, 300, 300, 300).finished();
  double cartesian_damping_ratio = 0.7;
  Vector7 q_null = Vector7::Zero();  // Cartesian mode: null-space rest configuration
  double null_stiffness = 20;        // [Nm/rad]
  Vector7 tau = Vector7::Zero();     // torque mode (and feed-forward in the others)
  double load_mass = 0;              // [kg] load data: the load's mass ...
  Eigen::Vector3d load_com_E = Eigen::Vector3d::Zero();  // ... and its centre of mass in E [m]
};

struct ArmState {
  Vector7 q, qdot;
  Vector7 tau_commanded;  // what the controller asked of the motors (after limits)
  // joint torque sensors, on the link side of the gears: the motor torque less joint friction
  Vector7 tau_measured;
  // the controller's dynamic model torque M(q) qddot + b(q, qdot) (KUKA's external torque
  // estimate uses the full model, so the estimate holds while the arm moves, not only at rest)
  Vector7 tau_model;
  core::Pose X_WF;  // flange
  core::Pose X_WE;  // hand frame E
};

class ArmController {
 public:
  // Looks the arm's joints, actuators and the hand site up by name; throws std::runtime_error.
  explicit ArmController(const mjModel* m);

  void SetCommand(const ArmCommand& command) { command_ = command; }
  const ArmCommand& command() const { return command_; }
  // Writes the arm's actuator controls of `d`. Call after mj_forward-level quantities are current
  // (MuJoCo's mj_step1 or the previous step's mj_step).
  void Update(const mjModel* m, mjData* d);
  ArmState State(const mjModel* m, const mjData* d) const;
  // Jacobian (6 x 7, linear rows first) of the hand frame E in the world.
  Eigen::Matrix<double, 6, 7> JacobianE(const mjModel* m, const mjData* d) const;
  // The joint torques that hold the commanded load data against gravity (zero without a load).
  Vector7 LoadGravityTorque(const mjModel* m, const mjData* d) const;

  const std::array<int, 7>& dofs() const { return dof_; }
  const std::array<int, 7>& qpos() const { return qpos_; }

 private:
  // The same from E's Jacobian and orientation, for a step that has them already.
  Vector7 LoadGravityTorque(const Eigen::Matrix<double, 6, 7>& J_WE, const Eigen::Matrix3d& R_WE,
                            double gravity_z) const;

  ArmCommand command_;
  std::array<int, 7> qpos_{}, dof_{}, act_{};
  int site_E_ = -1, site_F_ = -1;
  Vector7 last_tau_ = Vector7::Zero();
  // scratch of nv (the Jacobian's rows, M qacc), sized once: State and JacobianE run every step
  mutable std::vector<mjtNum> jacp_, jacr_, inertial_;
};

core::Pose SitePose(const mjData* d, int site);

}  // namespace wg::sim
