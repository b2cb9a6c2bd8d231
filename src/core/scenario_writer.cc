#include "core/scenario_writer.h"

#include <cassert>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace wg::core {
namespace {

namespace fs = std::filesystem;

// Double-quoted, so that names like "yes" or "1e3" stay strings for any YAML reader; names are
// plain identifiers, but a workcell path may hold anything.
std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

template <typename Vec>
std::string List(const Vec& v) {
  std::string out = "[";
  for (int i = 0; i < int(v.size()); ++i) out += (i ? ", " : "") + ShortestNumber(v(i));
  return out + "]";
}

std::string PoseYaml(const Pose& X) {
  const Eigen::Quaterniond q(X.linear());
  const Eigen::Vector4d wxyz(q.w(), q.x(), q.y(), q.z());
  const Eigen::Vector3d p = X.translation();
  return "{xyz: " + List(p) + ", quat: " + List(wxyz) + "}";
}

std::string MarkerYaml(const MarkerSpec& m) {
  std::string out = "{id: " + std::to_string(m.id) + ", size: " + ShortestNumber(m.size);
  out += m.face.empty() ? ", pose: " + PoseYaml(m.X_OM) : ", face: " + Quoted(m.face);
  return out + "}";
}

void WriteObject(const ObjectSpec& o, std::ostream& out) {
  out << "  - name: " << Quoted(o.name) << "\n"
      << "    size: " << List(o.size) << "\n"
      << "    mass: " << ShortestNumber(o.mass) << "\n"
      << "    friction: " << ShortestNumber(o.friction) << "\n"
      << "    pose: " << PoseYaml(o.X_WO) << "\n"
      << "    rgba: " << List(o.rgba) << "\n";
  if (o.markers.empty()) return;
  out << "    markers:\n";
  for (const MarkerSpec& m : o.markers) out << "      - " << MarkerYaml(m) << "\n";
}

std::string TaskPoseYaml(const TaskPoseSpec& p) {
  std::string out = "{translate: " + List(p.translate);
  if (p.angle_deg != 0)
    out += ", rotate_deg: {axis: " + List(p.axis) + ", angle: " + ShortestNumber(p.angle_deg) + "}";
  if (p.duration > 0) out += ", duration: " + ShortestNumber(p.duration);
  return out + "}";
}

std::string TaskWrenchYaml(const TaskWrenchSpec& w) {
  if (w.gravity) return "gravity";
  const Eigen::Vector3d f = w.wrench.head<3>(), tau = w.wrench.tail<3>();
  return "{force: " + List(f) + ", torque: " + List(tau) + ", frame: " + Quoted(w.frame) + "}";
}

void WriteTask(const TaskSpec& t, std::ostream& out) {
  out << "task:\n  object: " << Quoted(t.object) << "\n  poses:\n";
  for (const TaskPoseSpec& p : t.poses) out << "    - " << TaskPoseYaml(p) << "\n";
  out << (t.wrenches.empty() ? "  wrenches: []\n" : "  wrenches:\n");
  for (const TaskWrenchSpec& w : t.wrenches) out << "    - " << TaskWrenchYaml(w) << "\n";
  // only a tolerance other than the default is written, so that files keep their bytes
  if (!(t.tolerance == PoseTolerance{}))
    out << "  tolerance: {m: " << ShortestNumber(t.tolerance.m)
        << ", deg: " << ShortestNumber(t.tolerance.deg) << "}\n";
}

void WriteExpect(const ExpectSpec& e, std::ostream& out) {
  out << "expect: {outcome: " << Quoted(e.outcome);
  if (!e.failed_behaviour.empty()) out << ", failed_behaviour: " << Quoted(e.failed_behaviour);
  if (e.held) out << ", held: " << (*e.held ? "true" : "false");
  if (!e.grasp_face.empty()) out << ", grasp_face: " << Quoted(e.grasp_face);
  if (!e.grasp_face_not.empty()) out << ", grasp_face_not: " << Quoted(e.grasp_face_not);
  if (e.max_grasp_com_distance)
    out << ", max_grasp_com_distance: " << ShortestNumber(*e.max_grasp_com_distance);
  if (e.regrasp) out << ", regrasp: " << (*e.regrasp ? "true" : "false");
  if (e.max_final_pose_error_m)
    out << ", max_final_pose_error_m: " << ShortestNumber(*e.max_final_pose_error_m);
  if (e.max_final_pose_error_deg)
    out << ", max_final_pose_error_deg: " << ShortestNumber(*e.max_final_pose_error_deg);
  out << "}\n";
}

std::string WorkcellText(const std::string& workcell, const std::string& dir) {
  if (dir.empty()) return workcell;
  const fs::path rel = fs::absolute(workcell).lexically_normal().lexically_relative(
      fs::absolute(dir).lexically_normal());
  const bool inside = !rel.empty() && *rel.begin() != "..";
  return inside ? rel.string() : workcell;
}

}  // namespace

std::string ShortestNumber(double v) {
  assert(std::isfinite(v));
  if (v == 0) return "0";  // also -0
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string ScenarioToYaml(const Scenario& s, const ScenarioYamlOptions& options) {
  std::ostringstream out;
  if (!options.header.empty()) {
    std::istringstream lines(options.header);
    for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  }
  out << "name: " << Quoted(s.name) << "\n"
      << "seed: " << s.seed << "\n"
      << "workcell: " << Quoted(WorkcellText(s.workcell, options.relative_to_dir)) << "\n"
      << "robot: {q0: " << List(s.robot.q0) << ", hand_q0: " << List(s.robot.hand_q0) << "}\n"
      << "camera: {name: " << Quoted(s.camera.name) << ", width: " << s.camera.width
      << ", height: " << s.camera.height << "}\n"
      << "objects:\n";
  for (const ObjectSpec& o : s.objects) WriteObject(o, out);
  if (s.task) WriteTask(*s.task, out);
  out << "planner: {gamma: " << ShortestNumber(s.planner.gamma)
      << ", free_joint: " << s.planner.free_joint
      << ", free_joint_increment: " << ShortestNumber(s.planner.free_joint_increment)
      << ", inflate: " << ShortestNumber(s.planner.inflate) << "}\n"
      << "verify: {method: " << s.verify_method << ", d_max: " << ShortestNumber(s.verify_d_max)
      << "}\n";
  if (s.expect) WriteExpect(*s.expect, out);
  return out.str();
}

}  // namespace wg::core
