// Interpolation primitives for trajectories: cubic Hermite splines (joint space), linear + slerp
// (task space) and the trapezoidal velocity profile (gripper).
#pragma once

#include <Eigen/Core>

#include "core/pose.h"

namespace wg::core {

// Cubic Hermite segment from (q0, v0) to (q1, v1) over duration T > 0, evaluated at s in [0, T]:
// position and velocity match at both ends.
template <typename V>
void HermiteAt(const V& q0, const V& v0, const V& q1, const V& v1, double T, double s, V* q, V* v) {
  const double u = s / T, u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2,
               h11 = u3 - u2;
  const double d00 = (6 * u2 - 6 * u) / T, d10 = 3 * u2 - 4 * u + 1, d01 = (-6 * u2 + 6 * u) / T,
               d11 = 3 * u2 - 2 * u;
  *q = h00 * q0 + h10 * T * v0 + h01 * q1 + h11 * T * v1;
  *v = d00 * q0 + d10 * v0 + d01 * q1 + d11 * v1;
}

// Pose between X0 (u = 0) and X1 (u = 1): slerp in orientation, and linear in the position of the
// point p_F fixed in the moving frame (its origin by default). A hand carrying an object turns it
// about the object's centre, as the task states its poses, when p_F is that centre in the hand's
// frame; about the hand's origin, the centre would swing off the straight line by up to
// r (1 - cos(angle / 2)) (3.7 cm for r = 0.15 m and 82 degrees).
Pose InterpolatePose(const Pose& X0, const Pose& X1, double u,
                     const Eigen::Vector3d& p_F = Eigen::Vector3d::Zero());

// The twist (linear velocity of the frame's origin, angular velocity; world frame) of
// InterpolatePose(X0, X1, u, p_F) when u goes from 0 to 1 in T seconds.
Vector6 InterpolationTwist(const Pose& X0, const Pose& X1, double u, double T,
                           const Eigen::Vector3d& p_F = Eigen::Vector3d::Zero());

// Trapezoidal velocity profile from 0 to distance d >= 0 with maximum velocity vmax > 0 and
// acceleration amax > 0 (a triangle when d is too short to reach vmax).
struct Trapezoid {
  double distance = 0, vmax = 1, amax = 1;
  double t_accel = 0, t_cruise = 0;  // derived
  static Trapezoid Make(double distance, double vmax, double amax);
  double Duration() const { return 2 * t_accel + t_cruise; }
  // Position and velocity at time t (clamped to [0, Duration()]).
  double Position(double t) const;
  double Velocity(double t) const;
};

}  // namespace wg::core
