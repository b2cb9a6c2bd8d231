// The grasps.hull column of the grasp database (schema 2): a GWS's planes in a few kB.
//
// Why facets and not planes: the L1 hull of a generated grasp has ~650 planes (up to ~1800), 7
// doubles each, 36 kB on average; float32 with deflate still takes 15 kB, and rebuilding the hull
// from the contacts with qhull on load takes ~5 ms per grasp (5.5 s for the shipped box's 1064
// grasps). Each plane of the unmerged hull is a simplex of six of the hull's input points (the
// origin and the scaled primitive wrenches, at most a few dozen), so a plane is stored as six
// one-byte point indices and rebuilt on load by one 6 x 7 elimination (grasp::FacetPlanes),
// without qhull. A facet whose six points are nearly dependent (a sliver of a coplanar region)
// does not pin its plane down; qhull's plane is then stored as it is. The writer rebuilds every
// plane as the reader will and keeps the facet only when the two agree within
// kFacetPlaneTolerance, so a loaded plane differs from the generated one by at most that.
//
// Layout: a zlib stream of one kind byte and its payload:
//   kind 1 (facets): per plane, six point indices (uint8, < 255), or the byte 255 and the plane
//                    as 7 little-endian doubles (n_1..n_6, d);
//   kind 2 (planes): per plane, 7 little-endian doubles, for the hulls that have no facet list
//                    (flat wrench sets, a hull qhull had to merge, a failed hull).
#pragma once

#include <cstdint>
#include <string>

#include "grasp/contact_model.h"
#include "grasp/wrench_space.h"

namespace wg::grasp {

constexpr int64_t kMaxStoredPlanes = 1 << 20;  // a bound for decoding, far above any hull
// largest difference of a rebuilt plane's normal components and offset from qhull's
constexpr double kFacetPlaneTolerance = 1e-12;

// `contacts` are those the GWS was built from (BuildWrenchSpace with default options).
std::string EncodeHullBlob(const ContactSet& contacts, const WrenchSpace& gws);

// The GWS as the database gives it back after storing it with these contacts: each plane stored
// as a facet rebuilt from it (within kFacetPlaneTolerance), the others as they are. What is
// computed from a grasp that was just generated must start from this to come out bit for bit
// as when it starts from the grasp loaded in a resumed run.
WrenchSpace AsStored(const ContactSet& contacts, const WrenchSpace& gws);

// Fills gws.normals and gws.offsets from `blob`, which must hold exactly n_planes planes, with the
// grasp's `contacts` for the facets. Returns an empty string, or why the blob is corrupt.
std::string DecodeHullBlob(const std::string& blob, int64_t n_planes, const ContactSet& contacts,
                           WrenchSpace& gws);

}  // namespace wg::grasp
