#include "core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/error.h"

namespace wg::core {
namespace {

namespace fs = std::filesystem;

bool Exists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(p, ec));
}

// The nearest ancestor of `p` (p's folder for a relative name) that exists.
fs::path NearestExisting(fs::path p) {
  while (!p.empty() && !Exists(p)) p = p.parent_path();
  return p.empty() ? fs::path(".") : p;
}

// "" when files can be made in the existing folder `dir`.
std::string WritableFolderProblem(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return "'" + dir.string() + "' is not a folder";
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    return "cannot write into the folder '" + dir.string() + "'";
  return "";
}

std::string TempSibling(const fs::path& path) {
  // the process id and a counter keep concurrent writers of one path apart
  static std::atomic<unsigned> counter{0};
  const std::string name = "." + path.stem().string() + ".tmp" + std::to_string(::getpid()) + "-" +
                           std::to_string(counter++) + path.extension().string();
  return (path.parent_path() / name).string();
}

}  // namespace

std::string OutputFileProblem(const std::string& path) {
  const fs::path p(path);
  if (path.empty() || p.filename().empty() || p.filename() == "." || p.filename() == "..")
    return "'" + path + "' names no file";
  std::error_code ec;
  if (fs::is_directory(p, ec)) return "'" + path + "' is a folder, not a file";
  if (Exists(p) && !fs::is_regular_file(fs::symlink_status(p, ec)))
    return "'" + path + "' exists and is not a regular file";
  const fs::path parent = p.parent_path();
  const fs::path existing = NearestExisting(parent);
  const std::string problem = WritableFolderProblem(existing);
  return problem.empty() ? "" : "cannot write '" + path + "': " + problem;
}

std::string OutputFolderProblem(const std::string& path) {
  if (path.empty()) return "names no folder";
  const fs::path p(path);
  const std::string problem = WritableFolderProblem(NearestExisting(p));
  return problem.empty() ? "" : "cannot write into '" + path + "': " + problem;
}

void RequireOutputFile(const std::string& path, const std::string& source) {
  const std::string problem = OutputFileProblem(path);
  if (!problem.empty()) throw InputError(source, "", problem);
}

AtomicFile::AtomicFile(std::string path, std::string source)
    : path_(std::move(path)), source_(std::move(source)) {
  RequireOutputFile(path_, source_);
  temp_ = TempSibling(path_);
}

AtomicFile::~AtomicFile() {
  if (!committed_) Discard();
}

const std::string& AtomicFile::temp_path() {
  if (!prepared_) {
    // make the missing folders top down, remembering them so that a failure removes them again
    std::vector<fs::path> missing;
    for (fs::path d = fs::path(path_).parent_path(); !d.empty() && !Exists(d); d = d.parent_path())
      missing.push_back(d);
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
      std::error_code ec;
      fs::create_directory(*it, ec);
      if (ec)
        throw InputError(source_, "",
                         "cannot make the folder '" + it->string() + "': " + ec.message());
      made_folders_.push_back(it->string());
    }
    prepared_ = true;
  }
  return temp_;
}

void AtomicFile::Commit() {
  std::error_code ec;
  if (!prepared_ || !fs::is_regular_file(temp_, ec))
    throw InputError(source_, "", "cannot write '" + path_ + "': nothing was written");
  fs::rename(temp_, path_, ec);
  if (ec) {
    Discard();
    throw InputError(source_, "", "cannot write '" + path_ + "': " + ec.message());
  }
  committed_ = true;
}

void AtomicFile::Discard() noexcept {
  if (committed_) return;
  std::error_code ec;
  fs::remove(temp_, ec);
  // only folders that are empty again go: another output may have been committed into one
  for (auto it = made_folders_.rbegin(); it != made_folders_.rend(); ++it) fs::remove(*it, ec);
  made_folders_.clear();
}

void WriteFileAtomically(const std::string& path, const std::string& contents,
                         const std::string& source) {
  AtomicFile file(path, source);
  {
    std::ofstream out(file.temp_path(), std::ios::binary);
    out.write(contents.data(), std::streamsize(contents.size()));
    out.close();
    if (!out) throw InputError(source, "", "cannot write '" + path + "'");
  }
  file.Commit();
}

}  // namespace wg::core
