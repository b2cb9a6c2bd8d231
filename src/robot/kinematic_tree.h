// A generic kinematic tree read from a URDF file with urdfdom: links, joints, limits, collision
// primitives and inertials, and forward kinematics of every link frame.
#pragma once

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/pose.h"

namespace wg::robot {

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

// URDF <limit>. Continuous joints have no position limits (lower = -inf, upper = +inf); a joint
// without a <limit> tag gets velocity = effort = +inf.
struct JointLimits {
  double lower = 0;     // [rad] or [m]
  double upper = 0;     // [rad] or [m]
  double velocity = 0;  // [rad/s] or [m/s]
  double effort = 0;    // [Nm] or [N]
};

// URDF <mimic>: q = multiplier * q(joint) + offset.
struct Mimic {
  std::string joint;
  double multiplier = 1;
  double offset = 0;
};

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;  // index into KinematicTree::links()
  int child_link = -1;
  // Pose of the joint frame J in the parent link frame P; at q = 0 the child link frame is J.
  core::Pose X_PJ = core::Pose::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit, in J; unused for fixed joints
  JointLimits limits;
  std::optional<Mimic> mimic;
  int dof = -1;  // index into the joint-value vector; -1 for fixed joints

  bool movable() const { return type != JointType::kFixed; }
  // Pose of the child link frame C in P for the joint value q (ignored for fixed joints).
  core::Pose ChildPose(double q) const;
};

enum class ShapeType { kBox, kCylinder, kSphere, kMesh };

// A URDF <collision> element. The shape's own frame G is given by X_LG in the link frame L;
// cylinders are along G's z, boxes are centred on G.
struct CollisionShape {
  std::string name;  // the <collision name=...> attribute, may be empty
  ShapeType type = ShapeType::kSphere;
  core::Pose X_LG = core::Pose::Identity();
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  // full edge lengths [m] (box)
  double radius = 0;                                   // [m] (cylinder, sphere)
  double length = 0;                                   // [m] (cylinder)
  std::string mesh_filename;                           // mesh only; loading meshes is not done here
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
};

// URDF <inertial>: mass, and the inertia tensor about the centre of mass in frame I (X_LI).
struct Inertial {
  core::Pose X_LI = core::Pose::Identity();
  double mass = 0;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

struct Link {
  std::string name;
  int parent_joint = -1;  // -1 for the root
  std::vector<int> child_joints;
  std::vector<CollisionShape> collisions;
  std::optional<Inertial> inertial;
};

// The tree. Links are stored depth-first from the root (the root is link 0, so every parent comes
// before its children); at each link the child joints are taken in the order of their names (the
// order urdfdom keeps). Joints are stored in the same depth-first order, and the joint-value vector
// ("dof order") holds one value for every movable joint (mimic joints included) in that order.
// For the LWR this is arm_0_joint .. arm_6_joint.
class KinematicTree {
 public:
  // Reads a URDF file. Throws core::InputError naming the file when it cannot be read or parsed,
  // or when a joint has an unsupported type (floating, planar).
  static KinematicTree FromUrdfFile(const std::string& path);
  // Parses URDF text; `source` names it in error messages.
  static KinematicTree FromUrdfString(const std::string& xml, const std::string& source);

  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }
  const std::vector<Link>& links() const { return links_; }
  const std::vector<Joint>& joints() const { return joints_; }
  int num_dofs() const { return static_cast<int>(dof_joints_.size()); }
  std::vector<std::string> DofNames() const;

  // Index lookups; Find* return -1 when absent, *Index throw core::InputError naming the file.
  int FindLink(const std::string& name) const;
  int FindJoint(const std::string& name) const;
  int LinkIndex(const std::string& name) const;
  int JointIndex(const std::string& name) const;
  const Link& link(const std::string& name) const { return links_[LinkIndex(name)]; }
  const Joint& joint(const std::string& name) const { return joints_[JointIndex(name)]; }

  // Position limits in dof order (+-inf for continuous joints).
  Eigen::VectorXd LowerLimits() const;
  Eigen::VectorXd UpperLimits() const;

  // A joint-value vector (dof order) from values by joint name; joints not named are 0. Throws
  // core::InputError for a name that is not a movable joint of this tree.
  Eigen::VectorXd PositionsFromMap(const std::map<std::string, double>& by_name) const;
  // Overwrites the values of mimic joints from the joints they follow.
  void ApplyMimic(Eigen::VectorXd* q) const;

  // X_RL for every link L (indexed like links()), R = the root link frame.
  // Precondition: q.size() == num_dofs(), else throws std::invalid_argument.
  std::vector<core::Pose> LinkPoses(const Eigen::VectorXd& q) const;
  // X_RL of one link; throws like LinkPoses and LinkIndex.
  core::Pose LinkPose(const Eigen::VectorXd& q, const std::string& link) const;
  // X_AB between two links at q.
  core::Pose RelativePose(const Eigen::VectorXd& q, const std::string& frame_a,
                          const std::string& frame_b) const;

  // Joint indices on the path from `ancestor` down to `descendant`, in order from the ancestor.
  // Throws core::InputError if a link is missing or `descendant` is not below `ancestor`.
  std::vector<int> PathJoints(const std::string& ancestor, const std::string& descendant) const;

 private:
  KinematicTree() = default;
  void CheckSize(const Eigen::VectorXd& q) const;

  std::string name_;
  std::string source_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<int> dof_joints_;
  std::map<std::string, int> link_index_;
  std::map<std::string, int> joint_index_;
};

}  // namespace wg::robot
