// Field-by-field comparison of grasp records and sets, exact (==, no tolerance): what two runs of
// the generator must agree on when they are meant to make the same set. Each function returns ""
// when equal, else the first difference as "grasp <i> <field>" (a test prints it).
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "grasp/grasp.h"

namespace wg::testing {

inline std::string FirstDifference(const grasp::GraspRecord& a, const grasp::GraspRecord& b) {
  std::string out;
  auto check = [&](bool same, const char* field) {
    if (!same && out.empty()) out = field;
  };
  check(a.id == b.id, "id");
  check(a.object == b.object, "object");
  const grasp::GraspCandidate &ca = a.candidate, &cb = b.candidate;
  check(ca.index == cb.index && ca.face == cb.face && ca.u == cb.u && ca.v == cb.v &&
            ca.roll == cb.roll && ca.preshape == cb.preshape && ca.standoff == cb.standoff,
        "candidate");
  check(a.X_OE.matrix() == b.X_OE.matrix(), "X_OE");
  check(a.q_pre == b.q_pre, "q_pre");
  check(a.q_gr == b.q_gr, "q_gr");
  check(a.q_gr_distal == b.q_gr_distal, "q_gr_distal");
  const grasp::ContactSet &sa = a.contacts, &sb = b.contacts;
  check(sa.params.model == sb.params.model && sa.params.mu == sb.params.mu &&
            sa.params.cone_edges == sb.params.cone_edges && sa.params.torsion == sb.params.torsion,
        "contacts.params");
  check(sa.com == sb.com, "contacts.com");
  check(sa.torque_scale == sb.torque_scale, "contacts.torque_scale");
  check(sa.r_max == sb.r_max, "contacts.r_max");
  check(sa.contacts.size() == sb.contacts.size(), "contacts.size");
  for (size_t k = 0; out.empty() && k < sa.contacts.size(); ++k) {
    const grasp::Contact &x = sa.contacts[k], &y = sb.contacts[k];
    check(x.p == y.p, "contact p");
    check(x.n == y.n, "contact n");
    check(x.t.has_value() == y.t.has_value() && (!x.t || *x.t == *y.t), "contact t");
    check(x.mu == y.mu, "contact mu");
  }
  check(a.parts == b.parts, "parts");
  check(a.normal_forces == b.normal_forces, "normal_forces");
  const grasp::WrenchSpace &ga = a.gws, &gb = b.gws;
  check(ga.normals.rows() == gb.normals.rows() && ga.normals == gb.normals, "gws.normals");
  check(ga.offsets.size() == gb.offsets.size() && ga.offsets == gb.offsets, "gws.offsets");
  check(ga.torque_scale == gb.torque_scale, "gws.torque_scale");
  check(ga.norm == gb.norm, "gws.norm");
  check(ga.force_closure == gb.force_closure, "gws.force_closure");
  check(ga.epsilon == gb.epsilon, "gws.epsilon");
  check(ga.volume == gb.volume, "gws.volume");
  check(ga.rank == gb.rank, "gws.rank");
  check(ga.n_primitives == gb.n_primitives, "gws.n_primitives");
  check(ga.status.ok == gb.status.ok && ga.status.reason == gb.status.reason, "gws.status");
  check(ga.reason == gb.reason, "gws.reason");
  return out;
}

inline std::string FirstSetDifference(const std::vector<grasp::GraspRecord>& a,
                                      const std::vector<grasp::GraspRecord>& b) {
  if (a.size() != b.size())
    return "set sizes " + std::to_string(a.size()) + " and " + std::to_string(b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    const std::string d = FirstDifference(a[i], b[i]);
    if (!d.empty()) return "grasp " + std::to_string(i) + " " + d;
  }
  return "";
}

}  // namespace wg::testing
