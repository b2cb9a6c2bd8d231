// The static obstacles of the workcell, read from its MJCF text (the same file MuJoCo loads), and
// the collision primitives the planner's collision world is built from.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/pose.h"

namespace wg::planning {

// A convex primitive in its own frame G. Cylinders and capsules run along G's z and are centred
// on G's origin; a half-space is the solid z <= 0 of G (an MJCF plane is its boundary).
struct Primitive {
  enum class Type { kBox, kSphere, kCylinder, kCapsule, kHalfspace };
  Type type = Type::kSphere;
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // box [m]
  double radius = 0;                                       // sphere, cylinder, capsule [m]
  double half_length = 0;  // cylinder, capsule: half the length of the axis segment [m]

  static Primitive Box(const Eigen::Vector3d& half_extents);
  static Primitive Sphere(double radius);
  static Primitive Cylinder(double radius, double half_length);
  static Primitive Capsule(double radius, double half_length);
  static Primitive Halfspace();
  // Radius of the smallest sphere about G's origin that holds the primitive (+inf for a
  // half-space).
  double BoundingRadius() const;
};

struct StaticGeom {
  std::string name;  // the geom's name, or "<body>/geom<k>" when it has none
  Primitive shape;
  core::Pose X_WG = core::Pose::Identity();
};

struct Workcell {
  std::vector<StaticGeom> geoms;
  core::Pose X_WB = core::Pose::Identity();  // the arm base: pose of the mount body in W
};

// Reads the static collision geometry of an MJCF workcell: the worldbody's geoms and those of
// bodies without joints (nested bodies compose their pos/quat), of type plane, box, sphere,
// cylinder or capsule, placed by pos and quat (MuJoCo's w x y z order) and sized by MJCF's size
// (half extents; radius and half-length). Geoms with contype = conaffinity = 0 after <default>
// classes are applied (childclass/class, nested defaults) are visual only and skipped, and so are
// contact stand-ins (group core::kContactStandInGroup: a cheaper shape for MuJoCo's contacts with
// a solid read here as itself). A body
// with a joint or freejoint, and everything below it, is movable and skipped. The arm base X_WB
// is the world pose of the body named `arm_mount_body`.
// Throws core::InputError naming the file and the geom for: an unreadable file or bad XML, a
// collidable geom of an unsupported type (mesh, hfield, ellipsoid), a geom or body placed by
// anything but pos/quat (euler, axisangle, xyaxes, zaxis, fromto), sizes that are missing or not
// positive, and a missing `arm_mount_body`.
Workcell ReadWorkcell(const std::string& mjcf_path,
                      const std::string& arm_mount_body = "arm_mount");
Workcell ParseWorkcell(const std::string& mjcf_text, const std::string& source,
                       const std::string& arm_mount_body = "arm_mount");

}  // namespace wg::planning
