// The force on the tool in E over a run as a line chart: x, y, z as the arm's controller
// estimates it from the joint torques (solid) and as the wrist F/T sensor measures it (dashed),
// with labelled vertical lines at events (the plan's actions).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/wrench.h"

namespace wg::plot {

// Precondition: t, estimated and measured have the same size. Writes a PNG to `path` whole or not
// at all; throws core::InputError naming `source` for a path that cannot be written.
void SaveToolForcePlot(const std::vector<double>& t, const std::vector<core::Wrench>& estimated,
                       const std::vector<core::Wrench>& measured,
                       const std::vector<std::pair<double, std::string>>& events,
                       const std::string& path, const std::string& source = "--plot");

}  // namespace wg::plot
