#include "core/error.h"

namespace wg::core {
namespace {
std::string Compose(const std::string& source, const std::string& field,
                    const std::string& message) {
  std::string s;
  if (!source.empty()) s += source + ": ";
  if (!field.empty()) s += field + ": ";
  return s + message;
}
}  // namespace

InputError::InputError(const std::string& source, const std::string& field,
                       const std::string& message)
    : std::runtime_error(Compose(source, field, message)), source_(source), field_(field) {}

}  // namespace wg::core
