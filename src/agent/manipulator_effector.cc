#include "agent/manipulator_effector.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/interpolation.h"

namespace wg::agent {

ManipulatorEffector::ManipulatorEffector(ArmInterface& arm, ManipulatorConfig config)
    : arm_(arm), config_(std::move(config)) {
  reading_ = arm_.Read();
}

void ManipulatorEffector::StartJoint(const core::MoveJointAction& action, double t_now) {
  reading_ = arm_.Read();
  if (action.s_q.empty()) {
    status_ = {EffectorState::kDone, ""};
    return;
  }
  // start from the commanded configuration when the arm follows it, so the setpoint stays
  // continuous
  const bool continuous =
      have_setpoint_ && setpoint_.mode == ArmControlMode::kJointImpedance &&
      (setpoint_.q_d - reading_.q).cwiseAbs().maxCoeff() < config_.joint_tolerance;
  times_ = {0.0};
  q_way_ = {continuous ? setpoint_.q_d : reading_.q};
  v_way_ = {Vector7::Zero()};
  for (const auto& w : action.s_q) {
    times_.push_back(times_.back() + w.t);
    q_way_.push_back(w.q);
    v_way_.push_back(w.qdot);
  }
  v_way_.back().setZero();  // come to rest at the end
  setpoint_.mode = ArmControlMode::kJointImpedance;
  setpoint_.joint_stiffness = action.stiffness.value_or(config_.joint_stiffness);
  setpoint_.joint_damping = action.damping.value_or(config_.joint_damping);
  t_start_ = t_now;
  t_end_ = t_now + times_.back();
  motion_ = Motion::kJoint;
  have_setpoint_ = true;
  max_error_ = 0;
  status_ = {EffectorState::kRunning, ""};
}

void ManipulatorEffector::StartTask(const core::MoveTaskAction& action, double t_now) {
  reading_ = arm_.Read();
  if (action.s_r.empty()) {
    status_ = {EffectorState::kDone, ""};
    return;
  }
  const bool continuous = have_setpoint_ && setpoint_.mode == ArmControlMode::kCartesianImpedance;
  times_ = {0.0};
  X_way_ = {continuous ? setpoint_.X_WE_d : reading_.X_WE};
  q_null_way_ = {reading_.q};
  for (const auto& w : action.s_r) {
    times_.push_back(times_.back() + w.t);
    X_way_.push_back(w.X_WE);
    q_null_way_.push_back(w.q.value_or(q_null_way_.back()));
  }
  pivot_E_ = action.pivot_E;
  setpoint_.mode = ArmControlMode::kCartesianImpedance;
  setpoint_.cartesian_stiffness =
      action.stiffness.value_or(grasping_ ? config_.grasping_stiffness : config_.free_stiffness);
  setpoint_.cartesian_damping = action.damping.value_or(config_.cartesian_damping);
  setpoint_.q_null = q_null_way_.front();
  t_start_ = t_now;
  t_end_ = t_now + times_.back();
  motion_ = Motion::kTask;
  have_setpoint_ = true;
  max_error_ = 0;
  status_ = {EffectorState::kRunning, ""};
}

void ManipulatorEffector::HoldHere() {
  reading_ = arm_.Read();
  setpoint_.mode = ArmControlMode::kJointImpedance;
  setpoint_.q_d = reading_.q;
  setpoint_.qdot_d.setZero();
  setpoint_.joint_stiffness = config_.joint_stiffness;
  setpoint_.joint_damping = config_.joint_damping;
  have_setpoint_ = true;
  motion_ = Motion::kNone;
  arm_.Command(setpoint_);
}

void ManipulatorEffector::Fail(const std::string& reason) {
  status_ = {EffectorState::kError, reason};
  HoldHere();  // stop commanding motion
}

void ManipulatorEffector::EstimateWrench() {
  // before the arm has been commanded its torque sensors read nothing meaningful
  if (!have_setpoint_) {
    wrench_E_.setZero();
    return;
  }
  // the full dynamic model's balance: tau_measured - tau_model = -J^T F_ext, so
  // F_ext = -(J^T)^+ (tau_measured - tau_model)
  const Vector7 tau_ext = reading_.tau_measured - reading_.tau_model;
  const Eigen::Matrix<double, 6, 7>& J = reading_.J_WE;
  const Eigen::Matrix<double, 6, 1> F_W = -(J * J.transpose()).ldlt().solve(J * tau_ext);
  const Eigen::Matrix3d R_EW = reading_.X_WE.linear().transpose();
  wrench_E_ << R_EW * F_W.head<3>(), R_EW * F_W.tail<3>();
}

EffectorStatus ManipulatorEffector::Step(double t_now) {
  reading_ = arm_.Read();
  if (!have_setpoint_) {
    HoldHere();
    return status_;
  }
  EstimateWrench();
  if (motion_ == Motion::kNone || status_.state == EffectorState::kError) {
    arm_.Command(setpoint_);
    return status_;
  }
  const double s = std::clamp(t_now - t_start_, 0.0, times_.back());
  size_t k = 1;
  while (k + 1 < times_.size() && s > times_[k]) ++k;
  const double T = times_[k] - times_[k - 1], u = s - times_[k - 1];
  char msg[160];
  if (motion_ == Motion::kJoint) {
    Vector7 q, v;
    core::HermiteAt(q_way_[k - 1], v_way_[k - 1], q_way_[k], v_way_[k], T, u, &q, &v);
    setpoint_.q_d = q;
    setpoint_.qdot_d = v;
    // the error against the current setpoint
    const Vector7 e = (setpoint_.q_d - reading_.q).cwiseAbs();
    int worst = 0;
    max_error_ = std::max(max_error_, e.maxCoeff(&worst));
    if (e(worst) > config_.joint_tolerance) {
      std::snprintf(
          msg, sizeof(msg),
          "joint %d (arm_%d_joint) tracking error %.4f rad exceeds the tolerance %.4f rad",
          worst + 1, worst, e(worst), config_.joint_tolerance);
      Fail(msg);
      return status_;
    }
  } else {
    const core::Pose X = core::InterpolatePose(X_way_[k - 1], X_way_[k], u / T, pivot_E_);
    // feed-forward twist of the interpolation
    const Vector6 twist =
        s < times_.back() ? core::InterpolationTwist(X_way_[k - 1], X_way_[k], u / T, T, pivot_E_)
                          : Vector6::Zero().eval();
    setpoint_.X_WE_d = X;
    setpoint_.twist_d = twist;
    // the null-space target follows the planned configurations (where the plan has them)
    setpoint_.q_null = q_null_way_[k - 1] + (q_null_way_[k] - q_null_way_[k - 1]) * (u / T);
    const Eigen::Vector3d dp = X.translation() - reading_.X_WE.translation();
    const double rot = core::RotationDistance(X.linear(), reading_.X_WE.linear());
    max_error_ = std::max(max_error_, dp.norm());
    if (dp.norm() > config_.position_tolerance) {
      int axis = 0;
      dp.cwiseAbs().maxCoeff(&axis);
      std::snprintf(msg, sizeof(msg),
                    "hand position error %.4f m (largest along world %c: %.4f m) exceeds the "
                    "tolerance %.4f m",
                    dp.norm(), "xyz"[axis], dp(axis), config_.position_tolerance);
      Fail(msg);
      return status_;
    }
    if (rot > config_.rotation_tolerance) {
      std::snprintf(msg, sizeof(msg), "hand rotation error %.4f rad exceeds the tolerance %.4f rad",
                    rot, config_.rotation_tolerance);
      Fail(msg);
      return status_;
    }
  }
  arm_.Command(setpoint_);
  if (t_now >= t_end_ + config_.settle_time) {
    status_ = {EffectorState::kDone, ""};
    motion_ = Motion::kNone;  // idle: keeps the final setpoint
  }
  return status_;
}

}  // namespace wg::agent
