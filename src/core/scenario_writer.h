// The scenario file format (docs/architecture.md) written back from a core::Scenario, so that
// programs can make scenarios (src/variants) that the strict reader loads again:
// LoadScenario(file of ScenarioToYaml(s)) equals s field by field (poses to rounding of the
// quaternion, about 1e-16). Numbers are written in their shortest form that reads back to the same
// double; poses as xyz and a unit quaternion (w x y z); face markers by their face only (the reader
// places them again), other markers with their pose.
#pragma once

#include <string>

#include "core/scenario.h"

namespace wg::core {

struct ScenarioYamlOptions {
  // Comment lines written at the top (each prefixed with "# "); may be empty.
  std::string header;
  // When the scenario's resolved workcell lies inside this folder (the folder the file will be
  // written to), it is written relative to it, so that the folder can be moved as a whole;
  // otherwise, or when empty, the workcell is written as s.workcell.
  std::string relative_to_dir;
};

std::string ScenarioToYaml(const Scenario& s, const ScenarioYamlOptions& options = {});

// The shortest decimal text that reads back to exactly `v` (std::to_chars); "0" for zero. `v`
// must be finite.
std::string ShortestNumber(double v);

}  // namespace wg::core
