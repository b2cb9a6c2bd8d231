#include "robot/chain.h"

#include <stdexcept>

namespace wg::robot {

Chain::Chain(const KinematicTree& tree, const std::string& base, const std::string& tip)
    : base_(base), tip_(tip) {
  core::Pose X_acc = core::Pose::Identity();  // fixed transforms since the last movable joint
  for (int ji : tree.PathJoints(base, tip)) {
    const Joint& j = tree.joints()[ji];
    if (!j.movable()) {
      X_acc = X_acc * j.X_PJ;
      continue;
    }
    segments_.push_back({X_acc * j.X_PJ, j.axis, j.type == JointType::kPrismatic});
    names_.push_back(j.name);
    joints_.push_back(j);
    X_acc = core::Pose::Identity();
  }
  X_last_T_ = X_acc;
  const int n = num_joints();
  lower_.resize(n);
  upper_.resize(n);
  velocity_.resize(n);
  effort_.resize(n);
  for (int i = 0; i < n; ++i) {
    lower_(i) = joints_[i].limits.lower;
    upper_(i) = joints_[i].limits.upper;
    velocity_(i) = joints_[i].limits.velocity;
    effort_(i) = joints_[i].limits.effort;
  }
}

void Chain::CheckSize(const Eigen::VectorXd& q) const {
  if (q.size() != num_joints()) {
    throw std::invalid_argument("chain " + base_ + " -> " + tip_ + ": expected " +
                                std::to_string(num_joints()) + " joint values, got " +
                                std::to_string(q.size()));
  }
}

bool Chain::WithinLimits(const Eigen::VectorXd& q, double tol) const {
  CheckSize(q);
  for (int i = 0; i < num_joints(); ++i) {
    if (!(q(i) >= lower_(i) - tol && q(i) <= upper_(i) + tol)) return false;
  }
  return true;
}

core::Pose Chain::Fk(const Eigen::VectorXd& q) const {
  CheckSize(q);
  core::Pose X = core::Pose::Identity();
  for (int i = 0; i < num_joints(); ++i) {
    const Segment& s = segments_[i];
    X = X * s.X_prev_J;
    if (s.prismatic) {
      X.translation() += X.linear() * (q(i) * s.axis);
    } else {
      X.linear() = X.linear() * Eigen::AngleAxisd(q(i), s.axis).toRotationMatrix();
    }
  }
  return X * X_last_T_;
}

std::vector<core::Pose> Chain::FkFrames(const Eigen::VectorXd& q) const {
  CheckSize(q);
  std::vector<core::Pose> frames;
  frames.reserve(num_joints() + 1);
  core::Pose X = core::Pose::Identity();
  for (int i = 0; i < num_joints(); ++i) {
    const Segment& s = segments_[i];
    X = X * s.X_prev_J;
    if (s.prismatic) {
      X.translation() += X.linear() * (q(i) * s.axis);
    } else {
      X.linear() = X.linear() * Eigen::AngleAxisd(q(i), s.axis).toRotationMatrix();
    }
    frames.push_back(X);
  }
  frames.push_back(X * X_last_T_);
  return frames;
}

Jacobian Chain::GeometricJacobian(const Eigen::VectorXd& q) const {
  const std::vector<core::Pose> frames = FkFrames(q);
  const Eigen::Vector3d p_BT = frames.back().translation();
  Jacobian J(6, num_joints());
  for (int i = 0; i < num_joints(); ++i) {
    // the axis is fixed in the joint frame, so rotating the frame by q does not move it
    const Eigen::Vector3d a_B = frames[i].linear() * segments_[i].axis;
    if (segments_[i].prismatic) {
      J.col(i) << a_B, Eigen::Vector3d::Zero();
    } else {
      J.col(i) << a_B.cross(p_BT - frames[i].translation()), a_B;
    }
  }
  return J;
}

}  // namespace wg::robot
