// A serial chain extracted from a KinematicTree between a base link B and a tip link T: FK, the
// geometric Jacobian and joint limits.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/pose.h"
#include "robot/kinematic_tree.h"

namespace wg::robot {

using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

class Chain {
 public:
  // The movable joints on the path base -> tip, in order from the base; fixed joints are folded
  // into constant transforms. Mimic joints count as independent joints here.
  // Throws core::InputError (naming the tree's file) when a link is missing or `tip` is not a
  // descendant of `base`.
  Chain(const KinematicTree& tree, const std::string& base, const std::string& tip);

  const std::string& base() const { return base_; }
  const std::string& tip() const { return tip_; }
  int num_joints() const { return static_cast<int>(segments_.size()); }
  const std::vector<std::string>& joint_names() const { return names_; }
  // The joints as in the tree (limits, axis, origin), in chain order.
  const std::vector<Joint>& joints() const { return joints_; }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  const Eigen::VectorXd& velocity_limits() const { return velocity_; }
  const Eigen::VectorXd& effort_limits() const { return effort_; }
  // Joint frame i at q = 0 in the previous joint frame (joint i-1 after its motion, or B for i =
  // 0), fixed joints folded in; and the tip T in the last joint frame. For structural checks (IK).
  const core::Pose& JointOrigin(int i) const { return segments_.at(i).X_prev_J; }
  const Eigen::Vector3d& JointAxis(int i) const { return segments_.at(i).axis; }
  const core::Pose& TipOffset() const { return X_last_T_; }
  // True when lower - tol <= q <= upper + tol for every joint.
  bool WithinLimits(const Eigen::VectorXd& q, double tol = 0) const;

  // X_BT. Precondition for all q arguments: q.size() == num_joints(), else std::invalid_argument.
  core::Pose Fk(const Eigen::VectorXd& q) const;
  // X_BJi of every joint frame Ji (after its motion), then X_BT last: num_joints() + 1 poses.
  std::vector<core::Pose> FkFrames(const Eigen::VectorXd& q) const;
  // Geometric Jacobian J (6 x n): [v; w] = J qdot with v the velocity of the tip origin and w the
  // angular velocity, both expressed in B (linear rows first).
  Jacobian GeometricJacobian(const Eigen::VectorXd& q) const;

 private:
  struct Segment {
    core::Pose X_prev_J;  // joint frame at q = 0 in the previous joint frame (or B)
    Eigen::Vector3d axis;
    bool prismatic = false;
  };
  void CheckSize(const Eigen::VectorXd& q) const;

  std::string base_, tip_;
  std::vector<Segment> segments_;
  core::Pose X_last_T_ = core::Pose::Identity();  // tip in the last joint frame
  std::vector<std::string> names_;
  std::vector<Joint> joints_;
  Eigen::VectorXd lower_, upper_, velocity_, effort_;
};

}  // namespace wg::robot
