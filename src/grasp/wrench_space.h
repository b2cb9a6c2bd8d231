// Grasp Wrench Space (GWS): the set of wrenches the contacts can apply to the object.
//
// Sign convention (docs/architecture.md): the GWS holds the wrenches the grasp APPLIES. To hold the
// object against an external wrench w_ext the grasp must apply -w_ext (see quality.h).
//
// The hull is computed in scaled coordinates s(w) = [f; lambda tau] with lambda the torque scale
// (contact_model.h, TorqueScale), so the planes, epsilon and volume below are all in scaled
// coordinates. Quality queries in quality.h take physical wrenches and scale them internally, so
// WQ and M do not depend on lambda.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/status.h"
#include "grasp/contact_model.h"

namespace wg::grasp {

enum class GwsNorm {
  kL1,    // conv({0} and all primitives): sum of normal forces <= 1
  kLInf,  // Minkowski sum over contacts of conv({0} and the contact's primitives):
          // every normal force <= 1. Cost grows as prod(m_i + 1); see GwsOptions::max_linf_points
};

struct GwsOptions {
  GwsNorm norm = GwsNorm::kL1;
  // Scaled wrenches closer than this (per coordinate, grid of this size) are merged before
  // hulling. 1e-6 removes duplicates only; larger values trade exactness for fewer facets.
  double prune_distance = 1e-6;
  // Centrum radius for merging near-coplanar facets (qhull "C-x", scaled units). 0 merges only
  // facets coplanar up to round-off (qhull "C-0").
  double merge_tolerance = 0;
  // kLInf only: an intermediate Minkowski sum with more points than this is refused (status
  // fails). Sums are reduced to hull vertices after each contact, so 3 contacts x 8 edges
  // (<= 729 points) and 4 contacts x 4 edges are practical; 4 x 8 usually is not.
  int max_linf_points = 4000;
  // The 6-D volume costs about a third of the construction; callers that only need planes,
  // force closure and epsilon can skip it (volume is then reported as 0).
  bool compute_volume = true;
};

// The six hull points (columns of the L1 hull's input, see L1HullPoints) spanning one facet.
using FacetVertices = std::array<int, 6>;

// The stored hull of a GWS read without its planes (PlaneLoading::kDeferred in
// grasp_database.h): what LoadDeferredPlanes rebuilds them from.
struct DeferredPlanes {
  std::string blob;      // the grasps.hull column as stored
  int64_t n_planes = 0;  // the grasps.n_planes column
  std::string path;      // the database file, for errors
};

// Planes describe the hull: n_i . s <= d_i for every scaled wrench s inside, |n_i| = 1.
struct WrenchSpace {
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> normals;  // P x 6, outward, unit
  Eigen::VectorXd offsets;                                            // P, d_i >= 0
  double torque_scale = 1;  // lambda used for the scaled coordinates [1/m]
  GwsNorm norm = GwsNorm::kL1;
  // Origin strictly inside the hull of the primitive wrenches (all offsets > tolerance).
  bool force_closure = false;
  // Ferrari-Canny epsilon: the radius of the largest origin-centred ball inside the hull
  // (= min offset) when in force closure, 0 otherwise (the origin is then on the boundary).
  double epsilon = 0;
  double volume = 0;     // 6-D volume of the hull in scaled coordinates, 0 when flat
  int rank = 0;          // dimension of the linear span of the primitives (6 unless flat)
  int n_primitives = 0;  // primitive wrenches hulled, after pruning
  // ok when the hull was built. When it could not be (invalid contact, qhull failure, too many
  // L-inf points), status fails with the reason and the planes describe {0}, so every WQ is 0.
  core::Status status;
  // Why the grasp is not force closure (empty when it is).
  std::string reason;
  // L1 and full rank only (else empty): per plane, six of its facet's vertices (all of them for
  // the simplices of the unmerged hull, the six that pin the plane down best for a merged facet).
  // Six small integers instead of seven doubles, from which FacetPlanes rebuilds the plane
  // without a hull: the grasp database stores these (grasp/hull_blob.h).
  std::vector<FacetVertices> facets;
  // Set while the planes (and facets) are not loaded: the grasp was read with
  // PlaneLoading::kDeferred (grasp_database.h) and LoadDeferredPlanes has not run. A quality
  // query then aborts, since without planes every WQ would read as +infinity.
  std::optional<DeferredPlanes> deferred;
  bool planes_deferred() const { return deferred.has_value(); }

  int n_planes() const { return static_cast<int>(offsets.size()); }
};

// Builds the GWS of a contact set. Never throws for geometric reasons: flat or degenerate input
// (one contact, collinear contacts, no contacts) gives a valid lower-dimensional hull that is not
// force closure; invalid contacts (NaN, non-unit normal) give a failed status. qhull errors are
// caught and reported in status.
WrenchSpace BuildWrenchSpace(const ContactSet& set, const GwsOptions& options = {});

// The planes through facets of the L1 GWS of a contact set: its hull points (the origin, column
// 0, and every primitive wrench in scaled coordinates, pruned as `options` says: the points
// BuildWrenchSpace hulls) and the plane through any six of them.
class FacetPlanes {
 public:
  explicit FacetPlanes(const ContactSet& set, const GwsOptions& options = {});
  // Empty, or why the set has no hull points (an invalid contact or centre of mass).
  const std::string& error() const { return error_; }
  int n_points() const { return static_cast<int>(points_.cols()); }
  // The hull's points, one per column (scaled coordinates; column 0 is the origin).
  const WrenchMatrix& points() const { return points_; }
  double torque_scale() const { return torque_scale_; }
  // For each i < count, the plane n[i].s <= d[i] through the six points f[i]: unit n, oriented so
  // that the points' centroid is inside, d snapped to 0 as BuildWrenchSpace snaps it. Found as the
  // null vector of the 6 x 7 system [p_k^T, -1] [n; d] = 0, so equal to qhull's plane through the
  // same points to round-off when the six are well apart. ok[i] is false when an index is out of
  // range or the points span no hyperplane. Solved four at a time (how a grasp set loads fast),
  // each plane bit for bit as it comes out alone.
  void Planes(const FacetVertices* f, int count, Eigen::Matrix<double, 6, 1>* n, double* d,
              bool* ok) const;

 private:
  std::string error_;
  double torque_scale_ = 1;
  WrenchMatrix points_;
  Eigen::Matrix<double, 6, 1> centroid_;
  double scale_ = 0;
};

// Per plane of gws: whether the plane through its facet (FacetPlanes::Planes, in one batch) is
// within `tolerance` of it (each normal component and the offset, and both offsets 0 or neither),
// and that plane.
struct FacetRebuild {
  std::vector<bool> within;
  std::vector<Eigen::Matrix<double, 6, 1>> n;
  std::vector<double> d;
};
FacetRebuild RebuildFromFacets(const FacetPlanes& planes, const WrenchSpace& gws, double tolerance);

// Replaces each plane of gws that is within `tolerance` of the plane through its facet by that
// plane, which the database then stores as the facet (grasp/hull_blob.h). For planes that did not
// come from qhull on these points as they are: a rotated grasp's (grasp/candidate_symmetry.h).
void SnapPlanesToFacets(const FacetPlanes& planes, double tolerance, WrenchSpace& gws);

// Lower level: the GWS of primitive wrenches given per contact (physical units, columns
// [f; tau]) with an explicit torque scale > 0.
WrenchSpace BuildWrenchSpaceFromPrimitives(const std::vector<WrenchMatrix>& per_contact,
                                           double torque_scale, const GwsOptions& options = {});

}  // namespace wg::grasp
