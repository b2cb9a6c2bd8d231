// libFuzzer harness of the contacts.json and wrenches.json readers: any text either parses or
// throws core::InputError (invalid JSON included).
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "core/error.h"
#include "grasp/contacts_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception&) {
    return 0;  // the file readers turn this into an InputError naming the file
  }
  try {
    wg::grasp::ParseContacts(doc, "fuzz.json");
  } catch (const wg::core::InputError&) {
  }
  try {
    wg::grasp::ParseWrenches(doc, "fuzz.json");
  } catch (const wg::core::InputError&) {
  }
  return 0;
}
