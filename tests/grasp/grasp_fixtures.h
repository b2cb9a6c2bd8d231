// Contact sets with hand-derived properties, shared by the grasp tests.
#pragma once

#include <cmath>
#include <random>

#include "grasp/contact_model.h"
#include "grasp/contacts_json.h"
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

// The contacts of a grasp generated on the paper's box: three pairs of contacts, each pair on one
// face with equal normals and the cone edges of both along a box axis, as regular as a grasp gets.
inline ContactSet PairedContactsOnThreeFaces() {
  return ParseContacts(nlohmann::json::parse(R"({"model": "pcwf", "mu": 0.8, "cone_edges": 8,
    "com": [0, 0, 0], "r_max": 0.10862780491200216, "contacts": [
    {"n": [0, 0, -1], "t": [1, 0, 0],
     "p": [0.004648523764872912, 0.023481339973644322, 0.09996194696618045]},
    {"n": [0, 0, -1], "t": [1, 0, 0],
     "p": [0.004648980423174011, 0.0064813401629619585, 0.09996319479059142]},
    {"n": [-0.32131534102439585, 0, 0.9469722549380083], "t": [0, 1, 0],
     "p": [0.029982326448348487, 0.025499756883615856, -0.09994791296610105]},
    {"n": [-0.32131534102439585, 0, 0.9469722549380083], "t": [0, 1, 0],
     "p": [0.029982978159467256, 0.004499757260899627, -0.09994983367223895]},
    {"n": [0, 1, 0], "t": [1, 0, 0],
     "p": [0.002562813756283912, -0.029967472845311503, 0.03648468144485805]},
    {"n": [0, 1, 0], "t": [1, 0, 0],
     "p": [0.0025627053888969365, -0.029967500754544546, 0.05348468144442103]}]})"),
                       "paired contacts");
}

}  // namespace wg::grasp::testing
