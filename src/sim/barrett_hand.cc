#include "sim/barrett_hand.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "sim/mujoco_handle.h"

namespace wg::sim {
std::string HandControllerParams::Serialise() const {
  const double fields[] = {torque_per_amp,   motor_kp,         motor_kd,       spread_kp,
                           spread_kd,        brake_kp,         brake_kd,       brake_max,
                           preload_fraction, breakaway_torque, breakaway_time, blocked_speed,
                           angle_tolerance,  reset_velocity,   reset_current};
  // a field added to the struct but not listed above fails here, not silently in the key
  static_assert(sizeof(HandControllerParams) == sizeof(fields),
                "HandControllerParams::Serialise must list every field");
  std::ostringstream s;
  s.precision(17);
  for (double x : fields) s << x << " ";
  return s.str();
}

BarrettHandController::BarrettHandController(mjModel* m, const HandControllerParams& params)
    : m_(m), params_(params) {
  auto joint = [&](const std::string& n) { return RequireId(m, mjOBJ_JOINT, n); };
  const int spread = joint("hand_spread_1_joint");
  spread_qpos_ = m->jnt_qposadr[spread];
  spread_dof_ = m->jnt_dofadr[spread];
  spread_act_ = RequireId(m, mjOBJ_ACTUATOR, "hand_spread_motor");
  for (int k = 0; k < 3; ++k) {
    const std::string f = "hand_f" + std::to_string(k + 1);
    Finger& fi = fingers_[k];
    const int pj = joint(f + "_proximal_joint"), dj = joint(f + "_distal_joint");
    fi.prox_qpos = m->jnt_qposadr[pj];
    fi.prox_dof = m->jnt_dofadr[pj];
    fi.dist_qpos = m->jnt_qposadr[dj];
    fi.dist_dof = m->jnt_dofadr[dj];
    fi.prox_act = RequireId(m, mjOBJ_ACTUATOR, f + "_proximal_motor");
    fi.dist_act = RequireId(m, mjOBJ_ACTUATOR, f + "_distal_motor");
    fi.coupling_eq = RequireId(m, mjOBJ_EQUALITY, f + "_coupling");
  }
}

void BarrettHandController::Reset(mjData* d, const Eigen::Vector4d& q) {
  const int spread2 = m_->jnt_qposadr[RequireId(m_, mjOBJ_JOINT, "hand_spread_2_joint")];
  d->qpos[spread_qpos_] = d->qpos[spread2] = q(0);
  for (int k = 0; k < 3; ++k) {
    Finger& f = fingers_[k];
    d->qpos[f.prox_qpos] = q(k + 1);
    d->qpos[f.dist_qpos] = robot::barrett::CoupledDistal(q(k + 1));
    f.broken = false;
    f.q_hold = q(k + 1);
    f.blocked_time = 0;
    f.tau_locked = 0;
    m_->eq_active[f.coupling_eq] = 1;
  }
  theta_ = q;
  theta_dot_.setZero();
  // the limits of a previous command would make a reset hand depend on what it did before
  command_ = HandCommand();
  command_.max_velocity.setConstant(params_.reset_velocity);
  command_.max_current.setConstant(params_.reset_current);
  command_.target = q;
}

void BarrettHandController::SetCommand(const HandCommand& command) {
  command_ = command;
  command_.target(0) = std::clamp(command.target(0), 0.0, kSpreadMax);
  for (int k = 1; k < 4; ++k) command_.target(k) = std::clamp(command.target(k), 0.0, kProximalMax);
}

double BarrettHandController::MotorTorque(double theta, double theta_dot, double q, double qdot,
                                          double limit) const {
  return std::clamp(params_.motor_kp * (theta - q) + params_.motor_kd * (theta_dot - qdot), -limit,
                    limit);
}

void BarrettHandController::Update(mjData* d, double dt) {
  // motor setpoints: rate-limited towards the target
  for (int k = 0; k < 4; ++k) {
    const double step = std::clamp(command_.target(k) - theta_(k), -command_.max_velocity(k) * dt,
                                   command_.max_velocity(k) * dt);
    theta_(k) += step;
    theta_dot_(k) = dt > 0 ? step / dt : 0.0;
  }
  // spread
  {
    const double q = d->qpos[spread_qpos_], qd = d->qvel[spread_dof_];
    const double limit = command_.max_current(0) * params_.torque_per_amp;
    torque_(0) =
        std::clamp(params_.spread_kp * (theta_(0) - q) + params_.spread_kd * (theta_dot_(0) - qd),
                   -limit, limit);
    d->ctrl[spread_act_] = torque_(0);
  }
  for (int k = 0; k < 3; ++k) {
    Finger& f = fingers_[k];
    const double th = theta_(k + 1), thd = theta_dot_(k + 1);
    const double q = d->qpos[f.prox_qpos], qd = d->qvel[f.prox_dof];
    const double limit = command_.max_current(k + 1) * params_.torque_per_amp;
    double tau_prox = 0, tau_dist = 0;
    if (!f.broken) {
      const double tau_motor = MotorTorque(th, thd, q, qd, limit);
      // worm brake: closing (setpoint ahead) holds the largest angle reached; opening releases it
      const bool closing = th >= q - params_.angle_tolerance;
      f.q_hold = closing ? std::max(f.q_hold, q) : q;
      const double brake =
          closing && q < f.q_hold
              ? std::clamp(params_.brake_kp * (f.q_hold - q) - params_.brake_kd * qd, 0.0,
                           params_.brake_max)
              : 0;
      // the worm keeps the preload it was wound to while blocked, even if the current drops
      if (closing && std::abs(qd) < params_.blocked_speed &&
          tau_motor >= params_.preload_fraction * limit && limit > 0)
        f.tau_locked = std::max(f.tau_locked, tau_motor);
      if (!closing) f.tau_locked = 0;
      tau_prox = (closing ? std::max(tau_motor, f.tau_locked) : tau_motor) + brake;
      // TorqueSwitch: blocked proximal link under the breakaway torque
      const bool blocked =
          std::abs(qd) < params_.blocked_speed && tau_motor >= params_.breakaway_torque && th > q;
      f.blocked_time = blocked ? f.blocked_time + dt : 0;
      if (f.blocked_time >= params_.breakaway_time &&
          d->qpos[f.dist_qpos] < kDistalMax - params_.angle_tolerance) {
        f.broken = true;
        f.q_break = q;
        m_->eq_active[f.coupling_eq] = 0;
      }
      torque_(k + 1) = tau_motor;
    }
    if (f.broken) {
      // the proximal link is locked by its worm at the break angle; the motor drives the distal
      tau_prox = std::clamp(params_.brake_kp * (f.q_break - q) - params_.brake_kd * qd,
                            -params_.brake_max, params_.brake_max);
      const double qdist = d->qpos[f.dist_qpos], qdist_d = d->qvel[f.dist_dof];
      tau_dist = MotorTorque(robot::barrett::CoupledDistal(th), robot::barrett::CoupledDistal(thd),
                             qdist, qdist_d, limit);
      torque_(k + 1) = tau_dist;
      if (th < f.q_break - params_.angle_tolerance) {
        // re-engage on opening: the distal has been driven back to th / 3, close to q_break / 3
        f.broken = false;
        f.q_hold = q;
        f.blocked_time = 0;
        f.tau_locked = 0;
        m_->eq_active[f.coupling_eq] = 1;
        tau_dist = 0;
      }
    }
    d->ctrl[f.prox_act] = tau_prox;
    d->ctrl[f.dist_act] = tau_dist;
  }
}

HandState BarrettHandController::State(const mjData* d) const {
  HandState s;
  s.q(0) = d->qpos[spread_qpos_];
  for (int k = 0; k < 3; ++k) {
    s.q(k + 1) = d->qpos[fingers_[k].prox_qpos];
    s.q_distal(k) = d->qpos[fingers_[k].dist_qpos];
    s.broken_away[k] = fingers_[k].broken;
  }
  s.setpoint = theta_;
  s.torque = torque_;
  return s;
}

}  // namespace wg::sim
