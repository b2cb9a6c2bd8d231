// When a hand holds an object: the object's pose in the hand frame E stays within these bounds of
// where it was once the grasp was made. One criterion for the run's physics verdict and for the
// hand-only task trial that predicts it.
#pragma once

namespace wg::core {

constexpr double kHeldMaxDrift = 0.01;     // [m] object-to-hand translation
constexpr double kHeldMaxDriftDeg = 10.0;  // [deg] object-to-hand rotation

inline bool WithinHold(double drift_m, double drift_deg) {
  return drift_m < kHeldMaxDrift && drift_deg < kHeldMaxDriftDeg;
}

// DexGraspBench's looser success criterion (object moved less than 5 cm and 15 degrees), which the
// physics benchmark reports beside the run's so that its figures compare with that benchmark's.
constexpr double kDexMaxDrift = 0.05;     // [m]
constexpr double kDexMaxDriftDeg = 15.0;  // [deg]

inline bool WithinDexHold(double drift_m, double drift_deg) {
  return drift_m < kDexMaxDrift && drift_deg < kDexMaxDriftDeg;
}

}  // namespace wg::core
