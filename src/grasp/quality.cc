#include "grasp/quality.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wg::grasp {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// a plane through the origin counts when the ray leaves it by more than this fraction of |s|
constexpr double kRayTol = 1e-9;
// rows of the batch product computed together: keeps B = A (-W) within a few MB
constexpr int kBlockRows = 4096;

core::Wrench Scaled(const core::Wrench& w, double lambda) {
  core::Wrench s = w;
  s.tail<3>() *= lambda;
  return s;
}
}  // namespace

double WrenchQuality(const WrenchSpace& gws, const core::Wrench& w_ext) {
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

GwsBatch::GwsBatch(const std::vector<WrenchSpace>& grasps) {
  for (const WrenchSpace& g : grasps) Add(g);
}

void GwsBatch::Append(Eigen::MatrixXd& m, int& rows, const Eigen::Matrix<double, 1, 6>& row) {
  if (rows == m.rows()) {
    Eigen::MatrixXd grown(std::max<Eigen::Index>(64, 2 * m.rows()), 6);
    grown.topRows(rows) = m.topRows(rows);
    m.swap(grown);
  }
  m.row(rows++) = row;
}

void GwsBatch::Add(const WrenchSpace& gws) {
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
  const Eigen::MatrixXd neg_w = -W;
  const Eigen::RowVectorXd f2 = W.topRows<3>().colwise().squaredNorm();
  const Eigen::RowVectorXd t2 = W.bottomRows<3>().colwise().squaredNorm();
  Eigen::MatrixXd block;
  int g = 0;
  while (g < G) {
    // a block of whole grasps with at most kBlockRows positive-offset rows (at least one grasp)
    const int begin_row = grasps_[g].pos_begin;
    int g_end = g + 1;
    while (g_end < G && grasps_[g_end].pos_begin + grasps_[g_end].pos_count - begin_row <= kBlockRows) {
      ++g_end;
    }
    const int rows = grasps_[g_end - 1].pos_begin + grasps_[g_end - 1].pos_count - begin_row;
    block.noalias() = pos_.middleRows(begin_row, rows) * neg_w;
    for (; g < g_end; ++g) {
      const Range& r = grasps_[g];
      if (r.pos_count > 0) {
        const Eigen::RowVectorXd best =
            block.middleRows(r.pos_begin - begin_row, r.pos_count).colwise().maxCoeff();
        for (int j = 0; j < K; ++j) {
          if (best(j) > 0) wq(g, j) = 1.0 / best(j);
        }
      }
      if (r.zero_count > 0) {
        const Eigen::MatrixXd zb = zero_.middleRows(r.zero_begin, r.zero_count) * neg_w;
        const Eigen::RowVectorXd zmax = zb.colwise().maxCoeff();
        for (int j = 0; j < K; ++j) {
          const double s_norm = std::sqrt(f2(j) + r.torque_scale * r.torque_scale * t2(j));
          if (zmax(j) > kRayTol * s_norm) wq(g, j) = 0;
        }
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
