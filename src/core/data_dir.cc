#include "core/data_dir.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/error.h"

namespace wg::core {
namespace {

namespace fs = std::filesystem;

bool HoldsModels(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "models", ec);
}

// The source folder a build-tree marker in `dir` names, or empty when there is none.
fs::path MarkedSourceDir(const fs::path& dir) {
  std::ifstream in(dir / kBuildTreeMarker);
  std::string line;
  if (!in || !std::getline(in, line)) return {};
  return fs::path(line);
}

std::string Tried(const std::vector<std::string>& tried) {
  std::string s;
  for (const auto& t : tried) s += "\n  " + t;
  return s;
}

}  // namespace

bool PathExists(const std::string& path) noexcept {
  std::error_code ec;
  try {
    return fs::exists(fs::path(path), ec);
  } catch (...) {  // fs::path's constructor may allocate
    return false;
  }
}

std::string FindDataDir(const std::string& env_override, const std::string& executable) {
  if (!env_override.empty()) {
    if (HoldsModels(env_override)) return fs::path(env_override).lexically_normal().string();
    throw InputError(kDataDirVariable, "", "'" + env_override + "' has no models/ folder");
  }
  std::vector<std::string> tried;
  const fs::path bin_dir = fs::path(executable).parent_path();
  if (!executable.empty()) {
    const fs::path installed = (bin_dir / ".." / "share" / "wrenchgrasp").lexically_normal();
    if (HoldsModels(installed)) return installed.string();
    tried.push_back(installed.string() + " (installed layout)");
    fs::path dir = bin_dir;
    for (int up = 0; up <= 2 && !dir.empty(); ++up, dir = dir.parent_path()) {
      const fs::path source = MarkedSourceDir(dir);
      if (!source.empty() && HoldsModels(source)) return source.lexically_normal().string();
      tried.push_back((dir / kBuildTreeMarker).string() +
                      (source.empty() ? " (no build-tree marker)" : " -> " + source.string()));
      if (dir == dir.root_path()) break;
    }
  }
  throw InputError(executable.empty() ? "wrenchgrasp" : executable, "",
                   std::string("cannot find the models and scenes; tried:") + Tried(tried) +
                       "\nset " + kDataDirVariable + " to the folder that holds models/");
}

std::string DataDir() {
  const char* env = std::getenv(kDataDirVariable);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return FindDataDir(env ? env : "", ec ? std::string() : exe.string());
}

std::string DataPath(const std::string& relative) {
  return (fs::path(DataDir()) / relative).string();
}

}  // namespace wg::core
