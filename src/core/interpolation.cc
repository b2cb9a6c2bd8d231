#include "core/interpolation.h"

#include <algorithm>
#include <cmath>

namespace wg::core {

Pose InterpolatePose(const Pose& X0, const Pose& X1, double u, const Eigen::Vector3d& p_F) {
  u = std::clamp(u, 0.0, 1.0);
  const Eigen::Quaterniond q0(X0.linear()), q1(X1.linear());
  Pose X = Pose::Identity();
  X.linear() = q0.slerp(u, q1).toRotationMatrix();  // Eigen's slerp takes the short way
  const Eigen::Vector3d p = (1 - u) * (X0 * p_F) + u * (X1 * p_F);
  X.translation() = p - X.linear() * p_F;
  return X;
}

Vector6 InterpolationTwist(const Pose& X0, const Pose& X1, double u, double T,
                           const Eigen::Vector3d& p_F) {
  // the point p_F moves straight at constant speed and the frame turns at a constant rate about
  // the slerp's axis, so the origin moves at v_p + w x (origin - p)
  const Eigen::Vector3d w = RotationVector(X0.linear(), X1.linear()) / T;
  const Eigen::Vector3d v_p = (X1 * p_F - X0 * p_F) / T;
  const Pose X = InterpolatePose(X0, X1, u, p_F);
  Vector6 twist;
  twist.head<3>() = v_p + w.cross(X.translation() - X * p_F);
  twist.tail<3>() = w;
  return twist;
}

Trapezoid Trapezoid::Make(double distance, double vmax, double amax) {
  Trapezoid p;
  p.distance = std::max(0.0, distance);
  p.vmax = vmax;
  p.amax = amax;
  if (p.distance * amax >= vmax * vmax) {
    // reaches vmax: accelerate vmax/a, cruise, decelerate
    p.t_accel = vmax / amax;
    p.t_cruise = (p.distance - vmax * vmax / amax) / vmax;
  } else {
    p.t_accel = std::sqrt(p.distance / amax);
    p.t_cruise = 0;
  }
  return p;
}

double Trapezoid::Velocity(double t) const {
  const double v_peak = amax * t_accel;
  if (t <= 0 || t >= Duration()) return 0;
  if (t < t_accel) return amax * t;
  if (t < t_accel + t_cruise) return v_peak;
  return v_peak - amax * (t - t_accel - t_cruise);
}

double Trapezoid::Position(double t) const {
  const double v_peak = amax * t_accel;
  if (t <= 0) return 0;
  if (t >= Duration()) return distance;
  if (t < t_accel) return 0.5 * amax * t * t;
  const double d_accel = 0.5 * amax * t_accel * t_accel;
  if (t < t_accel + t_cruise) return d_accel + v_peak * (t - t_accel);
  const double td = t - t_accel - t_cruise;
  return d_accel + v_peak * t_cruise + v_peak * td - 0.5 * amax * td * td;
}

}  // namespace wg::core
