// The contacts.json and wrenches.json formats (read by `wrenchgrasp gws`, written by the grasp
// database, so both go through this one parser and writer).
//
// contacts.json:
//   {"model": "fpc" | "pcwf" | "sfce",      required
//    "mu": 0.8,                             required unless model is "fpc"; >= 0
//    "cone_edges": 8,                       optional integer >= 3, default 8
//    "torsion": 0.005,                      optional, sfce torsional coefficient [m], >= 0
//    "com": [x, y, z],                      required, centre of mass
//    "torque_scale": 20.0,                  optional, > 0 [1/m]
//    "r_max": 0.05,                         optional, > 0 [m], used when torque_scale is absent
//    "contacts": [{"p": [x, y, z],          required
//                  "n": [x, y, z],          required, unit (|n| within 1e-6 of 1), into the object
//                  "t": [x, y, z],          optional, first cone edge direction, not parallel to n
//                  "mu": 0.5,               optional per-contact friction override
//                  "part": "f1",            optional annotation: the hand part (palm, f1, f2, f3)
//                  "normal_force": 3.2}]}   optional annotation: normal force at stall [N]
//   A grasp printed by `grasps show --json` is a contacts file too: its annotations (id, object,
//   candidate, X_OE, q_pre, q_gr, q_gr_distal, rank, epsilon, volume, force_closure, n_planes,
//   gws_torque_scale) are known keys that the parser ignores.
//   Any other key is an error naming the closest known key: a misspelt optional field
//   ("cone_egdes") must not fall back to its default silently. The annotations are read by the
//   grasp database. Without torque_scale and r_max the torque scale is 1 / (largest |p - com|)
//   (TorqueScale).
// wrenches.json: {"wrenches": [[fx, fy, fz, tx, ty, tz], ...]} in the contacts' frame, torques
//   about com.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "grasp/contact_model.h"

namespace wg::grasp {

// Each throws core::InputError naming `source` (a file name) and the offending field for a
// missing or mistyped field, a wrong vector length, a non-finite number, a zero or non-unit
// normal, a tangent parallel to the normal or an out-of-range value.
ContactSet ParseContacts(const nlohmann::json& doc, const std::string& source);
WrenchMatrix ParseWrenches(const nlohmann::json& doc, const std::string& source);

// Read and parse a file; also throw core::InputError when the file is missing or not JSON.
ContactSet ReadContactsFile(const std::string& path);
WrenchMatrix ReadWrenchesFile(const std::string& path);

// The contacts.json document for a contact set; ParseContacts(ContactsToJson(s)) == s.
nlohmann::json ContactsToJson(const ContactSet& set);

}  // namespace wg::grasp
