// The rotations that carry a cuboid onto itself, and what they do to the generator's candidates
// and grasps.
//
// The grasp generator's hand-only physics has no preferred direction: no gravity, the object
// fixed at the origin of its own frame, the hand pulled by a weld to its mocap target. A rotation
// R of the whole world that carries the cuboid onto itself therefore carries one simulated closing
// onto another: the candidate whose start pose is R times this one's closes the same way, rotated.
// The rotations are the proper signed permutations of the axes that map the edge lengths onto
// themselves: the four of the dihedral group D2 for any cuboid, eight when two edges are equal,
// 24 for a cube. A signed permutation moves numbers without arithmetic, so a rotated pose is
// exact; only the order of MuJoCo's sums changes, which is why a simulated image agrees with the
// rotated grasp to rounding amplified by the contact dynamics rather than bit for bit (bounded in
// tests/sim/grasp_symmetry_test.cc, measured in src/sim/README.md).
//
// Mirror images are not used: the BarrettHand model's inertias (from the URDF) are not mirror
// symmetric (its palm's and knuckles' centres of mass sit off the F1/F2 mirror plane), so a
// reflected closing is not a closing of this hand.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/pose.h"
#include "grasp/grasp.h"

namespace wg::grasp {

// The proper rotations of an axis-aligned cuboid with these full edge lengths, centred at the
// origin, onto itself; the identity first. Edges are equal only when their doubles are.
std::vector<Eigen::Matrix3d> CuboidRotations(const Eigen::Vector3d& size);

// Where a candidate's closing comes from.
struct CandidateSource {
  int representative = 0;  // the lowest candidate index of its orbit: the one simulated
  // X_OE(image) = R_image_rep * X_OE(representative); the identity for a representative (and
  // for a duplicate of it: same preshape, standoff and pose)
  Eigen::Matrix3d R_image_rep = Eigen::Matrix3d::Identity();
  bool image = false;  // not the representative: its result is rotated from the representative's
};

// The start pose of a candidate at approach gap 0 (sim::CandidatePose): a rotation maps one
// candidate onto another when it maps this pose onto the other's, and the gap moves both along
// their approach axes, which the rotation maps onto each other.
using CandidatePoseFn = std::function<core::Pose(const GraspCandidate&)>;

// Per candidate (by position in `candidates`): the orbit's representative and the rotation from it.
// Candidates map only onto candidates of the same preshape and standoff whose pose matches to
// within 1e-9 (m and rotation-matrix entries); a rotation that carries a candidate outside the
// list (a roll not enumerated, a grid point missing) is not used for it.
std::vector<CandidateSource> FindCandidateSources(const std::vector<GraspCandidate>& candidates,
                                                  const Eigen::Vector3d& size,
                                                  const CandidatePoseFn& pose_at_zero_gap);

// The grasp of `image` as the rotation R_image_rep carries the representative's grasp: hand pose,
// contact points, normals and cone tangents rotated; joint values, forces and parts unchanged;
// the wrench space's planes rotated (a rotation about the com maps [f; tau] to [R f; R tau]), its
// offsets, facets and measures unchanged, then each plane moved (by at most 1e-9) to the plane its
// facet rebuilds from the rotated contacts, as the database stores it. The representative's
// planes must be loaded.
GraspRecord RotateGrasp(const GraspRecord& representative, const Eigen::Matrix3d& R_image_rep,
                        const GraspCandidate& image);

}  // namespace wg::grasp
