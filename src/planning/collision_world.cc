#include "planning/collision_world.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/halfspace.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/error.h"
#include "robot/barrett_hand.h"

namespace wg::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// URDF has no capsule: the models write one as a cylinder plus a sphere of the same radius at
// each end of its axis. Merging the triple into one FCL capsule is exact and a third of the work.
struct LinkShape {
  std::string name;
  Primitive shape;
  core::Pose X_LG;
};

std::vector<LinkShape> MergeCapsules(std::vector<LinkShape> in) {
  std::vector<LinkShape> out;
  std::vector<bool> used(in.size(), false);
  auto near = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return (a - b).norm() < 1e-6;
  };
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (used[i] || in[i].shape.type != Primitive::Type::kCylinder) continue;
    const double r = in[i].shape.radius, h = in[i].shape.half_length;
    const Eigen::Vector3d end0 = in[i].X_LG * Eigen::Vector3d(0, 0, -h);
    const Eigen::Vector3d end1 = in[i].X_LG * Eigen::Vector3d(0, 0, h);
    int cap0 = -1, cap1 = -1;
    for (std::size_t j = 0; j < in.size(); ++j) {
      if (used[j] || j == i || in[j].shape.type != Primitive::Type::kSphere) continue;
      if (std::abs(in[j].shape.radius - r) > 1e-9) continue;
      const Eigen::Vector3d c = in[j].X_LG.translation();
      if (cap0 < 0 && near(c, end0))
        cap0 = static_cast<int>(j);
      else if (cap1 < 0 && near(c, end1))
        cap1 = static_cast<int>(j);
    }
    if (cap0 < 0 || cap1 < 0) continue;
    used[i] = used[cap0] = used[cap1] = true;
    out.push_back(
        {in[i].name.empty() ? "capsule" : in[i].name, Primitive::Capsule(r, h), in[i].X_LG});
  }
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (!used[i]) out.push_back(in[i]);
  }
  return out;
}

}  // namespace

void CollisionWorld::Body::Bound() {
  center.setZero();
  radius = 0;
  if (geoms.empty()) return;
  for (const Geom& g : geoms) {
    if (!std::isfinite(g.radius)) {
      radius = kInf;
      return;
    }
    center += g.X_BG.translation();
  }
  center /= static_cast<double>(geoms.size());
  for (const Geom& g : geoms)
    radius = std::max(radius, (g.X_BG.translation() - center).norm() + g.radius);
}

CollisionWorld::Geom CollisionWorld::MakeGeom(const std::string& name, const Primitive& p,
                                              const core::Pose& X_BG) {
  Geom g;
  g.name = name;
  g.X_BG = X_BG;
  g.radius = p.BoundingRadius();
  switch (p.type) {
    case Primitive::Type::kBox:
      g.shape = std::make_shared<fcl::Boxd>(2 * p.half_extents);
      break;
    case Primitive::Type::kSphere:
      g.shape = std::make_shared<fcl::Sphered>(p.radius);
      break;
    case Primitive::Type::kCylinder:
      g.shape = std::make_shared<fcl::Cylinderd>(p.radius, 2 * p.half_length);
      break;
    case Primitive::Type::kCapsule:
      g.shape = std::make_shared<fcl::Capsuled>(p.radius, 2 * p.half_length);
      break;
    case Primitive::Type::kHalfspace:
      g.shape = std::make_shared<fcl::Halfspaced>(Eigen::Vector3d::UnitZ(), 0.0);
      break;
  }
  return g;
}

void CollisionWorld::AddLinks(const robot::KinematicTree& tree, bool hand) {
  for (std::size_t l = 0; l < tree.links().size(); ++l) {
    const robot::Link& link = tree.links()[l];
    std::vector<LinkShape> shapes;
    for (std::size_t k = 0; k < link.collisions.size(); ++k) {
      const robot::CollisionShape& c = link.collisions[k];
      const std::string name = c.name.empty() ? "c" + std::to_string(k) : c.name;
      switch (c.type) {
        case robot::ShapeType::kBox:
          shapes.push_back({name, Primitive::Box(c.box_size / 2), c.X_LG});
          break;
        case robot::ShapeType::kSphere:
          shapes.push_back({name, Primitive::Sphere(c.radius), c.X_LG});
          break;
        case robot::ShapeType::kCylinder:
          shapes.push_back({name, Primitive::Cylinder(c.radius, c.length / 2), c.X_LG});
          break;
        case robot::ShapeType::kMesh:
          throw core::InputError(tree.source(), "link " + link.name + " collision " + name,
                                 "mesh collision shapes are not supported by the planner");
      }
    }
    if (shapes.empty()) continue;
    RobotBody rb;
    rb.body.name = link.name;
    for (const LinkShape& s : MergeCapsules(shapes))
      rb.body.geoms.push_back(MakeGeom(link.name + "/" + s.name, s.shape, s.X_LG));
    rb.body.Bound();
    rb.hand = hand;
    rb.link = static_cast<int>(l);
    if (link.parent_joint >= 0) {
      rb.parent = tree.links()[tree.joints()[link.parent_joint].parent_link].name;
    } else if (hand) {
      rb.parent = arm_.config().flange_link;  // the hand's root is bolted to the flange
    }
    rb.welded = !hand && link.parent_joint < 0;
    robot_.push_back(std::move(rb));
  }
}

CollisionWorld::CollisionWorld(const robot::ArmModel& arm, const Workcell& workcell,
                               std::vector<MovableObject> objects, CollisionWorldConfig config)
    : arm_(arm), config_(std::move(config)), X_WB_(workcell.X_WB), objects_(std::move(objects)) {
  if (!arm_.has_hand())
    throw core::InputError(arm_.config().hand_urdf, "", "the collision world needs the hand");
  flange_link_ = arm_.tree().LinkIndex(arm_.config().flange_link);
  AddLinks(arm_.tree(), false);
  AddLinks(*arm_.hand_tree(), true);

  // hand dof vector from (spread, f1, f2, f3)
  const robot::KinematicTree& ht = *arm_.hand_tree();
  hand_map_.assign(ht.num_dofs(), {-1, 0.0});
  auto map = [&](const std::string& joint, int source, double factor) {
    const int j = ht.FindJoint(joint);
    if (j < 0 || ht.joints()[j].dof < 0)
      throw core::InputError(ht.source(), "joint " + joint, "missing or not movable");
    hand_map_[ht.joints()[j].dof] = {source, factor};
  };
  map("hand_spread_1_joint", 0, 1.0);
  map("hand_spread_2_joint", 0, 1.0);
  for (int f = 1; f <= 3; ++f) {
    const std::string p = "hand_f" + std::to_string(f);
    map(p + "_proximal_joint", f, 1.0);
    map(p + "_distal_joint", f, 1.0 / robot::barrett::kProximalPerDistal);
  }

  // self-collision pairs
  auto allowed = [&](const std::string& a, const std::string& b) {
    for (const auto& [x, y] : config_.allowed_pairs) {
      if ((x == a && y == b) || (x == b && y == a)) return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < robot_.size(); ++i) {
    for (std::size_t j = i + 1; j < robot_.size(); ++j) {
      const RobotBody &a = robot_[i], &b = robot_[j];
      if (a.hand && b.hand) continue;
      if (a.parent == b.body.name || b.parent == a.body.name) continue;
      if (allowed(a.body.name, b.body.name)) continue;
      self_pairs_.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  }

  for (const StaticGeom& s : workcell.geoms) {
    Body b;
    b.name = s.name;
    b.geoms.push_back(MakeGeom(s.name, s.shape, s.X_WG));
    b.Bound();
    statics_.push_back(std::move(b));
  }
  for (const MovableObject& o : objects_) {
    if (!(o.size.minCoeff() > 2 * config_.touch_tolerance))
      throw core::InputError("", "object " + o.name,
                             "size must be larger than twice the touch tolerance");
    ObjectBodies ob;
    const Eigen::Vector3d half = o.size / 2;
    ob.exact.name = ob.inflated.name = o.name;
    ob.exact.geoms.push_back(
        MakeGeom(o.name, Primitive::Box(half - Eigen::Vector3d::Constant(config_.touch_tolerance)),
                 core::Pose::Identity()));
    ob.inflated.geoms.push_back(
        MakeGeom(o.name, Primitive::Box(half + Eigen::Vector3d::Constant(config_.inflate)),
                 core::Pose::Identity()));
    ob.exact.Bound();
    ob.inflated.Bound();
    object_bodies_.push_back(std::move(ob));
  }
}

CollisionWorld CollisionWorld::FromScenario(const robot::ArmModel& arm,
                                            const core::Scenario& scenario,
                                            CollisionWorldConfig config) {
  config.inflate = scenario.planner.inflate;
  std::vector<MovableObject> objects;
  for (const core::ObjectSpec& o : scenario.objects) objects.push_back({o.name, o.size, o.X_WO});
  return CollisionWorld(arm, ReadWorkcell(scenario.workcell), std::move(objects),
                        std::move(config));
}

int CollisionWorld::FindObject(const std::string& name) const {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

void CollisionWorld::SetObjectPose(int index, const core::Pose& X_WO) {
  objects_.at(index).X_WO = X_WO;
}

Eigen::VectorXd CollisionWorld::HandDofs(const HandConfig& hand_q) const {
  Eigen::VectorXd q(hand_map_.size());
  for (std::size_t d = 0; d < hand_map_.size(); ++d)
    q(d) = hand_map_[d].first < 0 ? 0.0 : hand_map_[d].second * hand_q(hand_map_[d].first);
  return q;
}

std::vector<core::Pose> CollisionWorld::RobotBodyPoses(const core::Vector7& q,
                                                       const HandConfig& hand_q) const {
  const std::vector<core::Pose> X_BL = arm_.tree().LinkPoses(q);
  const std::vector<core::Pose> X_HL = arm_.hand_tree()->LinkPoses(HandDofs(hand_q));
  const core::Pose X_WH = X_WB_ * X_BL[flange_link_];  // the hand's root sits on the flange
  std::vector<core::Pose> X;
  X.reserve(robot_.size());
  for (const RobotBody& b : robot_)
    X.push_back(b.hand ? X_WH * X_HL[b.link] : X_WB_ * X_BL[b.link]);
  return X;
}

bool CollisionWorld::Collide(const Body& a, const core::Pose& X_Wa, const Body& b,
                             const core::Pose& X_Wb) {
  // bounding spheres first: almost every pair is far apart
  if (std::isfinite(a.radius) && std::isfinite(b.radius) &&
      (X_Wa * a.center - X_Wb * b.center).norm() > a.radius + b.radius)
    return false;
  fcl::CollisionRequestd request;
  request.num_max_contacts = 1;
  request.enable_contact = false;
  request.gjk_solver_type = fcl::GST_INDEP;
  for (const Geom& ga : a.geoms) {
    const core::Pose X_Wga = X_Wa * ga.X_BG;
    for (const Geom& gb : b.geoms) {
      const core::Pose X_Wgb = X_Wb * gb.X_BG;
      if (std::isfinite(ga.radius) && std::isfinite(gb.radius)) {
        if ((X_Wga.translation() - X_Wgb.translation()).norm() > ga.radius + gb.radius) continue;
      } else if (std::isfinite(ga.radius) || std::isfinite(gb.radius)) {
        // a half-space (z <= 0 of its frame) against a bounded geom
        const bool a_half = !std::isfinite(ga.radius);
        const core::Pose& X_H = a_half ? X_Wga : X_Wgb;
        const core::Pose& X_G = a_half ? X_Wgb : X_Wga;
        const double r = a_half ? gb.radius : ga.radius;
        const double height = X_H.linear().col(2).dot(X_G.translation() - X_H.translation());
        if (height > r) continue;
      }
      fcl::CollisionResultd result;
      if (fcl::collide(ga.shape.get(), X_Wga, gb.shape.get(), X_Wgb, request, result) > 0)
        return true;
    }
  }
  return false;
}

CollisionVerdict CollisionWorld::CheckHand(const core::Pose& X_WE, const HandConfig& hand_q,
                                           int object, ObjectModel model) const {
  const std::vector<core::Pose> X_HL = arm_.hand_tree()->LinkPoses(HandDofs(hand_q));
  const core::Pose X_WH = X_WE * arm_.X_FE().inverse();
  const ObjectBodies& ob = object_bodies_.at(object);
  const Body& o = model == ObjectModel::kExact ? ob.exact : ob.inflated;
  CollisionVerdict v;
  for (const RobotBody& b : robot_) {
    if (!b.hand || !Collide(b.body, X_WH * X_HL[b.link], o, objects_[object].X_WO)) continue;
    v.collision = true;
    v.body_a = b.body.name;
    v.body_b = o.name;
    break;
  }
  return v;
}

CollisionVerdict CollisionWorld::CheckHandInWorkcell(const core::Pose& X_WE,
                                                     const HandConfig& hand_q) const {
  const std::vector<core::Pose> X_HL = arm_.hand_tree()->LinkPoses(HandDofs(hand_q));
  const core::Pose X_WH = X_WE * arm_.X_FE().inverse();
  CollisionVerdict v;
  for (const RobotBody& b : robot_) {
    if (!b.hand) continue;
    for (const Body& s : statics_) {
      if (!Collide(b.body, X_WH * X_HL[b.link], s, core::Pose::Identity())) continue;
      v.collision = true;
      v.body_a = b.body.name;
      v.body_b = s.name;
      return v;
    }
  }
  return v;
}

CollisionVerdict CollisionWorld::Check(const core::Vector7& q, const HandConfig& hand_q,
                                       const CheckOptions& options) const {
  const std::vector<core::Pose> X = RobotBodyPoses(q, hand_q);
  CollisionVerdict v;
  auto hit = [&](const std::string& a, const std::string& b) {
    v.collision = true;
    v.body_a = a;
    v.body_b = b;
    return v;
  };
  const int attached = options.attached ? options.attached->object : -1;
  if (attached >= static_cast<int>(objects_.size()))
    throw std::out_of_range("CollisionWorld::Check: attached object index");

  // 1. moving links against the static workcell
  for (std::size_t i = 0; i < robot_.size(); ++i) {
    if (robot_[i].welded) continue;
    for (const Body& s : statics_) {
      if (Collide(robot_[i].body, X[i], s, core::Pose::Identity()))
        return hit(robot_[i].body.name, s.name);
    }
  }
  // 2. links against the free objects
  for (std::size_t j = 0; j < objects_.size(); ++j) {
    if (static_cast<int>(j) == attached) continue;
    const Body& o = options.objects == ObjectModel::kExact ? object_bodies_[j].exact
                                                           : object_bodies_[j].inflated;
    for (std::size_t i = 0; i < robot_.size(); ++i) {
      if (Collide(robot_[i].body, X[i], o, objects_[j].X_WO))
        return hit(robot_[i].body.name, o.name);
    }
  }
  // 3. the attached object, exact, against everything but the hand
  if (attached >= 0) {
    const core::Pose X_WE = X_WB_ * arm_.HandPose(q);
    const core::Pose X_WO = X_WE * options.attached->X_EO;
    const Body& o = object_bodies_[attached].exact;
    for (const Body& s : statics_) {
      if (Collide(o, X_WO, s, core::Pose::Identity())) return hit(o.name, s.name);
    }
    for (std::size_t j = 0; j < objects_.size(); ++j) {
      if (static_cast<int>(j) == attached) continue;
      const Body& other = options.objects == ObjectModel::kExact ? object_bodies_[j].exact
                                                                 : object_bodies_[j].inflated;
      if (Collide(o, X_WO, other, objects_[j].X_WO)) return hit(o.name, other.name);
    }
    for (std::size_t i = 0; i < robot_.size(); ++i) {
      if (robot_[i].hand) continue;
      if (Collide(o, X_WO, robot_[i].body, X[i])) return hit(o.name, robot_[i].body.name);
    }
  }
  // 4. self-collision
  for (const auto& [i, j] : self_pairs_) {
    if (Collide(robot_[i].body, X[i], robot_[j].body, X[j]))
      return hit(robot_[i].body.name, robot_[j].body.name);
  }
  return v;
}

}  // namespace wg::planning
