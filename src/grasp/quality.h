// Task-oriented grasp quality: how far a grasp can resist external wrenches.
//
// WQ(w_ext) = max{a >= 0 : -a w_ext in GWS}: the grasp must apply -w_ext to hold the object, so a
// one-sided contact pushing along +z resists w_ext = -z (a push into it) and not +z. WQ is
// defined for every grasp, force closure or not. With the L1 GWS, WQ times the hand's total
// available normal force [N] is the predicted breakaway multiplier of w_ext.
//
// Ray shooting over the planes: a = min over planes with n.(-s) > 0 of d / n.(-s), where
// s = [f; lambda tau] is w_ext in the GWS's scaled coordinates, so WQ does not depend on lambda.
// A plane through the origin (d = 0) counts only when n.(-s) > 1e-9 |s| (directions within
// ~1e-9 rad of a face through the origin count as lying in it).
// Infinity: WQ is +infinity (std::numeric_limits<double>::infinity()) only when no plane is
// ahead of the ray, which for a bounded GWS means w_ext = 0. JSON writers report it as null.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/wrench.h"
#include "grasp/wrench_space.h"

namespace wg::grasp {

// WQ of one wrench (physical units, [f; tau] about the com, in the GWS's frame).
// Precondition: w_ext is finite; a non-finite w_ext gives 0.
double WrenchQuality(const WrenchSpace& gws, const core::Wrench& w_ext);

// M = min over the columns of W of WQ; +infinity for an empty W.
double MinQuality(const WrenchSpace& gws, const WrenchMatrix& W);

// Evaluates a wrench set against many grasps as one matrix product: the planes of all grasps
// are stacked into A (torque columns pre-multiplied by each grasp's lambda, rows pre-divided by
// their offset d > 0), so B = A (-W) and WQ = 1 / max over the grasp's rows of B (planes through
// the origin are kept apart and give 0 when the ray leaves through them). The product is fused
// with the column-wise max (B is never stored) and vectorised for AVX2 when the CPU has it.
// Results equal WrenchQuality up to round-off (1e-12 relative).
class GwsBatch {
 public:
  GwsBatch() = default;
  explicit GwsBatch(const std::vector<WrenchSpace>& grasps);
  // The grasps in this order, without copying their planes twice: room for all of them is made
  // first (a grasp set of 1064 grasps has 690,000 planes; growing by doubling moved and
  // page-faulted about 100 MB).
  explicit GwsBatch(const std::vector<const WrenchSpace*>& grasps);

  // Appends one grasp; its index is the number of grasps added before it.
  void Add(const WrenchSpace& gws);
  int size() const { return static_cast<int>(grasps_.size()); }

  // WQ for every grasp (rows) and wrench (columns of W).
  Eigen::MatrixXd Evaluate(const WrenchMatrix& W) const;
  // M for every grasp.
  Eigen::VectorXd MinQuality(const WrenchMatrix& W) const;

 private:
  struct Range {
    int pos_begin = 0, pos_count = 0;    // rows with d > 0, scaled by 1 / d
    int zero_begin = 0, zero_count = 0;  // rows through the origin
    double torque_scale = 1;
  };
  void Append(Eigen::MatrixXd& m, int& rows, const Eigen::Matrix<double, 1, 6>& row);
  // Makes room for this many planes in all, so that adding them copies nothing.
  void Reserve(int planes);

  std::vector<Range> grasps_;
  Eigen::MatrixXd pos_;   // rows: n^T S / d, storage grows geometrically (pos_rows_ used)
  Eigen::MatrixXd zero_;  // rows: n^T S
  int pos_rows_ = 0;
  int zero_rows_ = 0;
};

}  // namespace wg::grasp
