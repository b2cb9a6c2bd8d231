#include "core/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/data_dir.h"
#include "core/error.h"
#include "core/known_keys.h"
#include "robot/barrett_hand.h"

namespace wg::core {
namespace {

namespace fs = std::filesystem;

// Reads typed fields of a YAML map and names the file and the dotted field path in every error.
class Fields {
 public:
  Fields(const YAML::Node& node, std::string source, std::string path)
      : node_(node), source_(std::move(source)), path_(std::move(path)) {
    if (!node_.IsMap()) Fail("", "must be a map");
  }

  bool Has(const std::string& key) const { return node_[key].IsDefined() && !node_[key].IsNull(); }
  std::string Path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const {
    throw InputError(source_, key.empty() ? path_ : Path(key), message);
  }
  // A present field (yaml-cpp throws its own InvalidNode on the node of a missing key).
  YAML::Node Node(const std::string& key) const {
    if (!Has(key)) Fail(key, "missing required field");
    return node_[key];
  }
  // Rejects any key of the map that is not in `known`, naming the closest known key.
  const Fields& Known(const std::vector<std::string>& known) const {
    std::vector<std::string> present;
    for (const auto& kv : node_) {
      if (!kv.first.IsScalar()) Fail("", "keys must be plain names, not lists or maps");
      present.push_back(kv.first.Scalar());
    }
    CheckKeys(present, known, source_, path_);
    return *this;
  }

  template <typename T>
  T Get(const std::string& key) const {
    if (!Has(key)) Fail(key, "missing required field");
    return As<T>(key);
  }
  template <typename T>
  T Get(const std::string& key, const T& fallback) const {
    return Has(key) ? As<T>(key) : fallback;
  }
  double Positive(const std::string& key, std::optional<double> fallback = std::nullopt) const {
    const double v = fallback ? Get<double>(key, *fallback) : Get<double>(key);
    if (!(v > 0) || !std::isfinite(v))
      Fail(key, "must be a positive number, got " + std::to_string(v));
    return v;
  }
  Eigen::VectorXd Vector(const std::string& key, int n) const {
    if (!Has(key)) Fail(key, "missing required field");
    const YAML::Node v = node_[key];
    if (!v.IsSequence() || int(v.size()) != n)
      Fail(key, "must be a list of " + std::to_string(n) + " numbers");
    Eigen::VectorXd out(n);
    for (int i = 0; i < n; ++i) {
      try {
        out(i) = v[i].as<double>();
      } catch (const YAML::Exception&) {
        Fail(key, "element " + std::to_string(i) + " is not a number");
      }
      if (!std::isfinite(out(i))) Fail(key, "element " + std::to_string(i) + " is not finite");
    }
    return out;
  }
  Fields Sub(const std::string& key) const {
    if (!Has(key)) Fail(key, "missing required field");
    return Fields(node_[key], source_, Path(key));
  }
  const std::string& source() const { return source_; }

 private:
  template <typename T>
  T As(const std::string& key) const {
    try {
      return node_[key].as<T>();
    } catch (const YAML::Exception&) {
      Fail(key, std::string("has the wrong type (expected ") + TypeName<T>() + ")");
    }
  }
  template <typename T>
  static const char* TypeName() {
    if constexpr (std::is_same_v<T, double>) return "a number";
    if constexpr (std::is_same_v<T, int>) return "an integer";
    if constexpr (std::is_same_v<T, bool>) return "true or false";
    return "a string";
  }

  YAML::Node node_;
  std::string source_;
  std::string path_;
};

// Physically sensible bounds of a cuboid on the workcell's table: anything outside is a typo or an
// unfinished edit, not an experiment (the hand spans about 0.3 m, the arm reaches about 1.2 m).
constexpr double kMinEdge = 0.005, kMaxEdge = 1.0;  // [m]
constexpr double kMaxMass = 50.0;                   // [kg]
constexpr double kMaxFriction = 5.0;
constexpr double kMaxDistanceFromOrigin = 5.0;  // [m], the workcell is 3 m across
constexpr int kMaxTagId = 586;                  // tag36h11 has 587 codes
constexpr size_t kMaxNameLength = 64;

// Names end up in file names (grasp databases) and MuJoCo body names: a plain identifier.
void CheckName(const Fields& f, const std::string& key, const std::string& name, bool spaces) {
  if (name.empty()) f.Fail(key, "must not be empty");
  if (name.size() > kMaxNameLength)
    f.Fail(key, "is " + std::to_string(name.size()) + " characters long (at most " +
                    std::to_string(kMaxNameLength) + "; an unclosed quote?)");
  for (const char c : name) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ||
                    c == '.' || (spaces && c == ' ');
    if (!ok)
      f.Fail(key, "'" + name + "' may hold only letters, digits, '_', '-' and '.'" +
                      (spaces ? std::string(" and spaces") : std::string()));
  }
}

std::string Indexed(const std::string& key, size_t i) {
  return key + "[" + std::to_string(i) + "]";
}

Pose ParsePoseField(const Fields& f) {
  f.Known({"xyz", "rpy_deg", "quat"});
  const Eigen::Vector3d xyz = f.Vector("xyz", 3);
  Eigen::Vector3d rpy_deg = Eigen::Vector3d::Zero();
  if (f.Has("rpy_deg")) rpy_deg = f.Vector("rpy_deg", 3);
  Pose X = Pose::Identity();
  if (f.Has("quat")) {
    const Eigen::VectorXd q = f.Vector("quat", 4);  // w x y z
    if (q.norm() < 1e-9) f.Fail("quat", "quaternion has zero norm");
    X.linear() = Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized().toRotationMatrix();
  } else {
    const Eigen::Vector3d r = rpy_deg * M_PI / 180.0;
    X.linear() = RotationFromRpy(r.x(), r.y(), r.z());
  }
  X.translation() = xyz;
  return X;
}

MarkerSpec ParseMarker(const Fields& f, const Eigen::Vector3d& object_size) {
  f.Known({"id", "size", "face", "pose"});
  MarkerSpec m;
  m.id = f.Get<int>("id");
  if (m.id < 0 || m.id > kMaxTagId) f.Fail("id", "tag36h11 ids run from 0 to 586");
  m.size = f.Positive("size");
  if (f.Has("face")) {
    m.face = f.Get<std::string>("face");
    m.X_OM = MarkerPoseOnFace(m.face, object_size, f.source(), f.Path("face"));
    // the printed tag (10/8 of the black square, for its white border) must fit on the face
    const int axis = m.face[1] - 'x';
    const double face_side = std::min(object_size((axis + 1) % 3), object_size((axis + 2) % 3));
    if (m.size * 10.0 / 8.0 > face_side + 1e-9)
      f.Fail("size", "the printed tag (" + std::to_string(m.size * 10.0 / 8.0) +
                         " m with its border) is larger than the face (" +
                         std::to_string(face_side) + " m)");
  } else if (f.Has("pose")) {
    m.X_OM = ParsePoseField(f.Sub("pose"));
  } else {
    f.Fail("", "needs a face (+x, -x, +y, -y, +z, -z) or a pose");
  }
  return m;
}

ObjectSpec ParseObject(const Fields& f) {
  f.Known({"name", "size", "mass", "friction", "pose", "rgba", "markers"});
  ObjectSpec o;
  o.name = f.Get<std::string>("name");
  CheckName(f, "name", o.name, false);
  o.size = f.Vector("size", 3);
  for (int i = 0; i < 3; ++i)
    if (!(o.size(i) >= kMinEdge && o.size(i) <= kMaxEdge))
      f.Fail("size", "edge lengths must be within " + std::to_string(kMinEdge) + " .. " +
                         std::to_string(kMaxEdge) + " m, got " + std::to_string(o.size(i)));
  o.mass = f.Positive("mass");
  if (o.mass > kMaxMass)
    f.Fail("mass",
           "must be at most " + std::to_string(kMaxMass) + " kg, got " + std::to_string(o.mass));
  o.friction = f.Positive("friction", 0.8);
  if (o.friction > kMaxFriction)
    f.Fail("friction", "must be at most " + std::to_string(kMaxFriction) + ", got " +
                           std::to_string(o.friction));
  o.X_WO = ParsePoseField(f.Sub("pose"));
  if (o.X_WO.translation().norm() > kMaxDistanceFromOrigin)
    f.Fail("pose", "the object is " + std::to_string(o.X_WO.translation().norm()) +
                       " m from the world origin, outside the workcell");
  if (f.Has("rgba")) {
    o.rgba = f.Vector("rgba", 4);
    if ((o.rgba.array() < 0).any() || (o.rgba.array() > 1).any())
      f.Fail("rgba", "colour components must be within [0, 1]");
  }
  if (f.Has("markers")) {
    const YAML::Node ms = f.Node("markers");
    if (!ms.IsSequence()) f.Fail("markers", "must be a list");
    for (size_t i = 0; i < ms.size(); ++i)
      o.markers.push_back(
          ParseMarker(Fields(ms[i], f.source(), f.Path(Indexed("markers", i))), o.size));
  }
  return o;
}

TaskSpec ParseTask(const Fields& f) {
  f.Known({"object", "poses", "wrenches", "tolerance"});
  TaskSpec t;
  t.object = f.Get<std::string>("object");
  const YAML::Node poses = f.Node("poses");
  if (!poses.IsSequence() || poses.size() == 0) f.Fail("poses", "must be a non-empty list");
  for (size_t i = 0; i < poses.size(); ++i) {
    const Fields p(poses[i], f.source(), f.Path(Indexed("poses", i)));
    p.Known({"translate", "rotate_deg", "duration"});
    TaskPoseSpec tp;
    if (p.Has("translate")) tp.translate = p.Vector("translate", 3);
    if (p.Has("rotate_deg")) {
      const Fields r = p.Sub("rotate_deg");
      r.Known({"axis", "angle"});
      tp.axis = r.Vector("axis", 3);
      if (tp.axis.norm() < 1e-9) r.Fail("axis", "must not be zero");
      tp.axis.normalize();
      tp.angle_deg = r.Get<double>("angle");
      if (!std::isfinite(tp.angle_deg)) r.Fail("angle", "must be a finite number");
    }
    if (p.Has("duration")) tp.duration = p.Positive("duration");
    t.poses.push_back(tp);
  }
  if (f.Has("wrenches")) {
    const YAML::Node ws = f.Node("wrenches");
    if (!ws.IsSequence()) f.Fail("wrenches", "must be a list");
    for (size_t i = 0; i < ws.size(); ++i) {
      TaskWrenchSpec w;
      const std::string field = f.Path(Indexed("wrenches", i));
      if (ws[i].IsScalar()) {
        if (ws[i].as<std::string>() != "gravity")
          throw InputError(f.source(), field,
                           "unknown wrench '" + ws[i].as<std::string>() +
                               "' (use gravity or {force, torque, frame})");
        w.gravity = true;
      } else {
        const Fields wf(ws[i], f.source(), field);
        wf.Known({"force", "torque", "frame"});
        if (wf.Has("force")) w.wrench.head<3>() = wf.Vector("force", 3);
        if (wf.Has("torque")) w.wrench.tail<3>() = wf.Vector("torque", 3);
        w.frame = wf.Get<std::string>("frame", "world");
        if (w.frame != "world" && w.frame != "object") wf.Fail("frame", "must be world or object");
      }
      t.wrenches.push_back(w);
    }
  } else {
    t.wrenches.push_back({true, Wrench::Zero(), "world"});
  }
  if (f.Has("tolerance")) {
    const Fields tol = f.Sub("tolerance");
    tol.Known({"m", "deg"});
    t.tolerance.m = tol.Positive("m", t.tolerance.m);
    t.tolerance.deg = tol.Positive("deg", t.tolerance.deg);
  }
  return t;
}

// The camera cannot tell two markers of the same id apart, so ids are unique across the scene.
void CheckMarkerIdsUnique(const std::vector<ObjectSpec>& objects, const std::string& source) {
  const size_t last = objects.size() - 1;
  for (size_t k = 0; k < objects[last].markers.size(); ++k) {
    const int id = objects[last].markers[k].id;
    for (size_t i = 0; i <= last; ++i)
      for (size_t j = 0; j < objects[i].markers.size(); ++j)
        if ((i < last || j < k) && objects[i].markers[j].id == id)
          throw InputError(source, Indexed("objects", last) + "." + Indexed("markers", k) + ".id",
                           "marker id " + std::to_string(id) + " is already used by " +
                               Indexed("objects", i) + "." + Indexed("markers", j));
  }
}

Scenario ParseRoot(const YAML::Node& root, const std::string& source, const std::string& dir) {
  const Fields f(root, source, "");
  f.Known({"name", "seed", "workcell", "robot", "camera", "objects", "task", "planner", "verify",
           "expect"});
  Scenario s;
  s.file = source;
  s.name = f.Get<std::string>("name");
  CheckName(f, "name", s.name, true);
  s.seed = f.Get<int>("seed", 1);
  if (s.seed < 0) f.Fail("seed", "must not be negative");
  s.workcell = ResolvePath(f.Get<std::string>("workcell", "scenes/workcell.xml"), dir);
  if (!PathExists(s.workcell)) f.Fail("workcell", "file not found: " + s.workcell);
  if (f.Has("robot")) {
    const Fields r = f.Sub("robot");
    r.Known({"q0", "hand_q0"});
    if (r.Has("q0")) s.robot.q0 = r.Vector("q0", 7);
    if (r.Has("hand_q0")) {
      s.robot.hand_q0 = r.Vector("hand_q0", 4);
      const Eigen::Vector4d hi = robot::barrett::MotorUpperLimits();
      for (int i = 0; i < 4; ++i)
        if (s.robot.hand_q0(i) < 0 || s.robot.hand_q0(i) > hi(i))
          r.Fail("hand_q0", "element " + std::to_string(i) + " outside the joint range [0, " +
                                std::to_string(hi(i)) + "]");
    }
  }
  if (f.Has("camera")) {
    const Fields c = f.Sub("camera");
    c.Known({"name", "width", "height"});
    s.camera.name = c.Get<std::string>("name", s.camera.name);
    s.camera.width = c.Get<int>("width", s.camera.width);
    s.camera.height = c.Get<int>("height", s.camera.height);
    if (s.camera.width < 16 || s.camera.height < 16 || s.camera.width > 1280 ||
        s.camera.height > 960)
      c.Fail("width", "image size must be within 16x16 .. 1280x960");
  }
  {
    if (!f.Has("objects")) f.Fail("objects", "must be a non-empty list of cuboids");
    const YAML::Node objs = f.Node("objects");
    if (!objs.IsSequence() || objs.size() == 0)
      f.Fail("objects", "must be a non-empty list of cuboids");
    for (size_t i = 0; i < objs.size(); ++i) {
      s.objects.push_back(ParseObject(Fields(objs[i], source, Indexed("objects", i))));
      for (size_t j = 0; j < i; ++j)
        if (s.objects[j].name == s.objects[i].name)
          throw InputError(source, Indexed("objects", i) + ".name",
                           "duplicate name " + s.objects[i].name);
      CheckMarkerIdsUnique(s.objects, source);
    }
  }
  if (f.Has("task")) {
    s.task = ParseTask(f.Sub("task"));
    if (!s.FindObject(s.task->object))
      throw InputError(source, "task.object", "no object named '" + s.task->object + "'");
  }
  if (f.Has("planner")) {
    const Fields p = f.Sub("planner");
    p.Known({"gamma", "free_joint", "free_joint_increment", "inflate"});
    s.planner.gamma = p.Get<double>("gamma", s.planner.gamma);
    if (!(s.planner.gamma > 0 && s.planner.gamma <= 1)) p.Fail("gamma", "must be within (0, 1]");
    s.planner.free_joint = p.Get<int>("free_joint", s.planner.free_joint);
    if (s.planner.free_joint < 0 || s.planner.free_joint > 6) p.Fail("free_joint", "must be 0..6");
    s.planner.free_joint_increment =
        p.Positive("free_joint_increment", s.planner.free_joint_increment);
    s.planner.inflate = p.Get<double>("inflate", s.planner.inflate);
    if (!(s.planner.inflate >= 0) || !std::isfinite(s.planner.inflate))
      p.Fail("inflate", "must be a finite number >= 0");
  }
  if (f.Has("verify")) {
    const Fields v = f.Sub("verify").Known({"method", "d_max"});
    s.verify_method = v.Get<std::string>("method", s.verify_method);
    if (s.verify_method != "pads" && s.verify_method != "distance")
      v.Fail("method", "'" + s.verify_method + "' is not one of pads, distance");
    s.verify_d_max = v.Positive("d_max", s.verify_d_max);
  }
  if (f.Has("expect")) {
    const Fields e = f.Sub("expect");
    e.Known({"outcome", "failed_behaviour", "held", "grasp_face", "grasp_face_not",
             "max_grasp_com_distance", "regrasp", "max_final_pose_error_m",
             "max_final_pose_error_deg"});
    ExpectSpec x;
    x.outcome = e.Get<std::string>("outcome");
    if (x.outcome != "success" && x.outcome != "failure")
      e.Fail("outcome", "must be success or failure");
    x.failed_behaviour = e.Get<std::string>("failed_behaviour", "");
    if (e.Has("held")) x.held = e.Get<bool>("held");
    x.grasp_face = e.Get<std::string>("grasp_face", "");
    x.grasp_face_not = e.Get<std::string>("grasp_face_not", "");
    if (e.Has("max_grasp_com_distance"))
      x.max_grasp_com_distance = e.Positive("max_grasp_com_distance");
    if (e.Has("regrasp")) x.regrasp = e.Get<bool>("regrasp");
    if (e.Has("max_final_pose_error_m"))
      x.max_final_pose_error_m = e.Positive("max_final_pose_error_m");
    if (e.Has("max_final_pose_error_deg"))
      x.max_final_pose_error_deg = e.Positive("max_final_pose_error_deg");
    s.expect = x;
  }
  return s;
}

}  // namespace

const ObjectSpec* Scenario::FindObject(const std::string& object_name) const {
  for (const auto& o : objects)
    if (o.name == object_name) return &o;
  return nullptr;
}

std::string ResolvePath(const std::string& path, const std::string& relative_to_dir) {
  const fs::path p(path);
  if (p.is_absolute()) return path;
  for (const fs::path& base : {fs::path(relative_to_dir), fs::current_path()}) {
    const fs::path candidate = base / p;
    if (PathExists(candidate.string())) return candidate.lexically_normal().string();
  }
  const fs::path shipped = fs::path(DataDir()) / p;
  return PathExists(shipped.string()) ? shipped.lexically_normal().string() : path;
}

Pose MarkerPoseOnFace(const std::string& face, const Eigen::Vector3d& size,
                      const std::string& source, const std::string& field) {
  if (face.size() != 2 || (face[0] != '+' && face[0] != '-') || face[1] < 'x' || face[1] > 'z')
    throw InputError(source, field, "unknown face '" + face + "' (use +x, -x, +y, -y, +z or -z)");
  const int axis = face[1] - 'x';
  const double sign = face[0] == '+' ? 1.0 : -1.0;
  Eigen::Vector3d z = Eigen::Vector3d::Zero();
  z(axis) = sign;
  // the tag's up: the object's +z on side faces, the object's +x on the top and bottom faces
  const Eigen::Vector3d y = axis == 2 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
  Pose X = Pose::Identity();
  X.linear().col(0) = y.cross(z);
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = z * 0.5 * size(axis);
  return X;
}

std::vector<Pose> TaskObjectPoses(const Pose& X_WO0, const TaskSpec& task) {
  std::vector<Pose> poses;
  for (const auto& tp : task.poses) {
    Pose X = X_WO0;
    X.linear() =
        Eigen::AngleAxisd(tp.angle_deg * M_PI / 180.0, tp.axis).toRotationMatrix() * X_WO0.linear();
    X.translation() = X_WO0.translation() + tp.translate;
    poses.push_back(X);
  }
  return poses;
}

Scenario ParseScenario(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(source, "",
                     "YAML syntax error at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw InputError(source, "", "the scenario must be a YAML map");
  return ParseRoot(root, source, fs::path(source).parent_path().string());
}

Scenario LoadScenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the scenario file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseScenario(ss.str(), path);
}

}  // namespace wg::core
