#include "robot/kinematic_tree.h"

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/error.h"

namespace wg::robot {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

core::Pose ToPose(const urdf::Pose& p) {
  core::Pose X = core::Pose::Identity();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

CollisionShape ToShape(const urdf::Collision& c, const std::string& source,
                       const std::string& link) {
  CollisionShape s;
  s.name = c.name;
  s.X_LG = ToPose(c.origin);
  if (!c.geometry) throw core::InputError(source, "link " + link, "collision without geometry");
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*c.geometry);
      s.type = ShapeType::kBox;
      s.box_size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& y = static_cast<const urdf::Cylinder&>(*c.geometry);
      s.type = ShapeType::kCylinder;
      s.radius = y.radius;
      s.length = y.length;
      break;
    }
    case urdf::Geometry::SPHERE:
      s.type = ShapeType::kSphere;
      s.radius = static_cast<const urdf::Sphere&>(*c.geometry).radius;
      break;
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*c.geometry);
      s.type = ShapeType::kMesh;
      s.mesh_filename = m.filename;
      s.mesh_scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
      break;
    }
  }
  return s;
}

}  // namespace

core::Pose Joint::ChildPose(double q) const {
  switch (type) {
    case JointType::kRevolute:
    case JointType::kContinuous:
      return X_PJ * Eigen::AngleAxisd(q, axis);
    case JointType::kPrismatic:
      return X_PJ * Eigen::Translation3d(q * axis);
    case JointType::kFixed:
      break;
  }
  return X_PJ;
}

KinematicTree KinematicTree::FromUrdfFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::InputError(path, "", "cannot open URDF file");
  std::stringstream ss;
  ss << in.rdbuf();
  return FromUrdfString(ss.str(), path);
}

KinematicTree KinematicTree::FromUrdfString(const std::string& xml, const std::string& source) {
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    throw core::InputError(source, "", std::string("invalid URDF: ") + e.what());
  }
  // urdfdom logs the detail of a parse failure to stderr and returns null
  if (!model || !model->getRoot()) throw core::InputError(source, "", "invalid URDF (see log)");

  KinematicTree tree;
  tree.name_ = model->getName();
  tree.source_ = source;

  // depth-first from the root: parents precede children in links_ and joints_
  std::function<void(const urdf::Link&, int)> visit = [&](const urdf::Link& ul, int parent_joint) {
    const int li = static_cast<int>(tree.links_.size());
    Link link;
    link.name = ul.name;
    link.parent_joint = parent_joint;
    for (const auto& c : ul.collision_array) {
      if (c) link.collisions.push_back(ToShape(*c, source, ul.name));
    }
    if (ul.inertial) {
      Inertial in;
      in.X_LI = ToPose(ul.inertial->origin);
      in.mass = ul.inertial->mass;
      const auto& u = *ul.inertial;
      in.inertia << u.ixx, u.ixy, u.ixz, u.ixy, u.iyy, u.iyz, u.ixz, u.iyz, u.izz;
      link.inertial = in;
    }
    tree.link_index_[link.name] = li;
    tree.links_.push_back(std::move(link));
    if (parent_joint >= 0) tree.joints_[parent_joint].child_link = li;

    for (const auto& uj : ul.child_joints) {
      const int ji = static_cast<int>(tree.joints_.size());
      Joint j;
      j.name = uj->name;
      j.parent_link = li;
      j.X_PJ = ToPose(uj->parent_to_joint_origin_transform);
      switch (uj->type) {
        case urdf::Joint::REVOLUTE:
          j.type = JointType::kRevolute;
          break;
        case urdf::Joint::CONTINUOUS:
          j.type = JointType::kContinuous;
          break;
        case urdf::Joint::PRISMATIC:
          j.type = JointType::kPrismatic;
          break;
        case urdf::Joint::FIXED:
          j.type = JointType::kFixed;
          break;
        default:
          throw core::InputError(source, "joint " + j.name,
                                 "unsupported joint type (only revolute, continuous, prismatic, "
                                 "fixed)");
      }
      if (j.movable()) {
        const Eigen::Vector3d a(uj->axis.x, uj->axis.y, uj->axis.z);
        if (!(a.norm() > 1e-9)) throw core::InputError(source, "joint " + j.name, "zero axis");
        j.axis = a.normalized();
        j.limits = {-kInf, kInf, kInf, kInf};
        if (uj->limits) {
          j.limits.velocity = uj->limits->velocity;
          j.limits.effort = uj->limits->effort;
          if (j.type != JointType::kContinuous) {
            j.limits.lower = uj->limits->lower;
            j.limits.upper = uj->limits->upper;
          }
        }
        if (j.type != JointType::kContinuous && !(j.limits.lower <= j.limits.upper)) {
          throw core::InputError(source, "joint " + j.name, "lower limit above upper limit");
        }
        if (uj->mimic)
          j.mimic = Mimic{uj->mimic->joint_name, uj->mimic->multiplier, uj->mimic->offset};
        j.dof = static_cast<int>(tree.dof_joints_.size());
        tree.dof_joints_.push_back(ji);
      }
      tree.joint_index_[j.name] = ji;
      tree.joints_.push_back(std::move(j));
      tree.links_[li].child_joints.push_back(ji);
      urdf::LinkConstSharedPtr child = model->getLink(uj->child_link_name);
      if (!child) {
        throw core::InputError(source, "joint " + uj->name,
                               "child link '" + uj->child_link_name + "' does not exist");
      }
      visit(*child, ji);
    }
  };
  visit(*model->getRoot(), -1);

  for (const Joint& j : tree.joints_) {
    if (j.mimic) {
      const int m = tree.FindJoint(j.mimic->joint);
      if (m < 0 || !tree.joints_[m].movable()) {
        throw core::InputError(source, "joint " + j.name,
                               "mimics '" + j.mimic->joint + "', which is not a movable joint");
      }
    }
  }
  return tree;
}

std::vector<std::string> KinematicTree::DofNames() const {
  std::vector<std::string> names;
  for (int ji : dof_joints_) names.push_back(joints_[ji].name);
  return names;
}

int KinematicTree::FindLink(const std::string& name) const {
  auto it = link_index_.find(name);
  return it == link_index_.end() ? -1 : it->second;
}

int KinematicTree::FindJoint(const std::string& name) const {
  auto it = joint_index_.find(name);
  return it == joint_index_.end() ? -1 : it->second;
}

int KinematicTree::LinkIndex(const std::string& name) const {
  const int i = FindLink(name);
  if (i < 0) throw core::InputError(source_, "link " + name, "no such link");
  return i;
}

int KinematicTree::JointIndex(const std::string& name) const {
  const int i = FindJoint(name);
  if (i < 0) throw core::InputError(source_, "joint " + name, "no such joint");
  return i;
}

Eigen::VectorXd KinematicTree::LowerLimits() const {
  Eigen::VectorXd v(num_dofs());
  for (int d = 0; d < num_dofs(); ++d) v(d) = joints_[dof_joints_[d]].limits.lower;
  return v;
}

Eigen::VectorXd KinematicTree::UpperLimits() const {
  Eigen::VectorXd v(num_dofs());
  for (int d = 0; d < num_dofs(); ++d) v(d) = joints_[dof_joints_[d]].limits.upper;
  return v;
}

Eigen::VectorXd KinematicTree::PositionsFromMap(
    const std::map<std::string, double>& by_name) const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(num_dofs());
  for (const auto& [name, value] : by_name) {
    const Joint& j = joint(name);
    if (!j.movable()) throw core::InputError(source_, "joint " + name, "is a fixed joint");
    q(j.dof) = value;
  }
  return q;
}

void KinematicTree::ApplyMimic(Eigen::VectorXd* q) const {
  CheckSize(*q);
  for (int ji : dof_joints_) {
    const Joint& j = joints_[ji];
    if (!j.mimic) continue;
    const Joint& leader = joints_[joint_index_.at(j.mimic->joint)];
    (*q)(j.dof) = j.mimic->multiplier * (*q)(leader.dof) + j.mimic->offset;
  }
}

void KinematicTree::CheckSize(const Eigen::VectorXd& q) const {
  if (q.size() != num_dofs()) {
    throw std::invalid_argument(source_ + ": expected " + std::to_string(num_dofs()) +
                                " joint values, got " + std::to_string(q.size()));
  }
}

std::vector<core::Pose> KinematicTree::LinkPoses(const Eigen::VectorXd& q) const {
  CheckSize(q);
  std::vector<core::Pose> X(links_.size(), core::Pose::Identity());
  // joints_ is depth-first, so the parent link's pose is known when its joint is reached
  for (const Joint& j : joints_) {
    X[j.child_link] = X[j.parent_link] * j.ChildPose(j.movable() ? q(j.dof) : 0.0);
  }
  return X;
}

core::Pose KinematicTree::LinkPose(const Eigen::VectorXd& q, const std::string& link) const {
  const int li = LinkIndex(link);
  CheckSize(q);
  // walk up to the root, then compose downwards
  core::Pose X = core::Pose::Identity();
  for (int l = li; links_[l].parent_joint >= 0;) {
    const Joint& j = joints_[links_[l].parent_joint];
    X = j.ChildPose(j.movable() ? q(j.dof) : 0.0) * X;
    l = j.parent_link;
  }
  return X;
}

core::Pose KinematicTree::RelativePose(const Eigen::VectorXd& q, const std::string& frame_a,
                                       const std::string& frame_b) const {
  return LinkPose(q, frame_a).inverse() * LinkPose(q, frame_b);
}

std::vector<int> KinematicTree::PathJoints(const std::string& ancestor,
                                           const std::string& descendant) const {
  const int a = LinkIndex(ancestor);
  const int d = LinkIndex(descendant);
  std::vector<int> path;
  int l = d;
  while (l != a) {
    const int pj = links_[l].parent_joint;
    if (pj < 0) {
      throw core::InputError(source_, "link " + descendant,
                             "is not a descendant of link '" + ancestor + "'");
    }
    path.push_back(pj);
    l = joints_[pj].parent_link;
  }
  return {path.rbegin(), path.rend()};
}

}  // namespace wg::robot
