// How a task's user wrenches act on the carried object, in `run` and in the hand-only task trial:
// at each task pose, one after the other, each ramped on linearly over kWrenchRampSeconds, held
// kWrenchHoldSeconds, ramped off over kWrenchRampSeconds.
#pragma once

#include <algorithm>

namespace wg::core {

constexpr double kWrenchRampSeconds = 0.5;
constexpr double kWrenchHoldSeconds = 1.0;
constexpr double kWrenchWindowSeconds = 2 * kWrenchRampSeconds + kWrenchHoldSeconds;

// The fraction of the wrench applied t seconds into its window (0 outside it).
inline double WrenchProfile(double t) {
  if (t <= 0 || t >= kWrenchWindowSeconds) return 0;
  const double up = t / kWrenchRampSeconds, down = (kWrenchWindowSeconds - t) / kWrenchRampSeconds;
  return std::min({1.0, up, down});
}

}  // namespace wg::core
