#include "core/plan.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/known_keys.h"
#include "robot/barrett_hand.h"

namespace wg::core {
namespace {

class PlanReader {
 public:
  explicit PlanReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& msg) const {
    throw InputError(source_, field, msg);
  }

  // A map with only the keys in `known` (a misspelt key must not fall back to a default).
  void Map(const YAML::Node& node, const std::string& path,
           const std::vector<std::string>& known) const {
    if (!node.IsMap()) Fail(path, "must be a map");
    std::vector<std::string> present;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) Fail(path, "keys must be plain names, not lists or maps");
      present.push_back(kv.first.Scalar());
    }
    CheckKeys(present, known, source_, path);
  }

  Eigen::VectorXd Vec(const YAML::Node& parent, const std::string& key, int n,
                      const std::string& path) const {
    const YAML::Node v = parent[key];
    const std::string field = path + "." + key;
    if (!v.IsDefined() || v.IsNull()) Fail(field, "missing required field");
    if (!v.IsSequence() || int(v.size()) != n)
      Fail(field, "must be a list of " + std::to_string(n) + " numbers" +
                      (v.IsSequence() ? " (got " + std::to_string(v.size()) + ")" : ""));
    Eigen::VectorXd out(n);
    for (int i = 0; i < n; ++i) {
      try {
        out(i) = v[i].as<double>();
      } catch (const YAML::Exception&) {
        Fail(field, "element " + std::to_string(i) + " is not a number");
      }
      if (!std::isfinite(out(i))) Fail(field, "element " + std::to_string(i) + " is not finite");
    }
    return out;
  }

  double Duration(const YAML::Node& node, const std::string& path) const {
    const YAML::Node t = node["t"];
    if (!t.IsDefined()) Fail(path + ".t", "missing required field");
    double v = 0;
    try {
      v = t.as<double>();
    } catch (const YAML::Exception&) {
      Fail(path + ".t", "is not a number");
    }
    if (!(v > 0) || !std::isfinite(v))
      Fail(path + ".t",
           "segment durations must be positive (times must increase), got " + std::to_string(v));
    if (v < kMinSegmentDuration)
      Fail(path + ".t", "segment durations must be at least one control step (0.001 s), got " +
                            std::to_string(v));
    return v;
  }

  std::optional<double> Damping(const YAML::Node& body, const std::string& path) const {
    if (!body["damping"].IsDefined()) return std::nullopt;
    double z = 0;
    try {
      z = body["damping"].as<double>();
    } catch (const YAML::Exception&) {
      Fail(path + ".damping", "is not a number");
    }
    if (!(z > 0 && z <= 2)) Fail(path + ".damping", "damping ratio must be within (0, 2]");
    return z;
  }

  YAML::Node Segments(const YAML::Node& body, const std::string& key,
                      const std::string& path) const {
    const YAML::Node s = body[key];
    if (!s.IsDefined()) Fail(path + "." + key, "missing required field");
    if (!s.IsSequence() || s.size() == 0)
      Fail(path + "." + key, "must be a non-empty list of segments");
    return s;
  }

  PlanAction Read(const YAML::Node& item, const std::string& path) const {
    if (item.IsScalar() && item.as<std::string>() == "Grasp") return GraspAction{};
    if (!item.IsMap() || item.size() != 1)
      Fail(path,
           "an action is a map with exactly one key: MoveJoint, MoveTask, MoveGripper or Grasp");
    if (!item.begin()->first.IsScalar())
      Fail(path, "the action's name must be MoveJoint, MoveTask, MoveGripper or Grasp");
    const std::string name = item.begin()->first.Scalar();
    const YAML::Node body = item.begin()->second;
    const std::string p = path + "." + name;
    if (name == "Grasp") {
      if (!body.IsNull()) Map(body, p, {});
      return GraspAction{};
    }
    if (!body.IsMap()) Fail(p, "parameters must be a map");
    if (name == "MoveGripper") {
      Map(body, p, {"q", "qdot", "current"});
      MoveGripperAction a;
      a.q = Vec(body, "q", 4, p);
      if (body["qdot"].IsDefined()) a.qdot = Vec(body, "qdot", 4, p);
      if (body["current"].IsDefined()) a.current = Vec(body, "current", 4, p);
      // the BarrettHand's ranges: spread 0..pi, proximal 0..140 deg
      const Eigen::Vector4d hi = robot::barrett::MotorUpperLimits();
      for (int i = 0; i < 4; ++i) {
        if (a.q(i) < 0 || a.q(i) > hi(i))
          Fail(p + ".q", "element " + std::to_string(i) + " outside the joint range [0, " +
                             std::to_string(hi(i)) + "]");
        if (!(a.qdot(i) > 0)) Fail(p + ".qdot", "maximum velocities must be positive");
        if (!(a.current(i) >= 0)) Fail(p + ".current", "maximum currents must not be negative");
      }
      return a;
    }
    if (name == "MoveJoint") {
      Map(body, p, {"s_q", "stiffness", "damping"});
      MoveJointAction a;
      const YAML::Node s = Segments(body, "s_q", p);
      for (size_t i = 0; i < s.size(); ++i) {
        const std::string sp = p + ".s_q[" + std::to_string(i) + "]";
        Map(s[i], sp, {"q", "qdot", "t"});
        JointWaypoint w;
        w.q = Vec(s[i], "q", 7, sp);
        w.qdot = s[i]["qdot"].IsDefined() ? Vector7(Vec(s[i], "qdot", 7, sp)) : Vector7::Zero();
        w.t = Duration(s[i], sp);
        a.s_q.push_back(w);
      }
      if (body["stiffness"].IsDefined()) {
        a.stiffness = Vec(body, "stiffness", 7, p);
        if ((a.stiffness->array() <= 0).any()) Fail(p + ".stiffness", "must be positive");
      }
      a.damping = Damping(body, p);
      return a;
    }
    if (name == "MoveTask") {
      Map(body, p, {"s_r", "stiffness", "damping", "pivot"});
      MoveTaskAction a;
      const YAML::Node s = Segments(body, "s_r", p);
      for (size_t i = 0; i < s.size(); ++i) {
        const std::string sp = p + ".s_r[" + std::to_string(i) + "]";
        Map(s[i], sp, {"pose", "t", "q"});
        const Vector7 v = Vec(s[i], "pose", 7, sp);
        if (v.tail<4>().norm() < 1e-9) Fail(sp + ".pose", "quaternion has zero norm");
        TaskWaypoint w;
        w.X_WE = PoseFromVector7(v);
        w.t = Duration(s[i], sp);
        if (s[i]["q"].IsDefined()) w.q = Vector7(Vec(s[i], "q", 7, sp));
        a.s_r.push_back(w);
      }
      if (body["pivot"].IsDefined()) a.pivot_E = Vec(body, "pivot", 3, p);
      if (body["stiffness"].IsDefined()) {
        a.stiffness = Vec(body, "stiffness", 6, p);
        if ((a.stiffness->array() <= 0).any()) Fail(p + ".stiffness", "must be positive");
      }
      a.damping = Damping(body, p);
      return a;
    }
    Fail(path, "unknown action '" + name + "' (use MoveJoint, MoveTask, MoveGripper or Grasp)");
  }

 private:
  std::string source_;
};

nlohmann::json Vec(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

nlohmann::json ToJson(const Plan& plan) {
  nlohmann::json actions = nlohmann::json::array();
  for (const auto& action : plan.actions) {
    nlohmann::json body = nlohmann::json::object();
    if (const auto* a = std::get_if<MoveJointAction>(&action)) {
      for (const auto& w : a->s_q)
        body["s_q"].push_back({{"q", Vec(w.q)}, {"qdot", Vec(w.qdot)}, {"t", w.t}});
      if (a->stiffness) body["stiffness"] = Vec(*a->stiffness);
      if (a->damping) body["damping"] = *a->damping;
    } else if (const auto* a = std::get_if<MoveTaskAction>(&action)) {
      for (const auto& w : a->s_r) {
        nlohmann::json jw = {{"pose", Vec(Vector7FromPose(w.X_WE))}, {"t", w.t}};
        if (w.q) jw["q"] = Vec(*w.q);
        body["s_r"].push_back(jw);
      }
      if (!a->pivot_E.isZero(0)) body["pivot"] = Vec(a->pivot_E);
      if (a->stiffness) body["stiffness"] = Vec(*a->stiffness);
      if (a->damping) body["damping"] = *a->damping;
    } else if (const auto* a = std::get_if<MoveGripperAction>(&action)) {
      body = {{"q", Vec(a->q)}, {"qdot", Vec(a->qdot)}, {"current", Vec(a->current)}};
    }
    actions.push_back({{ActionName(action), body}});
  }
  return {{"actions", actions}};
}

void EmitYaml(YAML::Emitter& out, const nlohmann::json& j) {
  if (j.is_object()) {
    out << YAML::BeginMap;
    for (auto it = j.begin(); it != j.end(); ++it) {
      out << YAML::Key << it.key() << YAML::Value;
      EmitYaml(out, it.value());
    }
    out << YAML::EndMap;
  } else if (j.is_array()) {
    const bool numbers = !j.empty() && j[0].is_number();
    out << (numbers ? YAML::Flow : YAML::Block) << YAML::BeginSeq;
    for (const auto& e : j) EmitYaml(out, e);
    out << YAML::EndSeq;
  } else if (j.is_number()) {
    out << j.get<double>();
  } else {
    out << j.dump();
  }
}

}  // namespace

std::string ActionName(const PlanAction& action) {
  switch (action.index()) {
    case 0:
      return "MoveJoint";
    case 1:
      return "MoveTask";
    case 2:
      return "MoveGripper";
    default:
      return "Grasp";
  }
}

Plan ParsePlan(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source, "",
                     "syntax error at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap() || !root["actions"].IsDefined())
    throw InputError(source, "actions", "missing required field");
  if (!root["actions"].IsSequence()) throw InputError(source, "actions", "must be a list");
  PlanReader reader(source);
  reader.Map(root, "", {"actions"});
  Plan plan;
  for (size_t i = 0; i < root["actions"].size(); ++i)
    plan.actions.push_back(reader.Read(root["actions"][i], "actions[" + std::to_string(i) + "]"));
  return plan;
}

Plan LoadPlan(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the plan file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParsePlan(ss.str(), path);
}

std::string PlanToJson(const Plan& plan, int indent) { return ToJson(plan).dump(indent); }

std::string PlanToYaml(const Plan& plan) {
  YAML::Emitter out;
  out.SetDoublePrecision(12);
  EmitYaml(out, ToJson(plan));
  return std::string(out.c_str()) + "\n";
}

void SavePlan(const Plan& plan, const std::string& path) {
  const bool json = path.size() > 5 && path.substr(path.size() - 5) == ".json";
  WriteFileAtomically(path, json ? PlanToJson(plan) + "\n" : PlanToYaml(plan), "plan file");
}

}  // namespace wg::core
