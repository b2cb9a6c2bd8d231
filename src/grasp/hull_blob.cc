#include "grasp/hull_blob.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <new>
#include <stdexcept>
#include <vector>

namespace wg::grasp {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

constexpr unsigned char kFacets = 1;
constexpr unsigned char kPlanes = 2;
constexpr unsigned char kPlaneFollows = 255;  // in place of a facet's first index
constexpr size_t kPlaneBytes = 7 * sizeof(double);

void AppendPlane(const WrenchSpace& gws, int i, std::string& raw) {
  double row[7];
  for (int k = 0; k < 6; ++k) row[k] = gws.normals(i, k);
  row[6] = gws.offsets(i);
  raw.append(reinterpret_cast<const char*>(row), kPlaneBytes);
}

// Reads one plane of doubles at raw[pos]; false when a number is not finite.
bool ReadPlane(const std::string& raw, size_t pos, WrenchSpace& gws, int i) {
  double row[7];
  std::memcpy(row, raw.data() + pos, kPlaneBytes);
  for (double x : row)
    if (!std::isfinite(x)) return false;
  for (int k = 0; k < 6; ++k) gws.normals(i, k) = row[k];
  gws.offsets(i) = row[6];
  return true;
}

// Per plane of gws, whether the reader will rebuild it from its facet within
// kFacetPlaneTolerance (all of them solved in one batch, as the reader solves them).
std::vector<bool> FacetsRebuild(const FacetPlanes& planes, const WrenchSpace& gws) {
  std::vector<bool> rebuilds = RebuildFromFacets(planes, gws, kFacetPlaneTolerance).within;
  for (size_t i = 0; i < rebuilds.size(); ++i)
    rebuilds[i] = rebuilds[i] && std::all_of(gws.facets[i].begin(), gws.facets[i].end(),
                                             [](int id) { return id < kPlaneFollows; });
  return rebuilds;
}

std::string Deflate(const std::string& raw) {
  uLongf size = compressBound(raw.size());
  std::string blob(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(blob.data()), &size,
                reinterpret_cast<const Bytef*>(raw.data()), raw.size(), 9) != Z_OK)
    throw std::bad_alloc();  // zlib fails only for want of memory here
  blob.resize(size);
  return blob;
}

// Inflates `blob` into `raw`: first into room for the usual layout (facets only), then, while
// the stream goes on, into twice the room, up to the longest layout n_planes allows (every plane
// as doubles after a marker) plus a byte, so a longer stream shows. Sizing for the longest layout
// up front costs a zero-filled buffer ten times the data, a fifth of a load; a third of the
// shipped box's grasps store a few planes as doubles and need only the first doubling.
std::string Inflate(const std::string& blob, size_t P, std::string& raw) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) throw std::bad_alloc();
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(blob.data()));
  z.avail_in = static_cast<uInt>(blob.size());
  int rc = Z_OK;
  size_t done = 0;
  const size_t longest = 1 + P * (1 + kPlaneBytes) + 1;
  for (size_t room = std::min(1 + 6 * P, longest);; room = std::min(2 * room, longest)) {
    raw.resize(room);
    z.next_out = reinterpret_cast<Bytef*>(raw.data() + done);
    z.avail_out = static_cast<uInt>(room - done);
    rc = inflate(&z, Z_FINISH);
    done = room - z.avail_out;
    // finished, failed, out of input, or no room left to grow into
    if (rc != Z_BUF_ERROR || z.avail_in == 0 || room == longest) break;
  }
  inflateEnd(&z);
  raw.resize(done);
  if (rc == Z_STREAM_END) return "";
  if (rc == Z_BUF_ERROR) return z.avail_in ? "longer than n_planes allows" : "truncated";
  return z.msg ? z.msg : zError(rc);
}

std::string DecodeFacets(const std::string& raw, size_t P, const ContactSet& contacts,
                         WrenchSpace& gws) {
  const FacetPlanes planes(contacts);
  if (!planes.error().empty()) return "facets of invalid contacts: " + planes.error();
  if (!(std::abs(planes.torque_scale() - gws.torque_scale) <= 1e-12 * planes.torque_scale()))
    return "torque_scale " + std::to_string(gws.torque_scale) + " is not the contacts' " +
           std::to_string(planes.torque_scale());
  gws.facets.assign(P, FacetVertices{});
  size_t pos = 1;
  // the error's prefix, made only on an error (a string per plane was a tenth of a load)
  const auto at = [](size_t i) { return "plane " + std::to_string(i) + ": "; };
  // first every facet and every plane stored as doubles, then the facets' planes in one batch
  std::vector<int> rebuilt;
  rebuilt.reserve(P);
  for (size_t i = 0; i < P; ++i) {
    if (pos < raw.size() && static_cast<unsigned char>(raw[pos]) == kPlaneFollows) {
      if (raw.size() < pos + 1 + kPlaneBytes) return at(i) + "truncated";
      if (!ReadPlane(raw, pos + 1, gws, static_cast<int>(i))) return at(i) + "not a finite number";
      pos += 1 + kPlaneBytes;
      continue;
    }
    if (raw.size() < pos + 6) return at(i) + "truncated";
    FacetVertices& f = gws.facets[i];
    for (int k = 0; k < 6; ++k) f[k] = static_cast<unsigned char>(raw[pos + k]);
    pos += 6;
    rebuilt.push_back(static_cast<int>(i));
  }
  if (pos != raw.size())
    return std::to_string(raw.size() - pos) + " bytes after the n_planes = " + std::to_string(P) +
           " planes";
  const size_t R = rebuilt.size();
  std::vector<FacetVertices> facets(R);
  for (size_t k = 0; k < R; ++k) facets[k] = gws.facets[rebuilt[k]];
  std::vector<Vector6> n(R);
  std::vector<double> d(R);
  std::unique_ptr<bool[]> ok(new bool[R]);
  planes.Planes(facets.data(), static_cast<int>(R), n.data(), d.data(), ok.get());
  for (size_t k = 0; k < R; ++k) {
    if (!ok[k])
      return at(rebuilt[k]) + "its facet's points (of " + std::to_string(planes.n_points()) +
             ") span no hyperplane";
    gws.normals.row(rebuilt[k]) = n[k].transpose();
    gws.offsets(rebuilt[k]) = d[k];
  }
  return "";
}

}  // namespace

std::string EncodeHullBlob(const ContactSet& contacts, const WrenchSpace& gws) {
  const int P = gws.n_planes();
  std::string raw;
  if (P > 0 && static_cast<int>(gws.facets.size()) == P) {
    const std::vector<bool> rebuilds = FacetsRebuild(FacetPlanes(contacts), gws);
    raw.push_back(static_cast<char>(kFacets));
    for (int i = 0; i < P; ++i) {
      if (rebuilds[i]) {
        for (int id : gws.facets[i]) raw.push_back(static_cast<char>(id));
      } else {
        raw.push_back(static_cast<char>(kPlaneFollows));
        AppendPlane(gws, i, raw);
      }
    }
  } else {
    raw.push_back(static_cast<char>(kPlanes));
    for (int i = 0; i < P; ++i) AppendPlane(gws, i, raw);
  }
  return Deflate(raw);
}

std::string DecodeHullBlob(const std::string& blob, int64_t n_planes, const ContactSet& contacts,
                           WrenchSpace& gws) {
  if (n_planes < 0 || n_planes > kMaxStoredPlanes) return "n_planes out of range";
  const size_t P = size_t(n_planes);
  std::string raw;
  const std::string why = Inflate(blob, P, raw);
  if (!why.empty()) return "not a zlib stream of a hull (" + why + ")";
  gws.normals.resize(P, 6);
  gws.offsets.resize(P);
  const unsigned char kind = raw.empty() ? 0 : static_cast<unsigned char>(raw[0]);
  if (kind == kFacets) return DecodeFacets(raw, P, contacts, gws);
  if (kind != kPlanes) return "unknown hull kind " + std::to_string(kind);
  gws.facets.clear();
  if (raw.size() != 1 + P * kPlaneBytes)
    return std::to_string(raw.size() - 1) + " bytes of planes, but n_planes is " +
           std::to_string(P) + " (56 bytes each)";
  for (size_t i = 0; i < P; ++i)
    if (!ReadPlane(raw, 1 + i * kPlaneBytes, gws, static_cast<int>(i)))
      return "plane " + std::to_string(i) + ": not a finite number";
  return "";
}

WrenchSpace AsStored(const ContactSet& contacts, const WrenchSpace& gws) {
  WrenchSpace out = gws;
  // through the bytes, so that this is the reader's path and not a copy of it
  const std::string why =
      DecodeHullBlob(EncodeHullBlob(contacts, gws), gws.n_planes(), contacts, out);
  if (!why.empty()) throw std::logic_error("a hull does not decode as it was encoded: " + why);
  return out;
}

}  // namespace wg::grasp
