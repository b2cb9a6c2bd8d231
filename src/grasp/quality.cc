#include "grasp/quality.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace wg::grasp {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// a plane through the origin counts when the ray leaves it by more than this fraction of |s|
constexpr double kRayTol = 1e-9;

// out[j] = max over rows r < count of sum_k a[k * stride + r] * w[6 j + k]: one column block of
// the product B = A W fused with the column-wise max, so B is never stored. A is column-major
// (each coordinate contiguous); 4 rows at a time with GCC/Clang vector extensions, compiled
// for AVX2+FMA and for the baseline ISA, picked at load time.
typedef double V4 __attribute__((vector_size(32)));

__attribute__((target_clones("arch=x86-64-v3", "default"))) void ColumnMax(
    const double* a, Eigen::Index stride, int count, const double* w, int K, double* out) {
  const double* a0 = a;
  const double* a1 = a + stride;
  const double* a2 = a + 2 * stride;
  const double* a3 = a + 3 * stride;
  const double* a4 = a + 4 * stride;
  const double* a5 = a + 5 * stride;
  for (int j = 0; j < K; ++j) {
    const double* wj = w + 6 * j;
    const double w0 = wj[0], w1 = wj[1], w2 = wj[2], w3 = wj[3], w4 = wj[4], w5 = wj[5];
    V4 m = {-kInf, -kInf, -kInf, -kInf};
    int r = 0;
    for (; r + 4 <= count; r += 4) {
      V4 x0, x1, x2, x3, x4, x5;
      std::memcpy(&x0, a0 + r, sizeof(V4));
      std::memcpy(&x1, a1 + r, sizeof(V4));
      std::memcpy(&x2, a2 + r, sizeof(V4));
      std::memcpy(&x3, a3 + r, sizeof(V4));
      std::memcpy(&x4, a4 + r, sizeof(V4));
      std::memcpy(&x5, a5 + r, sizeof(V4));
      const V4 x = x0 * w0 + x1 * w1 + x2 * w2 + x3 * w3 + x4 * w4 + x5 * w5;
      m = x > m ? x : m;
    }
    double best = -kInf;
    for (int l = 0; l < 4; ++l) best = std::max(best, m[l]);
    for (; r < count; ++r) {
      best = std::max(best,
                      a0[r] * w0 + a1[r] * w1 + a2[r] * w2 + a3[r] * w3 + a4[r] * w4 + a5[r] * w5);
    }
    out[j] = best;
  }
}

core::Wrench Scaled(const core::Wrench& w, double lambda) {
  core::Wrench s = w;
  s.tail<3>() *= lambda;
  return s;
}
// A broken invariant, not bad input: a caller evaluated a grasp whose planes it never loaded.
void RequirePlanes(const WrenchSpace& gws) {
  if (!gws.planes_deferred()) return;
  std::fprintf(stderr, "grasp quality of a GWS whose planes are deferred (LoadDeferredPlanes)\n");
  std::abort();
}

std::vector<const WrenchSpace*> Pointers(const std::vector<WrenchSpace>& grasps) {
  std::vector<const WrenchSpace*> out;
  for (const WrenchSpace& g : grasps) out.push_back(&g);
  return out;
}

}  // namespace

double WrenchQuality(const WrenchSpace& gws, const core::Wrench& w_ext) {
  RequirePlanes(gws);
  if (!w_ext.allFinite()) return 0;
  const core::Wrench s = -Scaled(w_ext, gws.torque_scale);
  const double tol = kRayTol * s.norm();
  double a = kInf;
  for (int i = 0; i < gws.n_planes(); ++i) {
    const double den = gws.normals.row(i).dot(s);
    const double d = gws.offsets(i);
    if (d > 0) {
      if (den > 0) a = std::min(a, d / den);
    } else if (den > tol) {
      return 0;
    }
  }
  return a;
}

double MinQuality(const WrenchSpace& gws, const WrenchMatrix& W) {
  double m = kInf;
  for (int j = 0; j < W.cols(); ++j) m = std::min(m, WrenchQuality(gws, W.col(j)));
  return m;
}

GwsBatch::GwsBatch(const std::vector<WrenchSpace>& grasps) : GwsBatch(Pointers(grasps)) {}

GwsBatch::GwsBatch(const std::vector<const WrenchSpace*>& grasps) {
  int planes = 0;
  for (const WrenchSpace* g : grasps) planes += g->n_planes();
  Reserve(planes);
  for (const WrenchSpace* g : grasps) Add(*g);
}

void GwsBatch::Reserve(int planes) {
  if (planes <= pos_.rows()) return;
  Eigen::MatrixXd grown(planes, 6);
  if (pos_rows_ > 0) grown.topRows(pos_rows_) = pos_.topRows(pos_rows_);
  pos_.swap(grown);
}

void GwsBatch::Append(Eigen::MatrixXd& m, int& rows, const Eigen::Matrix<double, 1, 6>& row) {
  if (rows == m.rows()) {
    Eigen::MatrixXd grown(std::max<Eigen::Index>(64, 2 * m.rows()), 6);
    // the first growth starts from an empty 0 x 0 matrix, whose rows are not 6 wide
    if (rows > 0) grown.topRows(rows) = m.topRows(rows);
    m.swap(grown);
  }
  m.row(rows++) = row;
}

void GwsBatch::Add(const WrenchSpace& gws) {
  RequirePlanes(gws);
  Range r;
  r.torque_scale = gws.torque_scale;
  r.pos_begin = pos_rows_;
  r.zero_begin = zero_rows_;
  for (int i = 0; i < gws.n_planes(); ++i) {
    Eigen::Matrix<double, 1, 6> row = gws.normals.row(i);
    // act on physical wrenches: n . S w with S = diag(1, 1, 1, lambda, lambda, lambda)
    row.tail<3>() *= gws.torque_scale;
    if (gws.offsets(i) > 0) {
      Append(pos_, pos_rows_, row / gws.offsets(i));
    } else {
      Append(zero_, zero_rows_, row);
    }
  }
  r.pos_count = pos_rows_ - r.pos_begin;
  r.zero_count = zero_rows_ - r.zero_begin;
  grasps_.push_back(r);
}

Eigen::MatrixXd GwsBatch::Evaluate(const WrenchMatrix& W) const {
  const int G = size();
  const int K = static_cast<int>(W.cols());
  Eigen::MatrixXd wq = Eigen::MatrixXd::Constant(G, K, kInf);
  if (K == 0 || G == 0) return wq;
  const WrenchMatrix neg_w = -W;
  const Eigen::RowVectorXd f2 = W.topRows<3>().colwise().squaredNorm();
  const Eigen::RowVectorXd t2 = W.bottomRows<3>().colwise().squaredNorm();
  std::vector<double> best(K);
  for (int g = 0; g < G; ++g) {
    const Range& r = grasps_[g];
    if (r.pos_count > 0) {
      ColumnMax(pos_.data() + r.pos_begin, pos_.rows(), r.pos_count, neg_w.data(), K, best.data());
      for (int j = 0; j < K; ++j) {
        if (best[j] > 0) wq(g, j) = 1.0 / best[j];
      }
    }
    if (r.zero_count > 0) {
      ColumnMax(zero_.data() + r.zero_begin, zero_.rows(), r.zero_count, neg_w.data(), K,
                best.data());
      for (int j = 0; j < K; ++j) {
        const double s_norm = std::sqrt(f2(j) + r.torque_scale * r.torque_scale * t2(j));
        if (best[j] > kRayTol * s_norm) wq(g, j) = 0;
      }
    }
  }
  for (int j = 0; j < K; ++j) {
    if (!W.col(j).allFinite()) wq.col(j).setZero();
  }
  return wq;
}

Eigen::VectorXd GwsBatch::MinQuality(const WrenchMatrix& W) const {
  if (W.cols() == 0) return Eigen::VectorXd::Constant(size(), kInf);
  return Evaluate(W).rowwise().minCoeff();
}

}  // namespace wg::grasp
