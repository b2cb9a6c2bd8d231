// The grasps.hull column of the grasp database (schema 2): a GWS's planes in a few kB.
//
// Why facets and not planes: the L1 hull of a generated grasp has ~650 planes (up to ~1800), 7
// doubles each, 36 kB on average; float32 with deflate still takes 15 kB, and rebuilding the hull
// from the contacts with qhull on load takes ~5 ms per grasp (5.5 s for the shipped box's 1064
// grasps). Each plane of the unmerged hull is a simplex of six of the hull's input points (the
// origin and the scaled primitive wrenches, grasp::L1HullPoints, at most a few dozen), so the
// plane is stored as six one-byte point indices and rebuilt on load by one 6 x 7 elimination
// (grasp::PlanesFromFacets), ~0.1 us per plane, equal to qhull's plane to round-off.
//
// Layout: a zlib stream of one kind byte and its payload:
//   kind 1 (facets): n_planes x 6 point indices (uint8), in plane order;
//   kind 2 (planes): n_planes x (n_1..n_6, d) little-endian doubles, for the hulls that have no
//                    facet list (flat wrench sets, a hull qhull had to merge, a failed hull, a
//                    point index above 255).
#pragma once

#include <cstdint>
#include <string>

#include "grasp/contact_model.h"
#include "grasp/wrench_space.h"

namespace wg::grasp {

constexpr int64_t kMaxStoredPlanes = 1 << 20;  // a bound for decoding, far above any hull

std::string EncodeHullBlob(const WrenchSpace& gws);

// Fills gws.normals and gws.offsets (and gws.facets for kind 1) from `blob`, which must hold
// exactly n_planes planes; `contacts` are the grasp's (kind 1 rebuilds the planes from them, with
// gws.torque_scale already set). Returns an empty string, or why the blob is corrupt.
std::string DecodeHullBlob(const std::string& blob, int64_t n_planes, const ContactSet& contacts,
                           WrenchSpace& gws);

}  // namespace wg::grasp
