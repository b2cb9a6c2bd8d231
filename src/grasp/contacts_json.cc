#include "grasp/contacts_json.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/known_keys.h"

namespace wg::grasp {
namespace {
using nlohmann::json;

class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& message) const {
    throw core::InputError(source_, field, message);
  }

  const json& Required(const json& obj, const std::string& key, const std::string& field) const {
    if (!obj.is_object()) Fail(field, "expected an object");
    auto it = obj.find(key);
    if (it == obj.end()) Fail(field, "missing");
    return *it;
  }

  double Number(const json& v, const std::string& field) const {
    if (!v.is_number()) Fail(field, "expected a number, got " + std::string(v.type_name()));
    const double x = v.get<double>();
    if (!std::isfinite(x)) Fail(field, "not a finite number");
    return x;
  }

  // An object with only the keys in `known` (a misspelt key must not fall back to a default).
  void Known(const json& obj, const std::string& field,
             const std::vector<std::string>& known) const {
    if (!obj.is_object()) Fail(field, "expected an object");
    std::vector<std::string> present;
    for (auto it = obj.begin(); it != obj.end(); ++it) present.push_back(it.key());
    core::CheckKeys(present, known, source_, field);
  }

  Eigen::Vector3d Vector3(const json& v, const std::string& field) const {
    if (!v.is_array()) Fail(field, "expected an array of 3 numbers");
    if (v.size() != 3) Fail(field, "expected 3 numbers, got " + std::to_string(v.size()));
    Eigen::Vector3d out;
    for (int i = 0; i < 3; ++i) out(i) = Number(v[i], field + "[" + std::to_string(i) + "]");
    return out;
  }

 private:
  std::string source_;
};

json ReadJsonFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::InputError(path, "", "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return json::parse(text.str());
  } catch (const json::exception& e) {
    // parse_error, and out_of_range for a number beyond double (e.g. 1e99999)
    throw core::InputError(path, "", std::string("invalid JSON: ") + e.what());
  }
}

json ToJson(const Eigen::Vector3d& v) { return json::array({v(0), v(1), v(2)}); }
}  // namespace

ContactSet ParseContacts(const json& doc, const std::string& source) {
  const Reader r(source);
  if (!doc.is_object()) r.Fail("", "expected a JSON object");
  // the contacts format, then the grasp annotations `grasps show --json` adds (gws ignores them)
  r.Known(doc, "", {"model",         "mu",        "cone_edges",
                    "torsion",       "com",       "torque_scale",
                    "r_max",         "contacts",  "id",
                    "object",        "candidate", "X_OE",
                    "q_pre",         "q_gr",      "q_gr_distal",
                    "rank",          "epsilon",   "volume",
                    "force_closure", "n_planes",  "gws_torque_scale"});
  ContactSet set;
  const json& model = r.Required(doc, "model", "model");
  if (!model.is_string()) r.Fail("model", "expected a string");
  const auto m = ContactModelFromName(model.get<std::string>());
  if (!m) r.Fail("model", "unknown model '" + model.get<std::string>() + "' (fpc, pcwf, sfce)");
  set.params.model = *m;
  const bool friction = *m != ContactModel::kFrictionless;

  if (friction || doc.contains("mu")) {
    set.params.mu = r.Number(r.Required(doc, "mu", "mu"), "mu");
    if (set.params.mu < 0) r.Fail("mu", "must be >= 0");
  }
  if (doc.contains("cone_edges")) {
    const json& e = doc["cone_edges"];
    if (!e.is_number_integer()) r.Fail("cone_edges", "expected an integer");
    // read wide: a value beyond int must not wrap around into the valid range
    const std::int64_t edges = e.get<std::int64_t>();
    if (edges < 3 || edges > 1000000) r.Fail("cone_edges", "must be within 3 .. 1000000");
    set.params.cone_edges = int(edges);
  }
  if (doc.contains("torsion")) {
    set.params.torsion = r.Number(doc["torsion"], "torsion");
    if (set.params.torsion < 0) r.Fail("torsion", "must be >= 0");
  }
  set.com = r.Vector3(r.Required(doc, "com", "com"), "com");
  if (doc.contains("torque_scale")) {
    set.torque_scale = r.Number(doc["torque_scale"], "torque_scale");
    if (*set.torque_scale <= 0) r.Fail("torque_scale", "must be > 0");
  }
  if (doc.contains("r_max")) {
    set.r_max = r.Number(doc["r_max"], "r_max");
    if (*set.r_max <= 0) r.Fail("r_max", "must be > 0");
  }

  const json& contacts = r.Required(doc, "contacts", "contacts");
  if (!contacts.is_array()) r.Fail("contacts", "expected an array");
  for (size_t i = 0; i < contacts.size(); ++i) {
    const std::string field = "contacts[" + std::to_string(i) + "]";
    const json& c = contacts[i];
    r.Known(c, field, {"p", "n", "t", "mu", "part", "normal_force"});
    Contact contact;
    contact.p = r.Vector3(r.Required(c, "p", field + ".p"), field + ".p");
    contact.n = r.Vector3(r.Required(c, "n", field + ".n"), field + ".n");
    const double norm = contact.n.norm();
    if (norm == 0) r.Fail(field + ".n", "zero normal");
    if (std::abs(norm - 1.0) > 1e-6) {
      r.Fail(field + ".n", "not a unit vector (|n| = " + std::to_string(norm) + ")");
    }
    if (c.contains("t")) {
      contact.t = r.Vector3(c["t"], field + ".t");
      if (!ContactTangent(contact)) r.Fail(field + ".t", "zero or parallel to the normal");
    }
    if (c.contains("mu")) {
      contact.mu = r.Number(c["mu"], field + ".mu");
      if (*contact.mu < 0) r.Fail(field + ".mu", "must be >= 0");
    }
    set.contacts.push_back(contact);
  }
  return set;
}

WrenchMatrix ParseWrenches(const json& doc, const std::string& source) {
  const Reader r(source);
  if (!doc.is_object()) r.Fail("", "expected a JSON object");
  r.Known(doc, "", {"wrenches"});
  const json& list = r.Required(doc, "wrenches", "wrenches");
  if (!list.is_array()) r.Fail("wrenches", "expected an array");
  WrenchMatrix W(6, list.size());
  for (size_t k = 0; k < list.size(); ++k) {
    const std::string field = "wrenches[" + std::to_string(k) + "]";
    if (!list[k].is_array()) r.Fail(field, "expected an array of 6 numbers");
    if (list[k].size() != 6)
      r.Fail(field, "expected 6 numbers, got " + std::to_string(list[k].size()));
    for (int i = 0; i < 6; ++i)
      W(i, k) = r.Number(list[k][i], field + "[" + std::to_string(i) + "]");
  }
  return W;
}

ContactSet ReadContactsFile(const std::string& path) {
  return ParseContacts(ReadJsonFile(path), path);
}

WrenchMatrix ReadWrenchesFile(const std::string& path) {
  return ParseWrenches(ReadJsonFile(path), path);
}

json ContactsToJson(const ContactSet& set) {
  json doc;
  doc["model"] = ContactModelName(set.params.model);
  doc["mu"] = set.params.mu;
  doc["cone_edges"] = set.params.cone_edges;
  if (set.params.model == ContactModel::kSoftFinger) doc["torsion"] = set.params.torsion;
  doc["com"] = ToJson(set.com);
  if (set.torque_scale) doc["torque_scale"] = *set.torque_scale;
  if (set.r_max) doc["r_max"] = *set.r_max;
  json contacts = json::array();
  for (const Contact& c : set.contacts) {
    json jc;
    jc["p"] = ToJson(c.p);
    jc["n"] = ToJson(c.n);
    if (c.t) jc["t"] = ToJson(*c.t);
    if (c.mu) jc["mu"] = *c.mu;
    contacts.push_back(jc);
  }
  doc["contacts"] = contacts;
  return doc;
}

}  // namespace wg::grasp
