// Errors for bad user input. Expected algorithmic outcomes are values (see status.h), not
// exceptions.
#pragma once

#include <stdexcept>
#include <string>

namespace wg::core {

// Bad user input: a file, a field or a value. The CLI maps it to exit code 2.
// what() reads "<source>: <field>: <message>" (empty parts are left out).
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& source, const std::string& field, const std::string& message);
  const std::string& source() const { return source_; }
  const std::string& field() const { return field_; }

 private:
  std::string source_;
  std::string field_;
};

}  // namespace wg::core
