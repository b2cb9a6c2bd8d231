#include "grasp/contact_model.h"

#include <cmath>

namespace wg::grasp {
namespace {
constexpr double kUnitTol = 1e-6;
constexpr double kParallelTol = 1e-6;

bool Finite(const Eigen::Vector3d& v) { return v.allFinite(); }
}  // namespace

const char* ContactModelName(ContactModel model) {
  switch (model) {
    case ContactModel::kFrictionless:
      return "fpc";
    case ContactModel::kPointWithFriction:
      return "pcwf";
    case ContactModel::kSoftFinger:
      return "sfce";
  }
  return "?";
}

std::optional<ContactModel> ContactModelFromName(const std::string& name) {
  if (name == "fpc") return ContactModel::kFrictionless;
  if (name == "pcwf") return ContactModel::kPointWithFriction;
  if (name == "sfce") return ContactModel::kSoftFinger;
  return std::nullopt;
}

Eigen::Vector3d DefaultTangent(const Eigen::Vector3d& n) {
  int axis = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(n(i)) < std::abs(n(axis))) axis = i;
  }
  const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
  return (e - e.dot(n) * n).normalized();
}

std::optional<Eigen::Vector3d> ContactTangent(const Contact& c) {
  if (!c.t) return DefaultTangent(c.n);
  const Eigen::Vector3d& t = *c.t;
  const double norm = t.norm();
  if (!(norm > 0) || !Finite(t)) return std::nullopt;
  const Eigen::Vector3d tan = t - t.dot(c.n) * c.n;
  // a tangent within ~1e-6 rad of the normal defines no direction
  if (tan.norm() <= kParallelTol * norm) return std::nullopt;
  return tan.normalized();
}

std::vector<Eigen::Vector3d> ConeEdges(const Eigen::Vector3d& n, const Eigen::Vector3d& t1,
                                       double mu, int m) {
  const Eigen::Vector3d t2 = n.cross(t1);
  std::vector<Eigen::Vector3d> edges;
  edges.reserve(m);
  for (int j = 0; j < m; ++j) {
    const double a = 2.0 * M_PI * j / m;
    edges.push_back(n + mu * (std::cos(a) * t1 + std::sin(a) * t2));
  }
  return edges;
}

std::string ValidateContact(const Contact& c, const ContactParams& params) {
  if (!Finite(c.p)) return "non-finite contact point";
  if (!Finite(c.n)) return "non-finite normal";
  if (std::abs(c.n.norm() - 1.0) > kUnitTol) return "normal is not a unit vector";
  if (params.model == ContactModel::kFrictionless) return "";
  const double mu = c.mu.value_or(params.mu);
  if (!std::isfinite(mu) || mu < 0) return "friction coefficient must be finite and >= 0";
  if (params.cone_edges < 3) return "cone_edges must be >= 3";
  if (params.model == ContactModel::kSoftFinger &&
      (!std::isfinite(params.torsion) || params.torsion < 0)) {
    return "torsion must be finite and >= 0";
  }
  if (!ContactTangent(c)) return "tangent is zero, non-finite or parallel to the normal";
  return "";
}

WrenchMatrix PrimitiveWrenches(const Contact& c, const ContactParams& params,
                               const Eigen::Vector3d& com) {
  if (!ValidateContact(c, params).empty() || !Finite(com)) return WrenchMatrix(6, 0);
  const Eigen::Vector3d n = c.n.normalized();
  const Eigen::Vector3d r = c.p - com;
  std::vector<Eigen::Vector3d> forces;
  if (params.model == ContactModel::kFrictionless) {
    forces.push_back(n);
  } else {
    Contact unit = c;
    unit.n = n;
    forces = ConeEdges(n, *ContactTangent(unit), c.mu.value_or(params.mu), params.cone_edges);
  }
  const bool soft = params.model == ContactModel::kSoftFinger;
  WrenchMatrix w(6, forces.size() + (soft ? 2 : 0));
  for (size_t j = 0; j < forces.size(); ++j) {
    w.col(j) << forces[j], r.cross(forces[j]);
  }
  if (soft) {
    // pure torsion about the normal at unit normal force, both senses
    const Eigen::Vector3d tau = r.cross(n);
    w.col(forces.size()) << n, tau + params.torsion * n;
    w.col(forces.size() + 1) << n, tau - params.torsion * n;
  }
  return w;
}

double TorqueScale(const ContactSet& set) {
  if (set.torque_scale && std::isfinite(*set.torque_scale) && *set.torque_scale > 0) {
    return *set.torque_scale;
  }
  if (set.r_max && std::isfinite(*set.r_max) && *set.r_max > 0) return 1.0 / *set.r_max;
  double r = 0;
  for (const Contact& c : set.contacts) {
    if (Finite(c.p) && Finite(set.com)) r = std::max(r, (c.p - set.com).norm());
  }
  return r > 0 ? 1.0 / r : 1.0;
}

}  // namespace wg::grasp
