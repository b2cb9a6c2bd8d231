#include "grasp_bench/results_log.h"

#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace wg::grasp_bench {

using nlohmann::json;

std::map<int, CaseLines> ReadCases(const std::string& path) {
  std::map<int, CaseLines> complete;
  std::map<int, CaseLines> open;
  std::ifstream in(path);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (in.eof()) break;  // no newline: torn by a kill
    json j;
    try {
      j = json::parse(line);
    } catch (const json::exception&) {
      continue;  // a torn line is dropped with the case it belonged to
    }
    if (!j.is_object() || !j.contains("kind") || !j.contains("case_index"))
      throw core::InputError(path, "line " + std::to_string(number), "not a benchmark result");
    const int index = j["case_index"].get<int>();
    open[index].push_back(j);
    if (j["kind"] == "case") {
      complete[index] = std::move(open[index]);
      open.erase(index);
    }
  }
  return complete;
}

void WriteResults(const std::map<int, CaseLines>& cases, const std::string& path) {
  std::ostringstream text;
  for (const auto& [index, lines] : cases)
    for (const json& j : lines) text << j.dump() << "\n";
  core::WriteFileAtomically(path, text.str(), "--out");
}

PartialResults::PartialResults(const std::string& path) : path_(path), done_(ReadCases(path)) {
  WriteResults(done_, path_);
  file_ = std::fopen(path_.c_str(), "a");
  if (!file_) throw core::InputError(path_, "", "cannot append to the results file");
}

PartialResults::~PartialResults() {
  if (file_) std::fclose(file_);
}

void PartialResults::Append(int case_index, const CaseLines& lines) {
  std::string text;
  for (const json& j : lines) text += j.dump() + "\n";
  const std::lock_guard<std::mutex> lock(mutex_);
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size() || std::fflush(file_) != 0)
    throw core::InputError(path_, "", "cannot write the results file");
  done_[case_index] = lines;
}

}  // namespace wg::grasp_bench
