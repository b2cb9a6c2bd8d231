// Facts of the BarrettHand BH8-280: joint ranges, the finger coupling and the palm geometry, as
// the URDF and MJCF hand models (models/) give them, and the fingertip force. Every module that
// needs one of these numbers takes it from here.
//
// Layering: this header holds constants and one-line inline functions only, and includes nothing
// beyond <cmath> and Eigen, so core (the scenario and plan files check hand configurations against
// the joint ranges) and sim (the simulated motors, the grasp generator) include it without
// linking robot or depending on anything robot depends on. Keep it that way: anything that needs
// more belongs in robot's libraries, which core and sim must not use.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace wg::robot::barrett {

// Joint ranges [rad]; every lower limit is 0.
constexpr double kSpreadMax = M_PI;        // 180 deg
constexpr double kProximalMax = 2.443389;  // 140 deg
constexpr double kDistalMax = 0.837733;    // 48 deg
// While the TorqueSwitch is engaged the distal joint follows the proximal one at a third of its
// angle.
constexpr double kProximalPerDistal = 3.0;
constexpr double CoupledDistal(double proximal) { return proximal / kProximalPerDistal; }

// Upper limits of the motors in their order everywhere: 0 spread, 1 F1, 2 F2, 3 F3 (the fingers'
// proximal joints); the lower limits are 0.
inline Eigen::Vector4d MotorUpperLimits() {
  return Eigen::Vector4d(kSpreadMax, kProximalMax, kProximalMax, kProximalMax);
}

// The hardest a fingertip presses [N]: the active fingertip force of Barrett's datasheet, about
// 15 N, a figure not verified against the hardware (Barrett's wiki gives the fingertip torque
// sensor a range of +-1 N m, about 20 N at 5 cm). The simulated squeeze reaches 34-40 N over the
// three fingers in the task trials.
constexpr double kMaxFingertipForce = 15.0;
constexpr int kFingers = 3;

// Distance [m] from the hand frame E (on the palm, z_E along the approach) to the palm pad's
// surface along z_E.
constexpr double kPalmSurface = 0.0775;

}  // namespace wg::robot::barrett
