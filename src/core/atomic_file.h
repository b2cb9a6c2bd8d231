// Output files that appear at their path only when complete. A result is written to a temporary
// sibling (the same folder, so that the final rename is atomic; the same extension, so that
// encoders choosing the format by the name still choose the right one), renamed onto the path when
// the computation succeeded and removed otherwise, together with any folder made for it. A reader
// of the path therefore sees either nothing or a whole file, never a truncated one, and a failed
// command leaves nothing behind.
#pragma once

#include <string>
#include <vector>

namespace wg::core {

// "" when `path` can be written as a file: it names a file, is not a folder, and its folder exists
// and is writable or can be made (the nearest existing ancestor is a writable folder). Otherwise
// why not. Checked before any work starts, so that a bad output path fails in a moment, not after
// a long run.
std::string OutputFileProblem(const std::string& path);
// The same for a folder that a command writes files into.
std::string OutputFolderProblem(const std::string& path);

// Throws InputError(source, "", problem) when OutputFileProblem(path) is not empty; `source` names
// the path's origin in the message (e.g. the flag "--report").
void RequireOutputFile(const std::string& path, const std::string& source);

class AtomicFile {
 public:
  // Checks `path` (RequireOutputFile) and chooses the temporary sibling; creates nothing yet.
  AtomicFile(std::string path, std::string source);
  // Removes the temporary file and the folders made for it unless committed.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Where to write the result. Its folder exists once this has been called.
  const std::string& temp_path();
  // Moves the temporary file onto the path; throws InputError (naming the source) when it cannot.
  void Commit();
  // Removes what was written (also done by the destructor when not committed).
  void Discard() noexcept;

  const std::string& path() const { return path_; }
  bool committed() const { return committed_; }

 private:
  std::string path_, source_, temp_;
  std::vector<std::string> made_folders_;  // deepest last
  bool prepared_ = false, committed_ = false;
};

// Writes `contents` to `path` through an AtomicFile.
void WriteFileAtomically(const std::string& path, const std::string& contents,
                         const std::string& source);

}  // namespace wg::core
