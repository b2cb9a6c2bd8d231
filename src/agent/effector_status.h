// The status a virtual effector reports through its output buffer.
#pragma once

#include <string>

namespace wg::agent {

enum class EffectorState { kIdle, kRunning, kDone, kError };

struct EffectorStatus {
  EffectorState state = EffectorState::kIdle;
  std::string reason;  // for kError: what exceeded which tolerance, by how much
};

}  // namespace wg::agent
