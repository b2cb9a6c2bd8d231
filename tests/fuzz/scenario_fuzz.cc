// libFuzzer harness of the scenario reader: any input either parses or throws core::InputError.
// Any other exception, a crash, a hang or a sanitizer report is a bug (scripts/fuzz.sh).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "core/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // named as if in scenes/, so that a relative workcell resolves as for a shipped scenario
    wg::core::ParseScenario(text, std::string(WG_SOURCE_DIR) + "/scenes/fuzz.yaml");
  } catch (const wg::core::InputError&) {
  }
  return 0;
}
