#include "planning/workcell_geometry.h"

#include <tinyxml2.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "core/error.h"
#include "core/number_list.h"
#include "core/workcell_conventions.h"

namespace wg::planning {

Primitive Primitive::Box(const Eigen::Vector3d& half_extents) {
  Primitive p;
  p.type = Type::kBox;
  p.half_extents = half_extents;
  return p;
}
Primitive Primitive::Sphere(double radius) {
  Primitive p;
  p.type = Type::kSphere;
  p.radius = radius;
  return p;
}
Primitive Primitive::Cylinder(double radius, double half_length) {
  Primitive p;
  p.type = Type::kCylinder;
  p.radius = radius;
  p.half_length = half_length;
  return p;
}
Primitive Primitive::Capsule(double radius, double half_length) {
  Primitive p = Cylinder(radius, half_length);
  p.type = Type::kCapsule;
  return p;
}
Primitive Primitive::Halfspace() {
  Primitive p;
  p.type = Type::kHalfspace;
  return p;
}

double Primitive::BoundingRadius() const {
  switch (type) {
    case Type::kBox:
      return half_extents.norm();
    case Type::kSphere:
      return radius;
    case Type::kCylinder:
      return std::hypot(radius, half_length);
    case Type::kCapsule:
      return radius + half_length;
    case Type::kHalfspace:
      break;
  }
  return std::numeric_limits<double>::infinity();
}

namespace {

using tinyxml2::XMLElement;
using Attributes = std::map<std::string, std::string>;

// Geom attributes of every <default> class, each merged over its parent class's.
void CollectDefaults(const XMLElement* def, const Attributes& inherited,
                     std::map<std::string, Attributes>* classes) {
  Attributes mine = inherited;
  if (const XMLElement* g = def->FirstChildElement("geom")) {
    for (const tinyxml2::XMLAttribute* a = g->FirstAttribute(); a; a = a->Next())
      mine[a->Name()] = a->Value();
  }
  const char* name = def->Attribute("class");
  (*classes)[name ? name : "main"] = mine;
  for (const XMLElement* c = def->FirstChildElement("default"); c;
       c = c->NextSiblingElement("default"))
    CollectDefaults(c, mine, classes);
}

class Reader {
 public:
  Reader(std::string source, std::string mount) : source_(std::move(source)), mount_(mount) {}

  Workcell Read(const tinyxml2::XMLDocument& doc) {
    const XMLElement* root = doc.FirstChildElement("mujoco");
    if (!root) throw core::InputError(source_, "", "no <mujoco> root element");
    for (const XMLElement* d = root->FirstChildElement("default"); d;
         d = d->NextSiblingElement("default"))
      CollectDefaults(d, {}, &classes_);
    const XMLElement* world = root->FirstChildElement("worldbody");
    if (!world) throw core::InputError(source_, "", "no <worldbody>");
    Body(world, core::Pose::Identity(), "main", "worldbody");
    if (!mount_found_) throw core::InputError(source_, "body " + mount_, "not found");
    return std::move(out_);
  }

 private:
  // The value of a geom attribute: its own, else its class's, else `fallback`.
  std::string Attr(const XMLElement* e, const std::string& cls, const char* name,
                   const std::string& fallback) const {
    if (const char* v = e->Attribute(name)) return v;
    const auto c = classes_.find(cls);
    if (c != classes_.end()) {
      const auto a = c->second.find(name);
      if (a != c->second.end()) return a->second;
    }
    return fallback;
  }

  static std::string Own(const XMLElement* e, const char* name, const char* fallback) {
    const char* v = e->Attribute(name);
    return v ? v : fallback;
  }

  core::Pose Placement(const XMLElement* e, const std::string& cls, const std::string& field,
                       bool is_geom) const {
    for (const char* bad : {"euler", "axisangle", "xyaxes", "zaxis", "fromto"}) {
      if (e->Attribute(bad))
        throw core::InputError(
            source_, field, std::string("placement by '") + bad + "' is not supported (pos/quat)");
    }
    // bodies take no attributes from <default>
    const std::string pos = is_geom ? Attr(e, cls, "pos", "0 0 0") : Own(e, "pos", "0 0 0");
    const std::string quat = is_geom ? Attr(e, cls, "quat", "1 0 0 0") : Own(e, "quat", "1 0 0 0");
    const std::vector<double> p = core::ParseNumberList(pos, source_, field + ".pos");
    const std::vector<double> q = core::ParseNumberList(quat, source_, field + ".quat");
    if (p.size() != 3) throw core::InputError(source_, field + ".pos", "expected 3 numbers");
    if (q.size() != 4) throw core::InputError(source_, field + ".quat", "expected 4 numbers");
    const Eigen::Quaterniond quat_e(q[0], q[1], q[2], q[3]);  // MJCF order w x y z
    if (!(quat_e.norm() > 1e-9)) throw core::InputError(source_, field + ".quat", "zero norm");
    return core::MakePose({p[0], p[1], p[2]}, quat_e);
  }

  void Geom(const XMLElement* g, const core::Pose& X_WP, const std::string& childclass,
            const std::string& body, int k) {
    const std::string cls = g->Attribute("class") ? g->Attribute("class") : childclass;
    const char* gname = g->Attribute("name");
    const std::string name = gname ? gname : body + "/geom" + std::to_string(k);
    const std::string field = "geom " + name;
    const int contype = std::stoi(Attr(g, cls, "contype", "1"));
    const int conaffinity = std::stoi(Attr(g, cls, "conaffinity", "1"));
    if (contype == 0 && conaffinity == 0) return;  // visual only
    // a contact stand-in gives MuJoCo a cheaper shape for a solid read here as itself
    if (std::stoi(Attr(g, cls, "group", "0")) == core::kContactStandInGroup) return;
    const std::string type = Attr(g, cls, "type", "sphere");
    const std::vector<double> size =
        core::ParseNumberList(Attr(g, cls, "size", ""), source_, field + ".size");
    auto need = [&](std::size_t n) {
      if (size.size() < n)
        throw core::InputError(source_, field + ".size",
                               "type " + type + " needs " + std::to_string(n) + " numbers");
      for (std::size_t i = 0; i < n; ++i) {
        if (!(size[i] > 0)) throw core::InputError(source_, field + ".size", "must be > 0");
      }
    };
    StaticGeom s;
    s.name = name;
    s.X_WG = X_WP * Placement(g, cls, field, true);
    if (type == "plane") {
      s.shape = Primitive::Halfspace();
    } else if (type == "box") {
      need(3);
      s.shape = Primitive::Box({size[0], size[1], size[2]});
    } else if (type == "sphere") {
      need(1);
      s.shape = Primitive::Sphere(size[0]);
    } else if (type == "cylinder") {
      need(2);
      s.shape = Primitive::Cylinder(size[0], size[1]);
    } else if (type == "capsule") {
      need(2);
      s.shape = Primitive::Capsule(size[0], size[1]);
    } else {
      throw core::InputError(source_, field, "geom type '" + type + "' is not supported");
    }
    out_.geoms.push_back(s);
  }

  void Body(const XMLElement* b, const core::Pose& X_WB, const std::string& childclass,
            const std::string& name) {
    if (name == mount_) {
      out_.X_WB = X_WB;
      mount_found_ = true;
    }
    int k = 0;
    for (const XMLElement* g = b->FirstChildElement("geom"); g; g = g->NextSiblingElement("geom"))
      Geom(g, X_WB, childclass, name, k++);
    for (const XMLElement* c = b->FirstChildElement("body"); c; c = c->NextSiblingElement("body")) {
      const char* cname = c->Attribute("name");
      const std::string child = cname ? cname : name + "/body";
      // a body with a joint moves: it is not a static obstacle, nor is anything below it
      if (c->FirstChildElement("joint") || c->FirstChildElement("freejoint")) continue;
      const std::string cc = c->Attribute("childclass") ? c->Attribute("childclass") : childclass;
      Body(c, X_WB * Placement(c, cc, "body " + child, false), cc, child);
    }
  }

  std::string source_;
  std::string mount_;
  std::map<std::string, Attributes> classes_;
  Workcell out_;
  bool mount_found_ = false;
};

}  // namespace

Workcell ParseWorkcell(const std::string& mjcf_text, const std::string& source,
                       const std::string& arm_mount_body) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(mjcf_text.c_str(), mjcf_text.size()) != tinyxml2::XML_SUCCESS)
    throw core::InputError(source, "", std::string("bad XML: ") + doc.ErrorStr());
  return Reader(source, arm_mount_body).Read(doc);
}

Workcell ReadWorkcell(const std::string& mjcf_path, const std::string& arm_mount_body) {
  std::ifstream in(mjcf_path);
  if (!in) throw core::InputError(mjcf_path, "", "cannot read the workcell file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseWorkcell(ss.str(), mjcf_path, arm_mount_body);
}

}  // namespace wg::planning
