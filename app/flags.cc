#include "app/flags.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "core/atomic_file.h"

namespace wg::app {
namespace {

std::string Bounds(double lo, double hi, bool open_low) {
  return std::string(open_low ? "(" : "[") + CLI::detail::to_string(lo) + ", " +
         CLI::detail::to_string(hi) + "]";
}

// "" when `text` is a finite number within the bounds, else why not.
std::string CheckReal(const std::string& text, double lo, double hi, bool open_low) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return "'" + text + "' is not a number";
  if (!std::isfinite(v) || errno == ERANGE) return "'" + text + "' is not a finite number";
  if (v < lo || v > hi || (open_low && v == lo))
    return "'" + text + "' is outside " + Bounds(lo, hi, open_low);
  return "";
}

}  // namespace

CLI::Validator FiniteIn(double lo, double hi) {
  return CLI::Validator([lo, hi](std::string& s) { return CheckReal(s, lo, hi, false); },
                        "FLOAT in " + Bounds(lo, hi, false));
}

CLI::Validator FiniteAbove(double lo, double hi) {
  return CLI::Validator([lo, hi](std::string& s) { return CheckReal(s, lo, hi, true); },
                        "FLOAT in " + Bounds(lo, hi, true));
}

CLI::Validator IntegerIn(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& s) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(s.c_str(), &end, 10);
        if (s.empty() || end != s.c_str() + s.size()) return "'" + s + "' is not an integer";
        if (errno == ERANGE || v < lo || v > hi)
          return "'" + s + "' is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
        return "";
      },
      "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

CLI::Validator OutputFile(const std::vector<std::string>& extensions) {
  std::string names;
  for (const auto& e : extensions) names += (names.empty() ? "" : " or ") + e;
  return CLI::Validator(
      [extensions, names](std::string& s) -> std::string {
        const std::string problem = core::OutputFileProblem(s);
        if (!problem.empty()) return problem;
        const std::string ext = std::filesystem::path(s).extension().string();
        for (const auto& e : extensions)
          if (ext == e) return "";
        return "'" + s + "' must end in " + names;
      },
      "FILE (" + names + ")");
}

CLI::Validator OutputFolder() {
  return CLI::Validator([](std::string& s) { return core::OutputFolderProblem(s); }, "FOLDER");
}

}  // namespace wg::app
