// Contact sets with hand-derived properties, shared by the grasp tests.
#pragma once

#include <cmath>
#include <random>

#include "grasp/contact_model.h"
#include "grasp/wrench_space.h"

namespace wg::grasp::testing {

inline core::Wrench W6(double fx, double fy, double fz, double tx, double ty, double tz) {
  core::Wrench w;
  w << fx, fy, fz, tx, ty, tz;
  return w;
}

// Contacts at angles theta_k = 2 pi k / count on a circle of radius rho in the xy plane, com at
// the origin, normals rotated by beta (in the plane) away from pointing at the centre:
// n = -cos(beta) e_r - sin(beta) e_theta, first cone edge along t = sin(beta) e_r - cos(beta)
// e_theta (in-plane tangent) unless `tangent_up`, which puts it along +z.
inline ContactSet RingGrasp(int count, double rho, double mu, double beta = 0,
                            bool tangent_up = false,
                            ContactModel model = ContactModel::kPointWithFriction, int edges = 8) {
  ContactSet set;
  set.params.model = model;
  set.params.mu = mu;
  set.params.cone_edges = edges;
  for (int k = 0; k < count; ++k) {
    const double th = 2 * M_PI * k / count;
    const Eigen::Vector3d e_r(std::cos(th), std::sin(th), 0), e_t(-std::sin(th), std::cos(th), 0);
    Contact c;
    c.p = rho * e_r;
    c.n = -std::cos(beta) * e_r - std::sin(beta) * e_t;
    c.t = tangent_up ? Eigen::Vector3d::UnitZ()
                     : Eigen::Vector3d(std::sin(beta) * e_r - std::cos(beta) * e_t);
    set.contacts.push_back(c);
  }
  return set;
}

// Random contacts on a sphere of radius ~0.05 around a random com, normals tilted up to ~40 deg
// from pointing at the com; mixes force-closure and non-force-closure grasps.
inline ContactSet RandomGrasp(std::mt19937& rng, int count, ContactModel model) {
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  ContactSet set;
  set.params.model = model;
  set.params.mu = 0.2 + 0.8 * u(rng);
  set.params.cone_edges = 4 + static_cast<int>(u(rng) * 6);
  set.params.torsion = 0.01 * u(rng);
  set.com = Eigen::Vector3d(g(rng), g(rng), g(rng)) * 0.1;
  // some grasps keep all contacts on one hemisphere, so they are often not force closure
  const bool one_sided = u(rng) < 0.4;
  for (int k = 0; k < count; ++k) {
    Eigen::Vector3d d(g(rng), g(rng), g(rng));
    d.normalize();
    if (one_sided && d.z() > 0) d.z() = -d.z();
    Contact c;
    c.p = set.com + (0.03 + 0.04 * u(rng)) * d;
    const Eigen::Vector3d tilt(g(rng), g(rng), g(rng));
    c.n = (-d + 0.4 * tilt.normalized() * u(rng)).normalized();
    set.contacts.push_back(c);
  }
  return set;
}

// Rigidly moves a contact set by X (points, normals, tangents and com).
inline ContactSet Moved(const ContactSet& set, const core::Pose& X) {
  ContactSet out = set;
  out.com = X * set.com;
  for (Contact& c : out.contacts) {
    c.p = X * c.p;
    c.n = X.linear() * c.n;
    if (c.t) c.t = X.linear() * *c.t;
  }
  return out;
}

}  // namespace wg::grasp::testing
