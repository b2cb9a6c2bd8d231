// The preload-bounded wrench quality: a predictor of a grasp's physical breakaway multiplier that
// models the BarrettHand better than WQ x squeeze. The L1 GWS lets the total normal force of the
// hand go to whichever contact needs it; a worm-driven finger at stall cannot shift its force to
// another finger, and its current limit caps what it pushes with. Here each contact i may push
// with any force of its friction cone whose normal part is at most F_i, the normal force the
// generator measured at that contact at stall (its preload), and contacts are soft fingers
// (torsional friction, ContactModel::kSoftFinger), since a pad pressed on a face resists a twist
// about its normal, which point contacts ignore.
//   k(w) = max k  s.t.  sum_i sum_e a_ie P_ie = -k w,  sum_e a_ie <= F_i,  a >= 0
// with P_ie the unit-normal primitives of contact i (contact_model.h). k(w) is a multiplier of
// the external wrench w, directly comparable to a measured k*. Solved as one LP (GLPK).
#pragma once

#include <vector>

#include "core/wrench.h"
#include "grasp/contact_model.h"

namespace wg::grasp {

// A grasp that resists more than this multiple counts as this (the LP is then unbounded or ill
// scaled, e.g. w = 0).
inline constexpr double kPreloadQualityCap = 1e3;

// `contacts` with their stored parameters except the model, which is kSoftFinger; `preload` has
// one normal force [N] per contact. 0 for no contacts, invalid contacts or a GLPK failure.
double PreloadWrenchQuality(const ContactSet& contacts, const std::vector<double>& preload,
                            const core::Wrench& w_ext);

// The same LP with the normal forces bounded per group of contacts instead: contact i belongs to
// group[i], and the normal forces of a group sum to at most bound[group]. A group per finger
// models fingers that each stall at their own motor's limit (preload_quality's per-contact
// bound is the special case of one contact per group).
double GroupBoundedWrenchQuality(const ContactSet& contacts, const std::vector<int>& group,
                                 const std::vector<double>& bound, const core::Wrench& w_ext);

// The minimum over the columns of W (+ the cap for an empty W).
double PreloadMinQuality(const ContactSet& contacts, const std::vector<double>& preload,
                         const WrenchMatrix& W);
double GroupBoundedMinQuality(const ContactSet& contacts, const std::vector<int>& group,
                              const std::vector<double>& bound, const WrenchMatrix& W);

}  // namespace wg::grasp
