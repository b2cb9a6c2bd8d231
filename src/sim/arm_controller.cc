#include "sim/arm_controller.h"

#include <Eigen/Dense>
#include <algorithm>
#include <string>
#include <vector>

#include "core/pose.h"
#include "sim/mujoco_handle.h"

namespace wg::sim {
namespace {
constexpr double kVelocityLimitDamping = 50.0;  // [Nm s/rad]
using RowMatrix = Eigen::Matrix<mjtNum, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
}  // namespace

const Vector7& ArmVelocityLimits() {
  static const Vector7 v =
      (Vector7() << 110, 110, 128, 128, 204, 184, 184).finished() * M_PI / 180.0;
  return v;
}

core::Pose SitePose(const mjData* d, int site) {
  core::Pose X = core::Pose::Identity();
  X.linear() =
      Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * site);
  X.translation() = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
  return X;
}

ArmController::ArmController(const mjModel* m) {
  for (int i = 0; i < 7; ++i) {
    const int j = RequireId(m, mjOBJ_JOINT, "arm_" + std::to_string(i) + "_joint");
    qpos_[i] = m->jnt_qposadr[j];
    dof_[i] = m->jnt_dofadr[j];
    act_[i] = RequireId(m, mjOBJ_ACTUATOR, "arm_" + std::to_string(i) + "_motor");
  }
  site_E_ = RequireId(m, mjOBJ_SITE, "hand_palm_site");
  site_F_ = RequireId(m, mjOBJ_SITE, "flange");
  jacp_.resize(3 * m->nv);
  jacr_.resize(3 * m->nv);
  inertial_.resize(m->nv);
}

Eigen::Matrix<double, 6, 7> ArmController::JacobianE(const mjModel* m, const mjData* d) const {
  mj_jacSite(m, d, jacp_.data(), jacr_.data(), site_E_);
  Eigen::Matrix<double, 6, 7> J;
  for (int i = 0; i < 7; ++i)
    for (int r = 0; r < 3; ++r) {
      J(r, i) = jacp_[r * m->nv + dof_[i]];
      J(r + 3, i) = jacr_[r * m->nv + dof_[i]];
    }
  return J;
}

Vector7 ArmController::LoadGravityTorque(const mjModel* m, const mjData* d) const {
  if (command_.load_mass <= 0) return Vector7::Zero();
  return LoadGravityTorque(JacobianE(m, d), SitePose(d, site_E_).linear(), m->opt.gravity[2]);
}

Vector7 ArmController::LoadGravityTorque(const Eigen::Matrix<double, 6, 7>& J_WE,
                                         const Eigen::Matrix3d& R_WE, double gravity_z) const {
  if (command_.load_mass <= 0) return Vector7::Zero();
  // the load's weight at its centre of mass, as a wrench on E about E's origin in the world
  const Eigen::Vector3d f_W(0, 0, command_.load_mass * gravity_z);
  Vector6 w_W;
  w_W << f_W, (R_WE * command_.load_com_E).cross(f_W);
  return -J_WE.transpose() * w_W;
}

void ArmController::Update(const mjModel* m, mjData* d) {
  Vector7 q, qd, bias, m_diag;
  for (int i = 0; i < 7; ++i) {
    q(i) = d->qpos[qpos_[i]];
    qd(i) = d->qvel[dof_[i]];
    bias(i) = d->qfrc_bias[dof_[i]];
    m_diag(i) = d->qM[m->dof_Madr[dof_[i]]];
  }
  const ArmCommand& c = command_;
  // E's Jacobian and pose, once per step, for the load's gravity and the Cartesian impedance
  Eigen::Matrix<double, 6, 7> J = Eigen::Matrix<double, 6, 7>::Zero();
  core::Pose X = core::Pose::Identity();
  if (c.load_mass > 0 || c.mode == ArmMode::kCartesianImpedance) {
    J = JacobianE(m, d);
    X = SitePose(d, site_E_);
  }
  bias += LoadGravityTorque(J, X.linear(), m->opt.gravity[2]);
  Vector7 tau = c.tau + bias;
  if (c.mode == ArmMode::kJointImpedance) {
    const Vector7 D =
        2.0 * c.joint_damping_ratio * (c.joint_stiffness.cwiseProduct(m_diag)).cwiseSqrt();
    tau += c.joint_stiffness.cwiseProduct(c.q_d - q) + D.cwiseProduct(c.qdot_d - qd);
  } else if (c.mode == ArmMode::kCartesianImpedance) {
    Vector6 e;
    e.head<3>() = c.X_WE_d.translation() - X.translation();
    e.tail<3>() = core::RotationVector(X.linear(), c.X_WE_d.linear());
    const Vector6 v = J * qd;
    // arm block of the joint-space inertia, for the operational-space inertia Lambda
    RowMatrix M_full(m->nv, m->nv);
    mj_fullM(m, M_full.data(), d->qM);
    Eigen::Matrix<double, 7, 7> M;
    for (int a = 0; a < 7; ++a)
      for (int b = 0; b < 7; ++b) M(a, b) = M_full(dof_[a], dof_[b]);
    const Eigen::Matrix<double, 7, 7> M_inv =
        M.ldlt().solve(Eigen::Matrix<double, 7, 7>::Identity());
    const Eigen::Matrix<double, 6, 6> Lambda_inv = J * M_inv * J.transpose();
    const Eigen::Matrix<double, 6, 6> Lambda =
        Lambda_inv.completeOrthogonalDecomposition().pseudoInverse();
    const Vector6 Dc =
        2.0 * c.cartesian_damping_ratio *
        (c.cartesian_stiffness.cwiseProduct(Lambda.diagonal().cwiseAbs())).cwiseSqrt();
    const Vector6 F = c.cartesian_stiffness.cwiseProduct(e) + Dc.cwiseProduct(c.twist_d - v);
    // dynamically consistent null space: N = I - J^T Jbar^T, Jbar = M^-1 J^T Lambda
    const Eigen::Matrix<double, 7, 6> Jbar = M_inv * J.transpose() * Lambda;
    const Eigen::Matrix<double, 7, 7> N =
        Eigen::Matrix<double, 7, 7>::Identity() - J.transpose() * Jbar.transpose();
    const Vector7 Dn = 2.0 * 0.7 * (c.null_stiffness * m_diag).cwiseSqrt();
    tau += J.transpose() * F + N * (c.null_stiffness * (c.q_null - q) - Dn.cwiseProduct(qd));
  }
  // KUKA velocity limits: brake a joint that runs faster than allowed
  const Vector7& vmax = ArmVelocityLimits();
  for (int i = 0; i < 7; ++i) {
    const double excess = std::abs(qd(i)) - vmax(i);
    if (excess > 0) tau(i) -= kVelocityLimitDamping * excess * (qd(i) > 0 ? 1 : -1);
  }
  for (int i = 0; i < 7; ++i) {
    const double lo = m->actuator_ctrlrange[2 * act_[i]],
                 hi = m->actuator_ctrlrange[2 * act_[i] + 1];
    last_tau_(i) = std::clamp(tau(i), lo, hi);
    d->ctrl[act_[i]] = last_tau_(i);
  }
}

ArmState ArmController::State(const mjModel* m, const mjData* d) const {
  ArmState s;
  // the inertial torques of the last step's accelerations, M qacc (the arm's rows, hand included)
  mj_mulM(m, d, inertial_.data(), d->qacc);
  for (int i = 0; i < 7; ++i) {
    s.q(i) = d->qpos[qpos_[i]];
    s.qdot(i) = d->qvel[dof_[i]];
    s.tau_model(i) = d->qfrc_bias[dof_[i]] + inertial_[dof_[i]];
    // the LWR's torque sensors sit behind the gears ("a torque sensor is integrated into each
    // link", DLR's page on its Lightweight Robot, the LWR 4's origin): they measure what reaches
    // the link, the motor's torque less the joint's friction (the model's damping, MuJoCo's
    // passive force)
    s.tau_measured(i) = d->actuator_force[act_[i]] + d->qfrc_passive[dof_[i]];
  }
  s.tau_model += LoadGravityTorque(m, d);
  s.tau_commanded = last_tau_;
  s.X_WF = SitePose(d, site_F_);
  s.X_WE = SitePose(d, site_E_);
  return s;
}

}  // namespace wg::sim
