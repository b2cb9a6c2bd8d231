// The LWR 4+ arm as the planner and the simulator see it: the chain arm base B -> flange F from
// models/lwr4plus.urdf, and the fixed hand transform X_FE (flange -> hand frame E, z = approach)
// from models/barrett_hand.urdf's hand_adapter_joint.
#pragma once

#include <optional>
#include <string>

#include "core/pose.h"
#include "robot/chain.h"
#include "robot/kinematic_tree.h"

namespace wg::robot {

std::string DefaultArmUrdf();   // <data dir>/models/lwr4plus.urdf (core/data_dir.h)
std::string DefaultHandUrdf();  // <data dir>/models/barrett_hand.urdf

using ArmJacobian = Eigen::Matrix<double, 6, 7>;

struct ArmModelConfig {
  std::string arm_urdf = DefaultArmUrdf();
  std::string base_link = "arm_base_link";
  std::string flange_link = "flange";
  // The hand: its root link coincides with the flange; E is the child link of the adapter joint
  // (found through fixed joints only). An empty path means no hand (X_FE = identity).
  std::string hand_urdf = DefaultHandUrdf();
  // When false, a hand_urdf that does not exist is treated as no hand (the hand model is being
  // written); when true a missing file throws.
  bool hand_required = false;
  std::string hand_mount_link = "hand_mount_link";
  std::string hand_adapter_joint = "hand_adapter_joint";
  std::string hand_grasp_link = "hand_grasp_link";  // optional; X_EG when present
};

class ArmModel {
 public:
  static constexpr int kNumJoints = 7;

  // Throws core::InputError naming the file and the link/joint when a file is unreadable or
  // invalid, a named link or joint is missing, the arm chain does not have 7 movable joints, or
  // the hand's mount -> E path contains a movable joint.
  explicit ArmModel(const ArmModelConfig& config = {});

  const KinematicTree& tree() const { return tree_; }
  const Chain& chain() const { return chain_; }
  const ArmModelConfig& config() const { return config_; }
  // The hand tree, for FK of every finger link; absent when no hand URDF was loaded.
  const std::optional<KinematicTree>& hand_tree() const { return hand_tree_; }
  bool has_hand() const { return hand_tree_.has_value(); }

  const core::Pose& X_FE() const { return X_FE_; }
  // Pose of hand_grasp_link in E (identity when the hand or the link is absent).
  const core::Pose& X_EG() const { return X_EG_; }

  core::Vector7 lower() const { return chain_.lower(); }
  core::Vector7 upper() const { return chain_.upper(); }
  core::Vector7 velocity_limits() const { return chain_.velocity_limits(); }
  core::Vector7 effort_limits() const { return chain_.effort_limits(); }
  bool WithinLimits(const core::Vector7& q, double tol = 0) const {
    return chain_.WithinLimits(q, tol);
  }

  core::Pose FlangePose(const core::Vector7& q) const { return chain_.Fk(q); }        // X_BF
  core::Pose HandPose(const core::Vector7& q) const { return chain_.Fk(q) * X_FE_; }  // X_BE
  // Geometric Jacobian of the flange origin in B (linear rows first).
  ArmJacobian FlangeJacobian(const core::Vector7& q) const { return chain_.GeometricJacobian(q); }

  // The flange target X_BF of a hand target X_BE.
  core::Pose FlangeFromHand(const core::Pose& X_BE) const { return X_BE * X_FE_.inverse(); }

 private:
  ArmModelConfig config_;
  KinematicTree tree_;
  Chain chain_;
  std::optional<KinematicTree> hand_tree_;
  core::Pose X_FE_ = core::Pose::Identity();
  core::Pose X_EG_ = core::Pose::Identity();
};

}  // namespace wg::robot
