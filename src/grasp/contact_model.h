// Contact models and the primitive contact wrenches they contribute to a grasp wrench space.
//
// A primitive wrench is w = [f; tau] (force first) expressed in the object frame about the
// object's centre of mass, in physical units (N, N m). Every primitive has a unit normal force
// component, so a convex combination of primitives has a sum of normal forces <= 1 (the L1 GWS).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/wrench.h"

namespace wg::grasp {

// Columns are wrenches [f; tau].
using WrenchMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic>;

enum class ContactModel {
  kFrictionless,       // "fpc": frictionless point contact, one primitive f = n
  kPointWithFriction,  // "pcwf": point contact with Coulomb friction, m-edge inscribed cone
  kSoftFinger,         // "sfce": soft finger, elliptic friction with torsion, linearised
};

// The file-format names "fpc", "pcwf", "sfce".
const char* ContactModelName(ContactModel model);
// Returns nullopt for an unknown name.
std::optional<ContactModel> ContactModelFromName(const std::string& name);

// Parameters shared by all contacts of a grasp.
struct ContactParams {
  ContactModel model = ContactModel::kPointWithFriction;
  double mu = 0.5;     // Coulomb friction coefficient, >= 0 (unused by kFrictionless)
  int cone_edges = 8;  // m, edges of the linearised cone, >= 3 (unused by kFrictionless)
  // Soft finger only: torsional friction coefficient [m], |tau_n| <= torsion * f_n. A patch of
  // radius ~1 cm with mu ~0.5 gives a few mm; 0.005 m is the default.
  double torsion = 0.005;
};

// One contact on the object, all vectors in the object frame.
struct Contact {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();   // contact point
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();  // unit normal into the object (the finger's push)
  // Direction of the first cone edge's tangential part; projected onto the tangent plane.
  // Without it, DefaultTangent(n) is used.
  std::optional<Eigen::Vector3d> t;
  std::optional<double> mu;  // overrides ContactParams::mu for this contact
};

// The contacts of one grasp with the object's centre of mass (same frame as the contacts).
struct ContactSet {
  ContactParams params;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  // Torque scale lambda [1/m]: the GWS is built on [f; lambda tau]. Precedence: torque_scale,
  // then 1 / r_max, then 1 / (largest distance from com to a contact point), then 1.
  std::optional<double> torque_scale;
  std::optional<double> r_max;  // largest distance from the com to the object surface [m]
  std::vector<Contact> contacts;
};

// The tangent used when a contact has no t: the coordinate axis least aligned with n (x before
// y before z on ties), projected onto the tangent plane and normalised.
// Precondition: n is a unit vector.
Eigen::Vector3d DefaultTangent(const Eigen::Vector3d& n);

// Unit tangent t1 for a contact (from c.t if given, else DefaultTangent). Returns nullopt when
// c.t is (nearly) parallel to n or zero.
std::optional<Eigen::Vector3d> ContactTangent(const Contact& c);

// The m force edges of an inscribed Coulomb cone: f_j = n + mu (cos a_j t1 + sin a_j t2),
// a_j = 2 pi j / m, t2 = n x t1, so every edge has unit normal component.
// Preconditions: n, t1 unit and orthogonal, mu >= 0, m >= 1.
std::vector<Eigen::Vector3d> ConeEdges(const Eigen::Vector3d& n, const Eigen::Vector3d& t1,
                                       double mu, int m);

// Primitive wrenches of one contact about com, in physical units, one per column:
//  - kFrictionless: [n; r x n]
//  - kPointWithFriction: one per cone edge [f_j; r x f_j]
//  - kSoftFinger: the cone edges plus the two pure-torsion primitives [n; r x n +- torsion n].
//    These points lie on the friction ellipsoid (f_t / mu)^2 + (tau_n / torsion)^2 <= f_n^2, so
//    their hull is an inscribed (conservative) linearisation.
// r = p - com. Returns an empty matrix when the contact is invalid (non-finite values, a normal
// that is not unit within 1e-6, a tangent parallel to n, mu < 0, m < 3 for friction models).
WrenchMatrix PrimitiveWrenches(const Contact& c, const ContactParams& params,
                               const Eigen::Vector3d& com);

// Why PrimitiveWrenches would reject this contact, or an empty string when it is valid.
std::string ValidateContact(const Contact& c, const ContactParams& params);

// The torque scale lambda of a contact set following the precedence documented on ContactSet.
// Invalid (non-positive or non-finite) explicit values fall through to the next rule.
double TorqueScale(const ContactSet& set);

}  // namespace wg::grasp
