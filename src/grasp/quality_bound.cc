#include "grasp/quality_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "grasp/wrench_space.h"

namespace wg::grasp {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// The search: steps start at |r| and halve when no coordinate step improves; it ends when a step
// is this fraction of |r| or after this many rounds (each round 12 ratios of a few dozen points).
constexpr double kSmallestStep = 1e-3;
constexpr int kMaxRounds = 60;
}  // namespace

QualityBound::QualityBound(const ContactSet& set, const WrenchMatrix& W) : value_(kInf) {
  const FacetPlanes hull(set);
  if (!hull.error().empty()) return;  // no bound: +infinity
  points_ = hull.points();
  const double lambda = hull.torque_scale();
  std::vector<Eigen::Matrix<double, 6, 1>> rays;
  std::vector<double> bounds;
  for (int j = 0; j < W.cols(); ++j) {
    Eigen::Matrix<double, 6, 1> r = -W.col(j);
    r.tail<3>() *= lambda;
    // WrenchQuality gives 0 for a non-finite wrench and +infinity for a zero one
    const double b = !r.allFinite() ? 0 : r.isZero(0) ? kInf : Ratio(r, r);
    rays.push_back(r);
    bounds.push_back(b);
  }
  std::vector<int> order(rays.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return bounds[a] < bounds[b]; });
  for (int j : order) {
    rays_.push_back(rays[j]);
    ray_bound_.push_back(bounds[j]);
  }
  searched_.assign(rays_.size(), false);
  if (!ray_bound_.empty()) value_ = ray_bound_.front();
}

double QualityBound::Ratio(const Eigen::Matrix<double, 6, 1>& u,
                           const Eigen::Matrix<double, 6, 1>& r) const {
  const double along = u.dot(r);
  if (!(along > 0)) return kInf;
  // the origin is a point, so h(u) >= 0
  return std::max(0.0, (u.transpose() * points_).maxCoeff()) / along;
}

double QualityBound::Search(const Eigen::Matrix<double, 6, 1>& r, double start,
                            double target) const {
  Eigen::Matrix<double, 6, 1> u = r;
  double best = start;
  double step = r.norm();
  for (int round = 0; round < kMaxRounds && step > kSmallestStep * r.norm() && best >= target;
       ++round) {
    Eigen::Matrix<double, 6, 1> best_u = u;
    double improved = best;
    for (int k = 0; k < 6; ++k) {
      for (const double sign : {-1.0, 1.0}) {
        Eigen::Matrix<double, 6, 1> v = u;
        v(k) += sign * step;
        const double q = Ratio(v, r);
        if (q < improved) improved = q, best_u = v;
      }
    }
    if (improved < best) {
      best = improved;
      u = best_u;
    } else {
      step *= 0.5;
    }
  }
  return best;
}

double QualityBound::TightenBelow(double target) {
  for (std::size_t j = 0; j < rays_.size() && value_ >= target; ++j) {
    if (searched_[j] || !std::isfinite(ray_bound_[j]) || ray_bound_[j] == 0) continue;
    searched_[j] = true;
    ray_bound_[j] = Search(rays_[j], ray_bound_[j], target);
    value_ = std::min(value_, ray_bound_[j]);
  }
  return value_;
}

}  // namespace wg::grasp
