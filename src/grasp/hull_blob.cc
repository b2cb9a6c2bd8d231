#include "grasp/hull_blob.h"

#include <zlib.h>

#include <cmath>
#include <cstring>
#include <new>

namespace wg::grasp {
namespace {

constexpr unsigned char kFacets = 1;
constexpr unsigned char kPlanes = 2;
constexpr size_t kPlaneBytes = 7 * sizeof(double);

bool HasByteFacets(const WrenchSpace& gws) {
  if (gws.n_planes() == 0 || static_cast<int>(gws.facets.size()) != gws.n_planes()) return false;
  for (const FacetVertices& f : gws.facets)
    for (int id : f)
      if (id < 0 || id > 255) return false;
  return true;
}

}  // namespace

std::string EncodeHullBlob(const WrenchSpace& gws) {
  std::string raw;
  if (HasByteFacets(gws)) {
    raw.reserve(1 + 6 * gws.facets.size());
    raw.push_back(static_cast<char>(kFacets));
    for (const FacetVertices& f : gws.facets)
      for (int id : f) raw.push_back(static_cast<char>(static_cast<unsigned char>(id)));
  } else {
    raw.push_back(static_cast<char>(kPlanes));
    raw.resize(1 + size_t(gws.n_planes()) * kPlaneBytes);
    char* out = raw.data() + 1;
    for (int i = 0; i < gws.n_planes(); ++i) {
      double row[7];
      for (int k = 0; k < 6; ++k) row[k] = gws.normals(i, k);
      row[6] = gws.offsets(i);
      std::memcpy(out + i * kPlaneBytes, row, kPlaneBytes);
    }
  }
  uLongf size = compressBound(raw.size());
  std::string blob(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(blob.data()), &size,
                reinterpret_cast<const Bytef*>(raw.data()), raw.size(), 9) != Z_OK)
    throw std::bad_alloc();  // zlib fails only for want of memory here
  blob.resize(size);
  return blob;
}

std::string DecodeHullBlob(const std::string& blob, int64_t n_planes, const ContactSet& contacts,
                           WrenchSpace& gws) {
  if (n_planes < 0 || n_planes > kMaxStoredPlanes) return "n_planes out of range";
  // the larger of the two layouts, plus one byte to tell a longer stream
  std::string raw(1 + size_t(n_planes) * kPlaneBytes + 1, '\0');
  uLongf size = raw.size();
  const int rc = uncompress(reinterpret_cast<Bytef*>(raw.data()), &size,
                            reinterpret_cast<const Bytef*>(blob.data()), blob.size());
  if (rc != Z_OK)
    return std::string("not a zlib stream of a hull (") +
           (rc == Z_BUF_ERROR ? "truncated, or longer than n_planes allows" : zError(rc)) + ")";
  raw.resize(size);
  const size_t P = size_t(n_planes);
  const unsigned char kind = raw.empty() ? 0 : static_cast<unsigned char>(raw[0]);
  if (kind == kFacets) {
    if (raw.size() != 1 + 6 * P)
      return std::to_string(raw.size() - 1) + " bytes of facets, but n_planes is " +
             std::to_string(P) + " (6 bytes each)";
    gws.facets.resize(P);
    for (size_t i = 0; i < P; ++i)
      for (int k = 0; k < 6; ++k) gws.facets[i][k] = static_cast<unsigned char>(raw[1 + 6 * i + k]);
    const std::string why = PlanesFromFacets(contacts, gws);
    return why.empty() ? "" : "the facets do not rebuild: " + why;
  }
  if (kind != kPlanes) return "unknown hull kind " + std::to_string(kind);
  if (raw.size() != 1 + P * kPlaneBytes)
    return std::to_string(raw.size() - 1) + " bytes of planes, but n_planes is " +
           std::to_string(P) + " (56 bytes each)";
  gws.facets.clear();
  gws.normals.resize(P, 6);
  gws.offsets.resize(P);
  for (size_t i = 0; i < P; ++i) {
    double row[7];
    std::memcpy(row, raw.data() + 1 + i * kPlaneBytes, kPlaneBytes);
    for (double x : row)
      if (!std::isfinite(x)) return "plane " + std::to_string(i) + ": not a finite number";
    for (int k = 0; k < 6; ++k) gws.normals(i, k) = row[k];
    gws.offsets(i) = row[6];
  }
  return "";
}

}  // namespace wg::grasp
