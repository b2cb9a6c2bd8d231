// An upper bound on a grasp's M from its contacts alone, without the GWS's planes.
//
// Why: M needs every plane of a grasp (~650 for a generated one), and rebuilding them is most of
// loading a grasp set; yet the task-oriented selection only needs the M of the grasps that can
// reach gamma M_best. A bound that is cheap and usually tight rules most grasps out unseen.
//
// The bound is the support function's (the dual of the ray-shooting LP): the L1 GWS is the hull
// H of the points p_k (the origin and the scaled primitive wrenches, FacetPlanes::points), so if
// a r is in H for the ray r = -s(w_ext), then for every direction u with u.r > 0
//   a (u.r) = u.(a r) <= h(u) = max_k u.p_k,   so   WQ(w_ext) <= h(u) / (u.r).
// Every u gives a valid bound; u = r is the first, and a pattern search over u (coordinate steps,
// halved when none improves) tightens it, only as far as a caller's target needs. The minimum over
// u equals WQ (LP duality); the search stops well before it. M = min over the wrenches of WQ, so
// the bound on any one wrench bounds M.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "grasp/contact_model.h"

namespace wg::grasp {

class QualityBound {
 public:
  // `set` as BuildWrenchSpace takes it (default options), W the physical task wrenches [f; tau]
  // about the com. A set whose hull points cannot be made (an invalid contact) has no bound:
  // +infinity, so that a caller evaluates it exactly.
  QualityBound(const ContactSet& set, const WrenchMatrix& W);

  // The bound of u = r over every wrench: M <= value(). +infinity for an empty W.
  double value() const { return value_; }

  // Tightens the bound, wrench by wrench from the weakest, until it is below `target` or the
  // search ends; returns the new value() (never larger than before).
  double TightenBelow(double target);

 private:
  // h(u) / (u.r) for the hull points, +infinity when u.r <= 0
  double Ratio(const Eigen::Matrix<double, 6, 1>& u, const Eigen::Matrix<double, 6, 1>& r) const;
  double Search(const Eigen::Matrix<double, 6, 1>& r, double start, double target) const;

  WrenchMatrix points_;
  std::vector<Eigen::Matrix<double, 6, 1>> rays_;  // r_j = -s(w_j), weakest bound first
  std::vector<double> ray_bound_;                  // the bound of each ray so far
  std::vector<bool> searched_;
  double value_;
};

}  // namespace wg::grasp
