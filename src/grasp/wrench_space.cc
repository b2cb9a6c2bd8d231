#include "grasp/wrench_space.h"

#include <libqhullcpp/Qhull.h>
#include <libqhullcpp/QhullFacetList.h>
#include <libqhullcpp/QhullVertex.h>
#include <libqhullcpp/QhullVertexSet.h>

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <map>
#include <memory>
#include <sstream>

#include "grasp/plane_batch.h"

namespace wg::grasp {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

// singular values below this fraction of the largest count as zero (flat wrench set)
constexpr double kRankTol = 1e-9;
// offsets below this fraction of the largest point norm count as planes through the origin
constexpr double kZeroOffsetTol = 1e-12;
// force closure needs every offset above this fraction of the largest point norm
constexpr double kForceClosureTol = 1e-9;
// a hull's planes must hold every input point to this fraction of the largest point norm: checks
// an unmerged hull for non-convexity, a widely merged or a joggled one for how far planes moved
constexpr double kContainTol = 1e-9;

struct Hull {
  std::vector<Vector6> normals;
  std::vector<double> offsets;
  std::vector<int> vertex_ids;  // columns of the input that are hull vertices
  // per plane, six input columns of its facet's vertices (SpanningSix), when asked for
  std::vector<FacetVertices> facets;
  int rank = 0;
  double volume = 0;
  core::Status status;
};

// Adds n.s <= 0 and -n.s <= 0 for each direction outside the span: a flat set has zero extent
// there.
void AddComplementPlanes(const Eigen::Matrix<double, 6, 6>& U, int rank, Hull& hull) {
  for (int i = rank; i < 6; ++i) {
    hull.normals.push_back(U.col(i));
    hull.offsets.push_back(0);
    hull.normals.push_back(-U.col(i));
    hull.offsets.push_back(0);
  }
}

std::string QhullCommand(double merge_tolerance) {
  std::ostringstream cmd;
  cmd << "Qx ";
  if (merge_tolerance > 0) {
    cmd << "C-" << merge_tolerance;
  } else {
    cmd << "C-0";
  }
  return cmd.str();
}

// Six of a facet's vertices (columns of the 6 x n coords) that pin its plane down best: all of
// them for a simplex (Q0), else the pivot rows of a complete-pivoting elimination of the rows
// [p^T, -1] (a merged facet has more than six, some nearly dependent).
FacetVertices SpanningSix(const Eigen::MatrixXd& coords, const std::vector<int>& ids) {
  FacetVertices six{};
  if (ids.size() < 6) return six;  // not a facet of a 6-D hull: FacetPlanes will refuse it
  if (ids.size() == 6) {
    std::copy(ids.begin(), ids.end(), six.begin());
    return six;
  }
  std::vector<std::array<double, 7>> a(ids.size());
  for (size_t r = 0; r < ids.size(); ++r) {
    for (int k = 0; k < 6; ++k) a[r][k] = coords(k, ids[r]);
    a[r][6] = -1;
  }
  std::vector<bool> row_used(ids.size(), false);
  std::array<bool, 7> col_used{};
  for (int step = 0; step < 6; ++step) {
    size_t pr = 0;
    int pc = -1;
    double best = -1;
    for (size_t r = 0; r < a.size(); ++r)
      for (int c = 0; c < 7; ++c)
        if (!row_used[r] && !col_used[c] && std::abs(a[r][c]) > best)
          best = std::abs(a[r][c]), pr = r, pc = c;
    row_used[pr] = col_used[pc] = true;
    six[step] = ids[pr];
    if (!(best > 0)) continue;
    for (size_t r = 0; r < a.size(); ++r) {
      if (row_used[r]) continue;
      const double f = a[r][pc] / a[pr][pc];
      for (int c = 0; c < 7; ++c) a[r][c] -= f * a[pr][c];
    }
  }
  return six;
}

// Runs qhull on coords (rank x n) and fills hull's planes (lifted by U), volume and vertices.
// Returns false with the message in error when qhull throws; never lets an exception out.
bool RunQhull(const Eigen::MatrixXd& coords, int rank, const Eigen::Matrix<double, 6, 6>& U,
              const std::string& cmd, bool want_vertices, bool want_volume, bool want_facets,
              Hull& hull, std::string& error) {
  hull.normals.clear();
  hull.offsets.clear();
  hull.vertex_ids.clear();
  hull.facets.clear();
  hull.volume = 0;
  std::ostringstream qhull_out, qhull_err;
  try {
    orgQhull::Qhull qhull;
    qhull.setOutputStream(&qhull_out);
    qhull.setErrorStream(&qhull_err);
    qhull.runQhull("gws", rank, static_cast<int>(coords.cols()), coords.data(), cmd.c_str());
    for (const orgQhull::QhullFacet& f : qhull.facetList()) {
      const orgQhull::QhullHyperplane hp = f.hyperplane();
      if (!hp.isValid()) continue;
      Eigen::VectorXd normal_r(rank);
      for (int k = 0; k < rank; ++k) normal_r(k) = hp.coordinates()[k];
      // qhull: n.x + offset <= 0 inside, so d = -offset
      const Vector6 normal = rank == 6 ? Vector6(normal_r) : Vector6(U.leftCols(rank) * normal_r);
      hull.normals.push_back(normal.normalized());
      hull.offsets.push_back(-hp.offset() / normal.norm());
      if (want_facets) {
        std::vector<int> ids;
        for (const orgQhull::QhullVertex& v : f.vertices()) ids.push_back(v.point().id());
        hull.facets.push_back(SpanningSix(coords, ids));
      }
    }
    if (rank == 6 && want_volume) hull.volume = qhull.volume();
    if (want_vertices) {
      for (const orgQhull::QhullVertex& v : qhull.vertexList()) {
        hull.vertex_ids.push_back(v.point().id());
      }
    }
  } catch (const std::exception& e) {
    error = e.what();
    return false;
  }
  return true;
}

// Whether every point satisfies every plane within tol: a cheap check that an unmerged hull
// did not come out non-convex.
bool PlanesContain(const Hull& hull, const WrenchMatrix& pts, double tol) {
  for (size_t i = 0; i < hull.offsets.size(); ++i) {
    if ((hull.normals[i].transpose() * pts).maxCoeff() > hull.offsets[i] + tol) return false;
  }
  return true;
}

// Keeps one plane per (n, d) up to 1e-9 (a grid of that size; planes straddling a cell
// boundary stay duplicated, which is harmless).
void DeduplicatePlanes(Hull& hull) {
  std::map<std::array<long long, 7>, int> seen;
  size_t kept = 0;
  for (size_t i = 0; i < hull.offsets.size(); ++i) {
    std::array<long long, 7> key;
    for (int k = 0; k < 6; ++k) key[k] = std::llround(hull.normals[i](k) * 1e9);
    key[6] = std::llround(hull.offsets[i] * 1e9);
    if (!seen.emplace(key, static_cast<int>(i)).second) continue;
    hull.normals[kept] = hull.normals[i];
    hull.offsets[kept] = hull.offsets[i];
    if (!hull.facets.empty()) hull.facets[kept] = hull.facets[i];
    ++kept;
  }
  hull.normals.resize(kept);
  hull.offsets.resize(kept);
  if (!hull.facets.empty()) hull.facets.resize(kept);
}

// Convex hull of the columns of pts (which should include the origin), in the linear span of
// the points: qhull in rank dimensions, lifted back to 6-D with the complement planes added.
Hull ComputeHull(const WrenchMatrix& pts, double merge_tolerance, bool want_vertices,
                 bool want_volume, bool want_facets = false) {
  Hull hull;
  const int n = static_cast<int>(pts.cols());
  const double scale = n > 0 ? pts.colwise().norm().maxCoeff() : 0.0;
  if (n == 0 || scale == 0) {
    AddComplementPlanes(Eigen::Matrix<double, 6, 6>::Identity(), 0, hull);
    for (int i = 0; i < n; ++i) hull.vertex_ids.push_back(i);
    return hull;
  }
  const Eigen::MatrixXd dense = pts;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(dense, Eigen::ComputeFullU);
  const Eigen::VectorXd sv = svd.singularValues();
  int rank = 0;
  while (rank < sv.size() && sv(rank) > kRankTol * sv(0)) ++rank;
  const Eigen::Matrix<double, 6, 6> U = svd.matrixU();
  hull.rank = rank;

  if (rank == 1) {
    // a segment along u: qhull needs at least 2-D
    const Eigen::RowVectorXd y = U.col(0).transpose() * pts;
    Eigen::Index imax = 0, imin = 0;
    const double ymax = y.maxCoeff(&imax);
    const double ymin = y.minCoeff(&imin);
    hull.normals.push_back(U.col(0));
    hull.offsets.push_back(ymax);
    hull.normals.push_back(-U.col(0));
    hull.offsets.push_back(-ymin);
    hull.vertex_ids = {static_cast<int>(imax), static_cast<int>(imin)};
    AddComplementPlanes(U, rank, hull);
    return hull;
  }

  // full rank: hull the points as given, so no rotation round-off enters the planes
  const Eigen::MatrixXd coords =
      rank == 6 ? dense : Eigen::MatrixXd(U.leftCols(rank).transpose() * pts);
  // Fast path: no pre-merging ("Q0") and coplanar simplicial facets merged afterwards by
  // deduplicating their planes; 2-3x faster than qhull's merging for cone-edge wrenches, which
  // are highly coplanar. When Q0 meets a precision problem it throws: redo with merging.
  std::string error;
  if (merge_tolerance <= 0) {
    if (RunQhull(coords, rank, U, "Q0", want_vertices, want_volume, want_facets && rank == 6, hull,
                 error) &&
        PlanesContain(hull, pts, kContainTol * scale)) {
      DeduplicatePlanes(hull);
      AddComplementPlanes(U, rank, hull);
      return hull;
    }
  }
  if (RunQhull(coords, rank, U, QhullCommand(merge_tolerance), want_vertices, want_volume,
               want_facets && rank == 6, hull, error)) {
    AddComplementPlanes(U, rank, hull);
    return hull;
  }
  // A retry whose planes must hold every input point; false with why it failed.
  const auto retry = [&](const std::string& cmd, bool facets, std::string& why) {
    if (RunQhull(coords, rank, U, cmd, want_vertices, want_volume, facets, hull, why) &&
        PlanesContain(hull, pts, kContainTol * scale)) {
      AddComplementPlanes(U, rank, hull);
      return true;
    }
    if (why.empty()) why = "its planes leave input points outside";
    return false;
  };
  // Exact merging can fail on the most regular inputs: one grasp of the paper's box (contacts in
  // pairs on three faces, equal normals in each pair, cone edges along box axes) stops with
  // QH6347, a "wide" merge of 5.6e-12 that qhull's own precision estimate calls 95 times too wide.
  // qhull's advice is "Q12" (allow wide merges).
  std::string wide_error;
  if (retry(QhullCommand(merge_tolerance) + " Q12", want_facets && rank == 6, wide_error))
    return hull;
  // The last resort, which always succeeds: the input joggled by qhull's default (~1e-11 of the
  // largest coordinate). Its planes are those of the joggled points, so no facets are kept for
  // the database to rebuild them from (it stores the planes).
  std::string joggle_error;
  if (retry("QJ", false, joggle_error)) return hull;
  hull = Hull{};
  hull.status =
      core::Status::Fail("qhull failed: " + error + "; allowing wide merges: " + wide_error +
                         "; joggled: " + joggle_error);
  return hull;
}

// Merges points that fall in the same grid cell of size `distance`, keeping the first.
WrenchMatrix Prune(const WrenchMatrix& pts, double distance) {
  if (!(distance > 0)) return pts;
  std::map<std::array<long long, 6>, int> cells;
  std::vector<int> keep;
  for (int j = 0; j < pts.cols(); ++j) {
    std::array<long long, 6> key;
    for (int i = 0; i < 6; ++i) key[i] = std::llround(pts(i, j) / distance);
    if (cells.emplace(key, j).second) keep.push_back(j);
  }
  WrenchMatrix out(6, keep.size());
  for (size_t k = 0; k < keep.size(); ++k) out.col(k) = pts.col(keep[k]);
  return out;
}

// The GWS that only holds {0}: returned when the hull cannot be built.
WrenchSpace Failed(double torque_scale, GwsNorm norm, const std::string& why) {
  WrenchSpace gws;
  gws.torque_scale = torque_scale;
  gws.norm = norm;
  gws.normals.resize(12, 6);
  gws.offsets = Eigen::VectorXd::Zero(12);
  for (int i = 0; i < 6; ++i) {
    gws.normals.row(2 * i) = Vector6::Unit(i).transpose();
    gws.normals.row(2 * i + 1) = -Vector6::Unit(i).transpose();
  }
  gws.status = core::Status::Fail(why);
  gws.reason = why;
  return gws;
}

WrenchMatrix WithOrigin(const WrenchMatrix& pts) {
  WrenchMatrix out(6, pts.cols() + 1);
  out.col(0).setZero();
  out.rightCols(pts.cols()) = pts;
  return out;
}

// The origin and every scaled primitive, pruned: the points of the L1 hull.
WrenchMatrix L1Points(const std::vector<WrenchMatrix>& scaled, double prune_distance) {
  int total = 0;
  for (const auto& s : scaled) total += static_cast<int>(s.cols());
  WrenchMatrix all(6, total);
  int col = 0;
  for (const auto& s : scaled) {
    all.middleCols(col, s.cols()) = s;
    col += static_cast<int>(s.cols());
  }
  return Prune(WithOrigin(all), prune_distance);
}

// Primitive wrenches of every contact of `set` with the torque rows scaled by lambda; an error
// message instead when a contact or the centre of mass is invalid.
std::string ScaledPrimitives(const ContactSet& set, double lambda,
                             std::vector<WrenchMatrix>& scaled) {
  if (!set.com.allFinite()) return "non-finite centre of mass";
  for (size_t i = 0; i < set.contacts.size(); ++i) {
    const std::string why = ValidateContact(set.contacts[i], set.params);
    if (!why.empty()) return "contact " + std::to_string(i) + ": " + why;
    WrenchMatrix s = PrimitiveWrenches(set.contacts[i], set.params, set.com);
    if (s.cols() == 0) continue;
    s.bottomRows<3>() *= lambda;
    scaled.push_back(std::move(s));
  }
  return "";
}

// The plane n.x = d through the six columns `ids` of pts (unit n, sign not yet chosen): the null
// vector of the 6 x 7 system [p_k^T, -1] [n; d] = 0 by Gaussian elimination with complete
// pivoting, which also covers planes through the origin (d = 0). False when the points do not
// span a hyperplane.
bool PlaneThrough(const WrenchMatrix& pts, const FacetVertices& ids, Vector6& n, double& d) {
  double a[6][7];
  double largest = 0;
  for (int r = 0; r < 6; ++r) {
    for (int k = 0; k < 6; ++k) {
      a[r][k] = pts(k, ids[r]);
      largest = std::max(largest, std::abs(a[r][k]));
    }
    a[r][6] = -1;
  }
  int col[7] = {0, 1, 2, 3, 4, 5, 6};
  const double tiny = 1e-12 * std::max(1.0, largest);
  for (int k = 0; k < 6; ++k) {
    int pr = k, pc = k;
    double best = 0;
    for (int r = k; r < 6; ++r)
      for (int c = k; c < 7; ++c)
        if (std::abs(a[r][col[c]]) > best) best = std::abs(a[r][col[c]]), pr = r, pc = c;
    if (!(best > tiny)) return false;
    if (pr != k)
      for (int c = 0; c < 7; ++c) std::swap(a[k][c], a[pr][c]);
    std::swap(col[k], col[pc]);
    const double pivot = a[k][col[k]];
    for (int r = k + 1; r < 6; ++r) {
      const double f = a[r][col[k]] / pivot;
      for (int c = k + 1; c < 7; ++c) a[r][col[c]] -= f * a[k][col[c]];
    }
  }
  double x[7];
  x[col[6]] = 1;
  for (int k = 5; k >= 0; --k) {
    double sum = -a[k][col[6]];
    for (int c = k + 1; c < 6; ++c) sum -= a[k][col[c]] * x[col[c]];
    x[col[k]] = sum / a[k][col[k]];
  }
  for (int k = 0; k < 6; ++k) n(k) = x[k];
  const double norm = n.norm();
  if (!(norm > 0) || !std::isfinite(norm)) return false;
  n /= norm;
  d = x[6] / norm;
  return true;
}

}  // namespace

FacetPlanes::FacetPlanes(const ContactSet& set, const GwsOptions& options)
    : torque_scale_(TorqueScale(set)) {
  std::vector<WrenchMatrix> scaled;
  error_ = ScaledPrimitives(set, torque_scale_, scaled);
  if (!error_.empty()) return;
  points_ = L1Points(scaled, options.prune_distance);
  centroid_ = points_.rowwise().mean();
  scale_ = points_.colwise().norm().maxCoeff();
}

void FacetPlanes::Planes(const FacetVertices* f, int count, Vector6* n, double* d, bool* ok) const {
  // column 0 is the origin (L1Points): its facets have d = 0 and need the general elimination;
  // the others go four at a time through V x = 1, n = x / |x|, d = 1 / |x| (partial pivoting,
  // about four times faster than complete), and any whose V is near singular as those through 0
  std::vector<int> off_origin;
  off_origin.reserve(count);
  for (int i = 0; i < count; ++i) {
    ok[i] = std::all_of(f[i].begin(), f[i].end(),
                        [&](int id) { return id >= 0 && id < points_.cols(); });
    const bool through_origin = std::find(f[i].begin(), f[i].end(), 0) != f[i].end();
    if (ok[i] && !through_origin) off_origin.push_back(i);
  }
  std::vector<FacetVertices> ids(off_origin.size());
  for (size_t k = 0; k < off_origin.size(); ++k) ids[k] = f[off_origin[k]];
  std::vector<Vector6> x(ids.size());
  std::unique_ptr<bool[]> solved(new bool[ids.size()]);
  internal::SolveOffOriginPlanes(points_, ids.data(), static_cast<int>(ids.size()), x.data(),
                                 solved.get());
  std::vector<bool> done(count, false);
  for (size_t k = 0; k < off_origin.size(); ++k) {
    const double norm = x[k].norm();
    if (!solved[k] || !(norm > 0) || !std::isfinite(norm)) continue;
    const int i = off_origin[k];
    n[i] = x[k] / norm;
    d[i] = 1 / norm;
    done[i] = true;
  }
  for (int i = 0; i < count; ++i) {
    if (!ok[i]) continue;
    if (!done[i] && !PlaneThrough(points_, f[i], n[i], d[i])) {
      ok[i] = false;
      continue;
    }
    if (n[i].dot(centroid_) > d[i]) n[i] = -n[i], d[i] = -d[i];  // outward: the centroid is inside
    if (d[i] <= kZeroOffsetTol * scale_) d[i] = 0;
  }
}

WrenchSpace BuildWrenchSpaceFromPrimitives(const std::vector<WrenchMatrix>& per_contact,
                                           double torque_scale, const GwsOptions& options) {
  if (!std::isfinite(torque_scale) || torque_scale <= 0) {
    return Failed(1.0, options.norm, "torque scale must be finite and > 0");
  }
  std::vector<WrenchMatrix> scaled;
  for (size_t i = 0; i < per_contact.size(); ++i) {
    if (!per_contact[i].allFinite()) {
      return Failed(torque_scale, options.norm,
                    "contact " + std::to_string(i) + ": non-finite primitive wrench");
    }
    if (per_contact[i].cols() == 0) continue;
    WrenchMatrix s = per_contact[i];
    s.bottomRows<3>() *= torque_scale;
    scaled.push_back(std::move(s));
  }

  WrenchMatrix points;
  Hull hull;
  if (options.norm == GwsNorm::kL1) {
    points = L1Points(scaled, options.prune_distance);
    hull = ComputeHull(points, options.merge_tolerance, false, options.compute_volume, true);
  } else {
    // Minkowski sum contact by contact, keeping only hull vertices between steps
    points = WrenchMatrix::Zero(6, 1);
    hull = ComputeHull(points, options.merge_tolerance, true, false);
    for (const auto& s : scaled) {
      const WrenchMatrix term = WithOrigin(s);
      const long long count = static_cast<long long>(points.cols()) * term.cols();
      if (count > options.max_linf_points) {
        return Failed(torque_scale, options.norm,
                      "L-infinity GWS needs " + std::to_string(count) + " points (limit " +
                          std::to_string(options.max_linf_points) + ")");
      }
      WrenchMatrix sum(6, count);
      for (int a = 0; a < points.cols(); ++a) {
        for (int b = 0; b < term.cols(); ++b)
          sum.col(a * term.cols() + b) = points.col(a) + term.col(b);
      }
      sum = Prune(sum, options.prune_distance);
      hull = ComputeHull(sum, options.merge_tolerance, true, options.compute_volume);
      if (!hull.status) break;
      WrenchMatrix vertices(6, hull.vertex_ids.size());
      for (size_t k = 0; k < hull.vertex_ids.size(); ++k)
        vertices.col(k) = sum.col(hull.vertex_ids[k]);
      points = vertices;
    }
  }
  if (!hull.status) return Failed(torque_scale, options.norm, hull.status.reason);

  WrenchSpace gws;
  gws.torque_scale = torque_scale;
  gws.norm = options.norm;
  if (hull.facets.size() == hull.offsets.size()) gws.facets = std::move(hull.facets);
  gws.rank = hull.rank;
  gws.volume = hull.rank == 6 ? hull.volume : 0.0;
  gws.n_primitives =
      std::max(0, static_cast<int>(points.cols()) - (options.norm == GwsNorm::kL1 ? 1 : 0));
  const int P = static_cast<int>(hull.offsets.size());
  gws.normals.resize(P, 6);
  gws.offsets.resize(P);
  const double scale = points.cols() > 0 ? points.colwise().norm().maxCoeff() : 0.0;
  double min_offset = std::numeric_limits<double>::infinity();
  for (int i = 0; i < P; ++i) {
    gws.normals.row(i) = hull.normals[i].transpose();
    // the origin is in the set, so negative offsets are round-off; snap near-zero ones to 0
    const double d = hull.offsets[i];
    gws.offsets(i) = d <= kZeroOffsetTol * scale ? 0.0 : d;
    min_offset = std::min(min_offset, gws.offsets(i));
  }
  if (scaled.empty()) {
    gws.reason = "no contacts";
  } else if (gws.rank < 6) {
    gws.reason = "wrench space is flat: the primitives span " + std::to_string(gws.rank) +
                 " of 6 dimensions";
  } else if (!(min_offset > kForceClosureTol * scale)) {
    gws.reason = "the origin is not strictly inside the primitive wrench hull";
  } else {
    gws.force_closure = true;
    gws.epsilon = min_offset;
  }
  return gws;
}

WrenchSpace BuildWrenchSpace(const ContactSet& set, const GwsOptions& options) {
  const double lambda = TorqueScale(set);
  if (!set.com.allFinite()) return Failed(lambda, options.norm, "non-finite centre of mass");
  std::vector<WrenchMatrix> per_contact;
  for (size_t i = 0; i < set.contacts.size(); ++i) {
    const std::string why = ValidateContact(set.contacts[i], set.params);
    if (!why.empty())
      return Failed(lambda, options.norm, "contact " + std::to_string(i) + ": " + why);
    per_contact.push_back(PrimitiveWrenches(set.contacts[i], set.params, set.com));
  }
  return BuildWrenchSpaceFromPrimitives(per_contact, lambda, options);
}

FacetRebuild RebuildFromFacets(const FacetPlanes& planes, const WrenchSpace& gws,
                               double tolerance) {
  const int P = gws.n_planes();
  FacetRebuild r{std::vector<bool>(P, false), std::vector<Vector6>(P), std::vector<double>(P)};
  if (!planes.error().empty() || static_cast<int>(gws.facets.size()) != P) return r;
  std::unique_ptr<bool[]> ok(new bool[P]);
  planes.Planes(gws.facets.data(), P, r.n.data(), r.d.data(), ok.get());
  for (int i = 0; i < P; ++i)
    r.within[i] =
        ok[i] && (r.n[i] - gws.normals.row(i).transpose()).cwiseAbs().maxCoeff() <= tolerance &&
        std::abs(r.d[i] - gws.offsets(i)) <= tolerance && (r.d[i] == 0) == (gws.offsets(i) == 0);
  return r;
}

void SnapPlanesToFacets(const FacetPlanes& planes, double tolerance, WrenchSpace& gws) {
  if (gws.facets.empty()) return;
  const FacetRebuild r = RebuildFromFacets(planes, gws, tolerance);
  for (int i = 0; i < gws.n_planes(); ++i) {
    if (!r.within[i]) continue;
    gws.normals.row(i) = r.n[i].transpose();
    gws.offsets(i) = r.d[i];
  }
}

}  // namespace wg::grasp
