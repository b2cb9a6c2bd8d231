// The results file of `bench grasps`: JSON lines, one per trial ("kind": "trial"), then one per
// case ("kind": "case") once all its trials are in. While running, OUT/results.partial.jsonl
// grows by whole cases (one write each, flushed), so a kill loses at most the cases in flight and
// doubles nothing: on resume, lines of cases without their case line and a torn last line are
// dropped. When every case of the folder's selection is in, OUT/results.jsonl holds the lines
// sorted by case index (trial lines in the order the case wrote them), written atomically: the
// same bytes for any --jobs, any shards merged, or a resumed run, except the values of keys
// that start with "wall_seconds".
#pragma once

#include <cstdio>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace wg::grasp_bench {

using CaseLines = std::vector<nlohmann::json>;  // a case's trial lines, then its case line

// The complete cases of a JSON-lines file by case index; torn or incomplete cases left out.
// A missing file is empty. Throws core::InputError for a line that is JSON but not a result.
std::map<int, CaseLines> ReadCases(const std::string& path);

// Appends whole cases to the partial file (thread-safe). Opening rewrites the file with only the
// complete cases (atomically), so the torn tail of a killed run is gone before anything is added.
class PartialResults {
 public:
  explicit PartialResults(const std::string& path);
  ~PartialResults();
  PartialResults(const PartialResults&) = delete;
  PartialResults& operator=(const PartialResults&) = delete;
  const std::map<int, CaseLines>& done() const { return done_; }
  void Append(int case_index, const CaseLines& lines);

 private:
  std::string path_;
  std::map<int, CaseLines> done_;
  std::FILE* file_ = nullptr;
  std::mutex mutex_;
};

// Every line of `cases` in case order, atomically to `path`.
void WriteResults(const std::map<int, CaseLines>& cases, const std::string& path);

}  // namespace wg::grasp_bench
