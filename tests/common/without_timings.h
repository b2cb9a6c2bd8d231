// A benchmark's JSON with every timing removed (keys starting with "wall_seconds", at any depth),
// so that runs differing only in speed compare equal.
#pragma once

#include <nlohmann/json.hpp>

namespace wg::testing {

inline nlohmann::json WithoutTimings(nlohmann::json j) {
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto& [k, v] : j.items())
      if (k.rfind("wall_seconds", 0) != 0) out[k] = WithoutTimings(v);
    return out;
  }
  if (j.is_array())
    for (auto& v : j) v = WithoutTimings(v);
  return j;
}

}  // namespace wg::testing
