#include "sim/scene_composer.h"

#include <tinyxml2.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "core/atomic_file.h"
#include "core/data_dir.h"
#include "core/error.h"
#include "core/workcell_conventions.h"
#include "image_io/png.h"
#include "sim/tag_image.h"

namespace wg::sim {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

std::string Fmt(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}
template <typename V>
std::string FmtVec(const V& v) {
  std::string out;
  for (int i = 0; i < int(v.size()); ++i) out += (i ? " " : "") + Fmt(v(i));
  return out;
}
std::string FmtQuat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);  // MuJoCo order: w x y z
  return Fmt(q.w()) + " " + Fmt(q.x()) + " " + Fmt(q.y()) + " " + Fmt(q.z());
}

void LoadXmlFile(XMLDocument& doc, const std::string& path) {
  if (!core::PathExists(path)) throw core::InputError(path, "", "model file not found");
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw core::InputError(path, "", std::string("malformed XML: ") + doc.ErrorStr());
  if (!doc.RootElement() || std::string(doc.RootElement()->Name()) != "mujoco")
    throw core::InputError(path, "", "root element must be <mujoco>");
}

XMLElement* FindBody(XMLElement* parent, const std::string& name) {
  for (XMLElement* e = parent->FirstChildElement(); e; e = e->NextSiblingElement()) {
    if (std::string(e->Name()) == "body") {
      const char* n = e->Attribute("name");
      if (n && name == n) return e;
      if (XMLElement* found = FindBody(e, name)) return found;
    }
  }
  return nullptr;
}

XMLElement* Section(XMLDocument& doc, const char* name) {
  XMLElement* root = doc.RootElement();
  if (XMLElement* e = root->FirstChildElement(name)) return e;
  return root->InsertNewChildElement(name);
}

// Merges model `src` into `dst`: its worldbody bodies go under dst's body `attach_to`; its
// defaults, assets, contacts, equalities, actuators and sensors are appended to dst's sections.
// Compiler, option, size and visual stay those of dst.
void Attach(XMLDocument& dst, const std::string& dst_source, const std::string& attach_to,
            XMLDocument& src) {
  XMLElement* target = FindBody(Section(dst, "worldbody"), attach_to);
  if (!target) throw core::InputError(dst_source, attach_to, "no body of that name to attach to");
  for (XMLElement* e = src.RootElement()->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string name = e->Name();
    if (name == "compiler" || name == "option" || name == "size" || name == "visual") continue;
    XMLElement* into = name == "worldbody" ? target : Section(dst, name.c_str());
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement())
      into->InsertEndChild(c->DeepClone(&dst));
  }
}

XMLElement* Add(XMLElement* parent, const char* name) {
  return parent->InsertNewChildElement(name);
}

// How an object collides. kGeneral: its box with everything (contype 1, conaffinity 1).
// kOnSupport: its box (contype 4, conaffinity 7) with the hand, the arm (conaffinity 5), the
// floor, the walls and other objects, but not with the table top (contype 8, conaffinity 3); the
// table top touches eight small spheres at the box's corners instead (contype 0, conaffinity 8).
// Why: MuJoCo 2.2's box-box collider launched a cuboid resting on the table box at some poses (a
// variant at yaw -34.2 deg, (0.605, -0.030) m flew 1.5 m in 0.3 s while the arm held still), while
// sphere-box contacts are exact; the corners carry the object as the box's own corners would.
enum class ObjectContacts { kGeneral, kOnSupport };

// The spheres the table top carries an object by (see ObjectContacts), inside the box's corners.
void AddCornerSpheres(XMLElement* body, const core::ObjectSpec& o) {
  // 1 um proud of the faces: a box resting on the table is then in contact from its first
  // mj_forward on (at exactly zero distance MuJoCo reports no sphere-box contact)
  const double r = 0.001, proud = 1e-6;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d sign(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
    const Eigen::Vector3d p =
        (0.5 * o.size - Eigen::Vector3d::Constant(r - proud)).cwiseProduct(sign);
    XMLElement* g = Add(body, "geom");
    g->SetAttribute("name", (o.name + "_corner_" + std::to_string(i)).c_str());
    g->SetAttribute("type", "sphere");
    g->SetAttribute("size", Fmt(r).c_str());
    g->SetAttribute("pos", FmtVec(p).c_str());
    g->SetAttribute("mass", "0");
    g->SetAttribute("friction", (Fmt(o.friction) + " 0.005 0.0001").c_str());
    g->SetAttribute("condim", "4");
    g->SetAttribute("solref", "0.005 1");
    g->SetAttribute("solimp", "0.95 0.99 0.001");
    g->SetAttribute("contype", "0");
    g->SetAttribute("conaffinity", "8");
    g->SetAttribute("group", "3");
  }
}

void AddObject(XMLDocument& doc, const core::ObjectSpec& o, ComposedScene& scene, bool free_joint,
               ObjectContacts contacts = ObjectContacts::kGeneral) {
  XMLElement* world = Section(doc, "worldbody");
  XMLElement* asset = Section(doc, "asset");
  XMLElement* body = Add(world, "body");
  body->SetAttribute("name", o.name.c_str());
  body->SetAttribute("pos", FmtVec(o.X_WO.translation()).c_str());
  body->SetAttribute("quat", FmtQuat(o.X_WO.linear()).c_str());
  if (free_joint) Add(body, "freejoint")->SetAttribute("name", (o.name + "_joint").c_str());
  // uniform-density cuboid: I_xx = m (b^2 + c^2) / 12, ...
  const Eigen::Vector3d s2 = o.size.cwiseProduct(o.size);
  const Eigen::Vector3d I(o.mass * (s2.y() + s2.z()) / 12, o.mass * (s2.x() + s2.z()) / 12,
                          o.mass * (s2.x() + s2.y()) / 12);
  XMLElement* inertial = Add(body, "inertial");
  inertial->SetAttribute("pos", "0 0 0");
  inertial->SetAttribute("mass", Fmt(o.mass).c_str());
  inertial->SetAttribute("diaginertia", FmtVec(I).c_str());
  XMLElement* geom = Add(body, "geom");
  geom->SetAttribute("name", (o.name + "_geom").c_str());
  geom->SetAttribute("type", "box");
  geom->SetAttribute("size", FmtVec(0.5 * o.size).c_str());
  geom->SetAttribute("rgba", FmtVec(o.rgba).c_str());
  geom->SetAttribute("friction", (Fmt(o.friction) + " 0.005 0.0001").c_str());
  geom->SetAttribute("condim", "4");
  geom->SetAttribute("solref", "0.005 1");
  geom->SetAttribute("solimp", "0.95 0.99 0.001");
  const bool on_support = contacts == ObjectContacts::kOnSupport;
  geom->SetAttribute("contype", on_support ? "4" : "1");
  geom->SetAttribute("conaffinity", on_support ? "7" : "1");
  if (on_support) AddCornerSpheres(body, o);
  for (const auto& m : o.markers) {
    const std::string tex = "tag36h11_" + std::to_string(m.id);
    if (!scene.files.count(tex + ".png")) {
      scene.files[tex + ".png"] = image_io::EncodePng(Tag36h11Image(m.id));
      XMLElement* t = Add(asset, "texture");
      t->SetAttribute("name", tex.c_str());
      t->SetAttribute("type", "2d");
      t->SetAttribute("file", (tex + ".png").c_str());
      XMLElement* mat = Add(asset, "material");
      mat->SetAttribute("name", (tex + "_mat").c_str());
      mat->SetAttribute("texture", tex.c_str());
      mat->SetAttribute("specular", "0");
      mat->SetAttribute("shininess", "0");
      mat->SetAttribute("reflectance", "0");
    }
    // a thin visual plate on the face, its frame aligned with the marker frame M; MuJoCo maps a 2d
    // texture onto the box's +z face with the image's top row towards +y (pinned by a test)
    const double half = 0.5 * PrintedTagWidth(m.size);
    const double thickness = 0.0002;
    const Eigen::Vector3d p = m.X_OM.translation() + m.X_OM.linear().col(2) * thickness;
    XMLElement* g = Add(body, "geom");
    g->SetAttribute("name", MarkerGeomName(o.name, m.id).c_str());
    g->SetAttribute("type", "box");
    g->SetAttribute("size", (Fmt(half) + " " + Fmt(half) + " " + Fmt(thickness)).c_str());
    g->SetAttribute("pos", FmtVec(p).c_str());
    g->SetAttribute("quat", FmtQuat(m.X_OM.linear()).c_str());
    g->SetAttribute("material", (tex + "_mat").c_str());
    g->SetAttribute("contype", "0");
    g->SetAttribute("conaffinity", "0");
    g->SetAttribute("mass", "0");
    g->SetAttribute("group", "2");
  }
}

std::string ModelPath(const std::string& file) { return core::DataPath("models/" + file); }

std::string Print(XMLDocument& doc) {
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

// Removes the wrist's force and torque sensors: for them MuJoCo runs its post-constraint pass
// (mj_rnePostConstraint) every step, ~3 % of a step, though sensors do not act on the physics.
// Simulation computes the same reading when it is read (WristForceTorqueS).
void RemoveWristForceTorque(XMLDocument& doc) {
  XMLElement* sensors = Section(doc, "sensor");
  for (const char* type : {"force", "torque"})
    while (XMLElement* e = sensors->FirstChildElement(type)) sensors->DeleteChild(e);
}

}  // namespace

std::string MarkerGeomName(const std::string& object, int id) {
  return object + "_marker_" + std::to_string(id);
}

ComposedScene ComposeWorkcellScene(const core::Scenario& scenario) {
  ComposedScene scene;
  XMLDocument doc, arm, hand;
  LoadXmlFile(doc, scenario.workcell);
  LoadXmlFile(arm, ModelPath("lwr4plus.xml"));
  LoadXmlFile(hand, ModelPath("barrett_hand.xml"));
  Attach(doc, scenario.workcell, "arm_mount", arm);
  Attach(doc, ModelPath("lwr4plus.xml"), "flange", hand);
  // the hand's mount sits against the wrist housing it is bolted to
  for (const char* wrist : {"arm_6_link", "arm_7_link"}) {
    XMLElement* ex = Add(Section(doc, "contact"), "exclude");
    ex->SetAttribute("body1", wrist);
    ex->SetAttribute("body2", "hand_mount_link");
  }
  for (const auto& o : scenario.objects) AddObject(doc, o, scene, true, ObjectContacts::kOnSupport);
  RemoveWristForceTorque(doc);
  scene.xml = Print(doc);
  return scene;
}

// The hand alone, its mount welded to a mocap body, in a model named `model` with `gravity`: the
// common part of the generator's and the task trial's models.
void ComposeHandRig(XMLDocument& doc, const std::string& model, const std::string& gravity) {
  std::string xml = R"(<mujoco model="MODEL">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" gravity="GRAVITY" cone="elliptic" impratio="10" noslip_iterations="5"
          solver="Newton" iterations="50" tolerance="1e-8"/>
  <size njmax="600" nconmax="150"/>
  <visual><global offwidth="1280" offheight="960"/><quality shadowsize="0" offsamples="0"/></visual>
  <worldbody>
    <light directional="true" pos="0 0 3" dir="0 0 -1"/>
    <body name="hand_mocap" mocap="true"/>
    <body name="hand_base"><freejoint name="hand_free"/></body>
  </worldbody>
  <equality><weld name="hand_mocap_weld" body1="hand_mocap" body2="hand_base" solref="0.002 1"/></equality>
</mujoco>)";
  xml.replace(xml.find("MODEL"), 5, model);
  xml.replace(xml.find("GRAVITY"), 7, gravity);
  doc.Parse(xml.c_str());
  XMLDocument hand;
  LoadXmlFile(hand, ModelPath("barrett_hand.xml"));
  Attach(doc, "hand_only", "hand_base", hand);
}

ComposedScene ComposeHandOnlyScene(const core::ObjectSpec& object, bool free_object) {
  ComposedScene scene;
  XMLDocument doc;
  ComposeHandRig(doc, "hand_only", "0 0 0");
  AddObject(doc, object, scene, free_object);
  scene.xml = Print(doc);
  return scene;
}

ComposedScene ComposeHandTaskScene(const core::ObjectSpec& object, double table_top_z) {
  ComposedScene scene;
  XMLDocument doc;
  // the hand-only model with gravity and a table under the object, whose contact settings are the
  // workcell's table_top (a low friction, so that the object's friction decides)
  ComposeHandRig(doc, "hand_task_trial", "0 0 -9.81");
  RemoveWristForceTorque(doc);  // no trial reads it
  // the table as the workcell's: a box that touches an object's corner spheres (see
  // ObjectContacts), and its upper face as a plane the hand touches (a contact stand-in, see
  // core::kContactStandInGroup)
  const Eigen::Vector3d p = object.X_WO.translation();
  auto add_table_geom = [&](const char* name, const char* type, double z, const char* size,
                            const char* contype, const char* conaffinity) {
    XMLElement* g = Add(Section(doc, "worldbody"), "geom");
    g->SetAttribute("name", name);
    g->SetAttribute("type", type);
    g->SetAttribute("pos", FmtVec(Eigen::Vector3d(p.x(), p.y(), z)).c_str());
    g->SetAttribute("size", size);
    g->SetAttribute("contype", contype);
    g->SetAttribute("conaffinity", conaffinity);
    g->SetAttribute("friction", "0.1 0.005 0.0001");
    g->SetAttribute("solref", "0.005 1");
    g->SetAttribute("solimp", "0.95 0.99 0.001");
    g->SetAttribute("condim", "4");
    return g;
  };
  add_table_geom("trial_table_top", "box", table_top_z - 0.025, "0.5 0.5 0.025", "8", "0");
  add_table_geom("trial_table", "plane", table_top_z, "0.5 0.5 0.5", "0", "3")
      ->SetAttribute("group", core::kContactStandInGroup);
  AddObject(doc, object, scene, true, ObjectContacts::kOnSupport);
  // a camera for videos of trials, turned towards the object wherever it goes
  XMLElement* cam = Add(Section(doc, "worldbody"), "camera");
  cam->SetAttribute("name", kTrialCamera);
  cam->SetAttribute("mode", "targetbody");
  cam->SetAttribute("target", object.name.c_str());
  cam->SetAttribute("pos", FmtVec(p + Eigen::Vector3d(0.55, -0.55, 0.35)).c_str());
  // a fixture that holds the object where it rests (HandSimulation::HoldObject switches it on):
  // the physics benchmark closes the fingers on the object held still, as the generator does
  XMLElement* fixture = Add(Section(doc, "equality"), "weld");
  fixture->SetAttribute("name", "object_fixture");
  fixture->SetAttribute("body1", object.name.c_str());
  fixture->SetAttribute("active", "false");
  fixture->SetAttribute("solref", "0.002 1");
  scene.xml = Print(doc);
  return scene;
}

void SaveComposedScene(const ComposedScene& scene, const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  // every file is written before any appears, so a failure leaves none of them
  std::vector<std::unique_ptr<core::AtomicFile>> files;
  auto write = [&](const std::string& p, const void* data, size_t n) {
    files.push_back(std::make_unique<core::AtomicFile>(p, "--save-model"));
    std::ofstream out(files.back()->temp_path(), std::ios::binary);
    out.write(static_cast<const char*>(data), std::streamsize(n));
    out.close();
    if (!out) throw core::InputError(p, "", "cannot write file");
  };
  try {
    for (const auto& [name, bytes] : scene.files)
      write((dir / name).string(), bytes.data(), bytes.size());
    write(path, scene.xml.data(), scene.xml.size());
  } catch (...) {
    // the newest first, so that the first file's folders are empty when it removes them
    for (auto it = files.rbegin(); it != files.rend(); ++it) (*it)->Discard();
    throw;
  }
  for (auto& f : files) f->Commit();
}

}  // namespace wg::sim
