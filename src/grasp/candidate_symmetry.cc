#include "grasp/candidate_symmetry.h"

#include <Eigen/LU>
#include <array>
#include <cassert>
#include <cmath>
#include <map>
#include <tuple>

#include "grasp/wrench_space.h"

namespace wg::grasp {
namespace {

constexpr double kPoseTolerance = 1e-9;
// how far a rotated plane may move to the plane its facet rebuilds (see RotateGrasp); qhull's own
// planes through such facets are no more exact (grasp_generator_test.cc measured 9e-8)
constexpr double kRotatedPlaneTolerance = 1e-9;

// The candidates that can be images of one another share these; the translation is rounded to
// 1e-6 m so that poses equal to within kPoseTolerance fall into one bucket (or, at a rounding
// boundary, into neighbours, which LookUp also searches).
using BucketKey = std::tuple<int, int64_t, int64_t, int64_t, int64_t>;
BucketKey KeyOf(int preshape, double standoff, const Eigen::Vector3d& p, const Eigen::Vector3i& d) {
  auto cell = [](double x, int shift) { return static_cast<int64_t>(std::floor(x * 1e6)) + shift; };
  return {preshape, static_cast<int64_t>(std::llround(standoff * 1e9)), cell(p.x(), d.x()),
          cell(p.y(), d.y()), cell(p.z(), d.z())};
}

bool SamePose(const core::Pose& a, const core::Pose& b) {
  return (a.translation() - b.translation()).cwiseAbs().maxCoeff() <= kPoseTolerance &&
         (a.linear() - b.linear()).cwiseAbs().maxCoeff() <= kPoseTolerance;
}

class PoseIndex {
 public:
  PoseIndex(const std::vector<GraspCandidate>& candidates, const std::vector<core::Pose>& poses)
      : candidates_(candidates), poses_(poses) {
    for (size_t i = 0; i < candidates.size(); ++i)
      buckets_[KeyOf(candidates[i].preshape, candidates[i].standoff, poses[i].translation(),
                     Eigen::Vector3i::Zero())]
          .push_back(static_cast<int>(i));
  }
  // The positions of the candidates with this preshape, standoff and pose.
  std::vector<int> LookUp(int preshape, double standoff, const core::Pose& X) const {
    std::vector<int> found;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = buckets_.find(
              KeyOf(preshape, standoff, X.translation(), Eigen::Vector3i(dx, dy, dz)));
          if (it == buckets_.end()) continue;
          for (int i : it->second)
            if (candidates_[i].standoff == standoff && SamePose(poses_[i], X)) found.push_back(i);
        }
    return found;
  }

 private:
  const std::vector<GraspCandidate>& candidates_;
  const std::vector<core::Pose>& poses_;
  std::map<BucketKey, std::vector<int>> buckets_;
};

}  // namespace

std::vector<Eigen::Matrix3d> CuboidRotations(const Eigen::Vector3d& size) {
  std::vector<Eigen::Matrix3d> out;
  std::array<int, 3> perm{0, 1, 2};
  do {
    for (int signs = 0; signs < 8; ++signs) {
      // column j of R is +-e_perm[j]: R maps axis j onto axis perm[j]
      Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
      for (int j = 0; j < 3; ++j) R(perm[j], j) = (signs >> j) & 1 ? -1.0 : 1.0;
      if (R.determinant() < 0) continue;
      bool maps_edges = true;
      for (int j = 0; j < 3; ++j) maps_edges = maps_edges && size(perm[j]) == size(j);
      if (maps_edges) out.push_back(R);
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  // next_permutation starts at the identity permutation and signs 0 is all +1: the identity first
  assert(!out.empty() && out.front().isIdentity(0));
  return out;
}

std::vector<CandidateSource> FindCandidateSources(const std::vector<GraspCandidate>& candidates,
                                                  const Eigen::Vector3d& size,
                                                  const CandidatePoseFn& pose_at_zero_gap) {
  std::vector<core::Pose> poses;
  poses.reserve(candidates.size());
  for (const GraspCandidate& c : candidates) poses.push_back(pose_at_zero_gap(c));
  const PoseIndex index(candidates, poses);
  const std::vector<Eigen::Matrix3d> rotations = CuboidRotations(size);
  std::vector<CandidateSource> sources(candidates.size());
  std::vector<bool> assigned(candidates.size(), false);
  // in index order, the first candidate of an orbit met is its lowest: it is the representative,
  // and every other member is the image of it under some rotation of the group
  for (size_t i = 0; i < candidates.size(); ++i) {
    if (assigned[i]) continue;
    assigned[i] = true;
    sources[i].representative = static_cast<int>(i);
    for (const Eigen::Matrix3d& R : rotations) {
      // none found when the rotation carries it outside the list; the identity finds it itself
      for (int j :
           index.LookUp(candidates[i].preshape, candidates[i].standoff, core::Pose(R) * poses[i])) {
        if (assigned[j]) continue;
        assigned[j] = true;
        sources[j].representative = static_cast<int>(i);
        sources[j].R_image_rep = R;
        sources[j].image = true;
      }
    }
  }
  return sources;
}

GraspRecord RotateGrasp(const GraspRecord& representative, const Eigen::Matrix3d& R_image_rep,
                        const GraspCandidate& image) {
  assert(!representative.gws.planes_deferred());
  const Eigen::Matrix3d& R = R_image_rep;
  GraspRecord g = representative;
  g.id = 0;
  g.candidate = image;
  g.X_OE = core::Pose(R) * representative.X_OE;
  g.contacts.com = R * representative.contacts.com;
  for (Contact& c : g.contacts.contacts) {
    const std::optional<Eigen::Vector3d> t = ContactTangent(c);
    c.p = R * c.p;
    c.n = R * c.n;
    // the tangent the representative's cone was built with, rotated: the cone edges rotate with it
    if (t) c.t = R * *t;
  }
  // a plane a . w <= d of [f; lambda tau] is R a . w' <= d for w' = [R f; lambda R tau]: each
  // row's halves times R^T
  g.gws.normals.leftCols<3>() = representative.gws.normals.leftCols<3>() * R.transpose();
  g.gws.normals.rightCols<3>() = representative.gws.normals.rightCols<3>() * R.transpose();
  // The facet elimination that rebuilds a stored plane is not rotation-exact: it pivots on the
  // largest entry, and a signed permutation reorders them. Planes of nearly dependent facets
  // rebuilt from the rotated points then miss the rotated plane by more than the database's
  // kFacetPlaneTolerance and would be stored as doubles (16 kB more of the paper's box's 4.0 MB
  // set, measured). Taking the rebuilt plane where it is this close keeps them facets.
  SnapPlanesToFacets(FacetPlanes(g.contacts), kRotatedPlaneTolerance, g.gws);
  return g;
}

}  // namespace wg::grasp
