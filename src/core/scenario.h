// A whole run as one struct: the scenario file (YAML, docs/architecture.md), loaded and validated.
// Pure data: no MuJoCo. The simulator composes its model from it, the planner and the agent read
// it.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/pose.h"
#include "core/wrench.h"

namespace wg::core {

// A tag36h11 marker on an object: <mi, X_OM>. Frame M: origin at the tag centre on the surface,
// z = outward normal of the face, x = the tag's right and y = the tag's up as seen from outside.
struct MarkerSpec {
  int id = 0;
  double size = 0.04;  // black-square edge [m] (AprilTag's tagsize); the printed tag is 10/8 of it
  std::string face;    // "+x", "-x", "+y", "-y", "+z", "-z", or empty for an explicit pose
  Pose X_OM = Pose::Identity();
};

struct ObjectSpec {
  std::string name;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // full edge lengths [m] of the cuboid
  double mass = 0;                                 // [kg], uniform density
  double friction = 0.8;                           // Coulomb coefficient against hand and table
  Pose X_WO = Pose::Identity();  // true initial pose (frame O at the centre of mass)
  Eigen::Vector4d rgba{0.85, 0.85, 0.8, 1};
  std::vector<MarkerSpec> markers;
};

struct RobotSpec {
  Vector7 q0 = (Vector7() << 0, -0.5, 0, 1.5, 0, -1.0, 0).finished();
  Eigen::Vector4d hand_q0 = Eigen::Vector4d::Zero();  // spread, f1, f2, f3 proximal [rad]
};

// One object pose of the task T, relative to the object's initial pose, in world axes: the object
// is rotated about its own centre by `rotation`, then translated by `translate`.
struct TaskPoseSpec {
  Eigen::Vector3d translate = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  double angle_deg = 0;
  double duration = 0;  // [s] to reach this pose from the previous one; 0 = planner's choice
};

struct TaskWrenchSpec {
  bool gravity = false;  // the object's weight at each pose of T
  Wrench wrench = Wrench::Zero();
  std::string frame = "world";  // "world" or "object"
};

// How closely the object must reach the task's poses (YAML task.tolerance: {m, deg}). The agent
// prefers a grasp whose hand-only trial keeps the object's motion in the hand within it: that
// motion comes after the in-hand correction, so nothing takes it out (agent/control_subsystem.h).
// The default is the accuracy a task pose asks of the agent: 2 mm and 0.5 deg.
struct PoseTolerance {
  double m = 0.002;
  double deg = 0.5;
  bool operator==(const PoseTolerance& o) const { return m == o.m && deg == o.deg; }
};

struct TaskSpec {
  std::string object;
  std::vector<TaskPoseSpec> poses;
  std::vector<TaskWrenchSpec> wrenches;
  PoseTolerance tolerance;
};

struct PlannerSpec {
  double gamma = 0.9;
  int free_joint = 2;
  double free_joint_increment = 0.01;
  double inflate = 0.01;
};

struct CameraSpec {
  std::string name = "scene_cam";
  int width = 640;
  int height = 480;
};

// What a scenario test expects of `wrenchgrasp run` (the scenario's expect: block).
struct ExpectSpec {
  std::string outcome;           // "success" or "failure"
  std::string failed_behaviour;  // e.g. "B_plan"; empty: any
  std::optional<bool> held;      // the physics verdict
  std::string grasp_face;        // the chosen grasp approaches this face ("+z": a top grasp)
  std::string grasp_face_not;    // ... or any face but this one
  std::optional<double> max_grasp_com_distance;  // [m] contact centre to the centre of mass
  std::optional<bool> regrasp;  // the agent set the object down turned and grasped it again
  // the physics verdict's final object pose against the task's goal: at most this far [m] and
  // turned [deg]
  std::optional<double> max_final_pose_error_m, max_final_pose_error_deg;
};

struct Scenario {
  std::string file;  // where it was loaded from
  std::string name;
  int seed = 1;
  std::string workcell;  // resolved path of the workcell MJCF
  RobotSpec robot;
  std::vector<ObjectSpec> objects;
  CameraSpec camera;
  std::optional<TaskSpec> task;
  PlannerSpec planner;
  // B_grver's test: "pads" (contact presence, pad force and pressure-centre shift) or "distance"
  // (the paper's ||alpha - beta|| < verify_d_max)
  std::string verify_method = "pads";
  double verify_d_max = 1.0;
  std::optional<ExpectSpec> expect;  // absent when the scenario has no expect: block

  const ObjectSpec* FindObject(const std::string& name) const;
};

// Loads and validates a scenario file. Relative paths inside it (workcell) resolve against the
// scenario's folder, then the working directory, then the data folder (core/data_dir.h).
// Throws InputError naming the file and the field (e.g. "objects[0].mass") on any bad input.
Scenario LoadScenario(const std::string& path);
// The same from YAML text; `source` names it in errors.
Scenario ParseScenario(const std::string& yaml_text, const std::string& source);

// X_OM of a marker centred on a named face of a cuboid of full size `size`.
// Throws InputError (source/field as given) for an unknown face name.
Pose MarkerPoseOnFace(const std::string& face, const Eigen::Vector3d& size,
                      const std::string& source, const std::string& field);

// World pose of the object at each task pose: X_WO_k from the initial X_WO0.
std::vector<Pose> TaskObjectPoses(const Pose& X_WO0, const TaskSpec& task);

// Resolves a path the way LoadScenario does; returns the input unchanged when nothing exists.
std::string ResolvePath(const std::string& path, const std::string& relative_to_dir);

}  // namespace wg::core
