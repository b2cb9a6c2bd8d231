// libFuzzer harness of the plan reader (YAML or JSON): parses or throws core::InputError; a
// parsed plan also survives the YAML round trip.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "core/plan.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  wg::core::Plan plan;
  try {
    plan = wg::core::ParsePlan(text, "fuzz.plan.yaml");
  } catch (const wg::core::InputError&) {
    return 0;
  }
  // what the writer emits, the reader takes back with the same actions
  const wg::core::Plan again = wg::core::ParsePlan(wg::core::PlanToYaml(plan), "round-trip");
  if (again.actions.size() != plan.actions.size()) std::abort();
  return 0;
}
