// Expected outcomes of algorithms (no IK, no path, marker not seen, grasp slipped) as values.
#pragma once

#include <string>
#include <utility>

namespace wg::core {

struct Status {
  bool ok = true;
  std::string reason;  // why it failed; empty when ok

  static Status Ok() { return {}; }
  static Status Fail(std::string why) { return {false, std::move(why)}; }
  explicit operator bool() const { return ok; }
};

}  // namespace wg::core
