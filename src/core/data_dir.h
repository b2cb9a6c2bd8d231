// Where the models and scenes that ship with wrenchgrasp live, found relative to the running
// binary so that an installed or copied tree works without the source tree.
#pragma once

#include <string>

namespace wg::core {

// The environment variable that names the data folder explicitly (it then wins over the search).
inline constexpr char kDataDirVariable[] = "WRENCHGRASP_DATA_DIR";
// The file the build writes at the top of its build tree: one line, the source folder.
inline constexpr char kBuildTreeMarker[] = "wrenchgrasp-data-dir";

// The data folder (it holds models/ and scenes/) for a binary at `executable`:
//  1. `env_override` when not empty (an override that lacks models/ is an error, not skipped);
//  2. <folder of executable>/../share/wrenchgrasp (the installed layout, bin/ beside share/);
//  3. the source folder named in kBuildTreeMarker, found in the binary's folder or one or two
//     folders above it (the top of a build tree holds the main binary, tests sit below it).
// A candidate counts when it holds models/. Throws InputError naming every path tried.
std::string FindDataDir(const std::string& env_override, const std::string& executable);

// FindDataDir for this process: $WRENCHGRASP_DATA_DIR and /proc/self/exe.
std::string DataDir();

// Whether `path` names an existing file or folder. A path that cannot be examined (too long for the
// file system, a folder without search permission) counts as absent instead of throwing, so that a
// reader reports it as a missing file of the field that named it.
bool PathExists(const std::string& path) noexcept;

// DataDir() / relative, e.g. DataPath("models/lwr4plus.urdf").
std::string DataPath(const std::string& relative);

}  // namespace wg::core
