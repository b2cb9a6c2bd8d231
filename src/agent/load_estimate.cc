#include "agent/load_estimate.h"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "core/pose.h"

namespace wg::agent {
using core::Skew;

core::Wrench LoadWrench(double mass, const Eigen::Vector3d& com_E, const Eigen::Matrix3d& R_WE) {
  const Eigen::Vector3d f_E = R_WE.transpose() * Eigen::Vector3d(0, 0, -mass * core::kGravity);
  core::Wrench w;
  w << f_E, com_E.cross(f_E);
  return w;
}

double SeenComShift(const Eigen::Vector3d& c0, const Eigen::Matrix3d& R_WE0,
                    const Eigen::Vector3d& c1, const Eigen::Matrix3d& R_WE1) {
  const Eigen::Vector3d g0 = R_WE0.transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d g1 = R_WE1.transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d n = g0.cross(g1);
  const Eigen::Vector3d d = c1 - c0;
  // Turned by theta, the plane across g1 holds sin(theta) of g0, where c0 is the prior's: up to
  // kSamePlane the prior's error enters by at most sin(theta) of it, and the plane is compared.
  if (n.norm() < std::sin(kSamePlane)) return (d - d.dot(g1) * g1).norm();
  // farther apart, only the axis across both gravities is seen by both
  return std::abs(d.dot(n.normalized()));
}

bool HangsFree(const LoadEstimate& e, double max_residual_per_newton) {
  const double bound = max_residual_per_newton * e.mass * core::kGravity;
  return e.ok && e.force_residual <= bound && e.moment_residual <= bound;
}

LoadEstimate EstimateLoad(const std::vector<LoadSample>& samples, double min_mass,
                          const std::optional<Eigen::Vector3d>& com_prior_E) {
  LoadEstimate e;
  e.samples = int(samples.size());
  if (samples.empty()) {
    e.reason = "no wrench samples";
    return e;
  }
  // the mass: the mean force along gravity, in the world
  double down = 0;
  for (const LoadSample& s : samples) down -= (s.R_WE * s.wrench_E.head<3>()).z();
  e.mass = down / (core::kGravity * samples.size());
  if (!(e.mass >= min_mass)) {
    char msg[120];
    std::snprintf(msg, sizeof(msg), "the hand carries %.4f kg, below %.4f kg: no load", e.mass,
                  min_mass);
    e.reason = msg;
    return e;
  }
  // the centre of mass: tau_E = c x f_E = -[f_E]x c for the modelled f_E of each sample
  const int n = int(samples.size());
  Eigen::MatrixXd A(3 * n, 3);
  Eigen::VectorXd b(3 * n);
  double force_sq = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d f_model =
        LoadWrench(e.mass, Eigen::Vector3d::Zero(), samples[i].R_WE).head<3>();
    A.block<3, 3>(3 * i, 0) = -Skew(f_model);
    b.segment<3>(3 * i) = samples[i].wrench_E.tail<3>();
    force_sq += (samples[i].wrench_E.head<3>() - f_model).squaredNorm();
  }
  // minimum-norm least squares: the unseen component along gravity is left at zero
  // (an SVD: its minimum-norm solution is exactly zero along the unseen direction, where a
  // complete orthogonal decomposition left values of the order of 1e-317 that differ run to run)
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  svd.setThreshold(1e-3);
  e.com_E = svd.solve(b);
  e.observed_axes = int(svd.rank());
  if (com_prior_E && e.observed_axes < 3) {
    // the minimum-norm solution is zero along the null space of A: add the prior's part there
    const Eigen::MatrixXd N = svd.matrixV().rightCols(3 - e.observed_axes);
    e.com_E += N * (N.transpose() * *com_prior_E);
    e.prior_used = true;
  }
  e.force_residual = std::sqrt(force_sq / n);
  e.moment_residual = std::sqrt((A * e.com_E - b).squaredNorm() / n);
  e.ok = true;
  return e;
}

}  // namespace wg::agent
