#include "robot/arm_model.h"

#include <fstream>

#include "core/data_dir.h"
#include "core/error.h"

namespace wg::robot {
namespace {

// The pose of `to` in `from` through fixed joints only.
core::Pose FixedPose(const KinematicTree& tree, const std::string& from, const std::string& to) {
  core::Pose X = core::Pose::Identity();
  for (int ji : tree.PathJoints(from, to)) {
    const Joint& j = tree.joints()[ji];
    if (j.movable()) {
      throw core::InputError(tree.source(), "joint " + j.name,
                             "is movable, but lies between '" + from + "' and '" + to + "'");
    }
    X = X * j.X_PJ;
  }
  return X;
}

}  // namespace

std::string DefaultArmUrdf() { return core::DataPath("models/lwr4plus.urdf"); }
std::string DefaultHandUrdf() { return core::DataPath("models/barrett_hand.urdf"); }

ArmModel::ArmModel(const ArmModelConfig& config)
    : config_(config),
      tree_(KinematicTree::FromUrdfFile(config.arm_urdf)),
      chain_(tree_, config.base_link, config.flange_link) {
  if (chain_.num_joints() != kNumJoints) {
    throw core::InputError(config.arm_urdf, "link " + config.flange_link,
                           "chain from '" + config.base_link + "' has " +
                               std::to_string(chain_.num_joints()) + " movable joints, expected 7");
  }
  if (config.hand_urdf.empty()) return;
  if (!config.hand_required && !std::ifstream(config.hand_urdf)) return;
  hand_tree_ = KinematicTree::FromUrdfFile(config.hand_urdf);
  const KinematicTree& hand = *hand_tree_;
  const Joint& adapter = hand.joint(config.hand_adapter_joint);
  const std::string& e_link = hand.links()[adapter.child_link].name;
  X_FE_ = FixedPose(hand, config.hand_mount_link, e_link);
  if (hand.FindLink(config.hand_grasp_link) >= 0) {
    X_EG_ = FixedPose(hand, e_link, config.hand_grasp_link);
  }
}

}  // namespace wg::robot
