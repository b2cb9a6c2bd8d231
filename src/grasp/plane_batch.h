// Internal to grasp: the plane through six points off the origin, four such systems at a time.
// Loading a grasp set rebuilds every GWS plane from its facet's six vertices (hull_blob.h); that
// solve was 60 % of a load, one system at a time.
#pragma once

#include <Eigen/Core>

#include "grasp/wrench_space.h"

namespace wg::grasp::internal {

// For each k < count, x[k] solving V x = 1, V's rows the six columns ids[k] of `points` (6 x N,
// column-major), by Gaussian elimination with partial pivoting; ok[k] is false when a pivot is
// not above 1e-9 (the plane passes near the origin or the points are dependent), and x[k] is
// then meaningless. The indices must be in range. Every system's x is the same bit for bit
// whatever its place in the batch and whichever instruction set runs: each lane does the scalar
// elimination's operations in its order, and no multiply-add is fused.
void SolveOffOriginPlanes(const WrenchMatrix& points, const FacetVertices* ids, int count,
                          Eigen::Matrix<double, 6, 1>* x, bool* ok);

}  // namespace wg::grasp::internal
