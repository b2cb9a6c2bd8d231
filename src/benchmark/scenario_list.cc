#include "benchmark/scenario_list.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/error.h"

namespace wg::benchmark {
namespace {

namespace fs = std::filesystem;

bool IsScenarioFile(const fs::path& p) {
  const std::string name = p.filename().string();
  return p.extension() == ".yaml" && name.find(".plan.") == std::string::npos;
}

struct IndexEntry {
  std::string family, expected;
};

// file name -> (family, expected) of a folder's variants.json; empty when there is none.
std::map<std::string, IndexEntry> ReadIndex(const fs::path& dir) {
  std::map<std::string, IndexEntry> out;
  const fs::path path = dir / "variants.json";
  if (!fs::exists(path)) return out;
  std::ifstream in(path);
  nlohmann::json j;
  try {
    in >> j;
    for (const auto& v : j.at("variants"))
      out[v.at("file").get<std::string>()] = {v.at("family").get<std::string>(),
                                              v.at("expected").get<std::string>()};
  } catch (const nlohmann::json::exception& e) {
    throw core::InputError(path.string(), "variants", e.what());
  }
  return out;
}

BenchScenario Load(const fs::path& file,
                   std::map<std::string, std::map<std::string, IndexEntry>>& indices) {
  BenchScenario b;
  b.path = file.string();
  b.scenario = core::LoadScenario(b.path);
  if (!b.scenario.task) throw core::InputError(b.path, "task", "a benchmark scenario needs a task");
  const std::string dir = file.parent_path().string();
  if (!indices.count(dir)) indices[dir] = ReadIndex(file.parent_path());
  const auto& index = indices[dir];
  const auto it = index.find(file.filename().string());
  if (it != index.end()) {
    b.family = it->second.family;
    b.expected = it->second.expected;
  } else {
    b.family = FamilyOf(*b.scenario.task);
    b.expected = b.scenario.expect ? b.scenario.expect->outcome : "";
  }
  return b;
}

}  // namespace

std::string FamilyOf(const core::TaskSpec& task) {
  for (const core::TaskPoseSpec& p : task.poses) {
    if (p.angle_deg == 0) continue;
    for (int axis = 0; axis < 3; ++axis)
      if (p.axis.isApprox(Eigen::Vector3d::Unit(axis), 1e-9) ||
          p.axis.isApprox(-Eigen::Vector3d::Unit(axis), 1e-9))
        return std::string("rotate_") + char('x' + axis);
    return "rotate";
  }
  for (const core::TaskWrenchSpec& w : task.wrenches)
    if (!w.gravity && !w.wrench.isZero()) return "push";
  for (const core::TaskPoseSpec& p : task.poses)
    if (!p.translate.head<2>().isZero()) return "carry";
  return "lift";
}

std::vector<BenchScenario> ListScenarios(const std::vector<std::string>& inputs) {
  std::vector<fs::path> files;
  for (const std::string& in : inputs) {
    if (fs::is_directory(in)) {
      std::vector<fs::path> found;
      for (const auto& e : fs::directory_iterator(in))
        if (e.is_regular_file() && IsScenarioFile(e.path())) found.push_back(e.path());
      if (found.empty()) throw core::InputError(in, "", "the folder holds no scenario (*.yaml)");
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::is_regular_file(in)) {
      files.push_back(in);
    } else {
      throw core::InputError(in, "", "no such scenario file or folder");
    }
  }
  std::map<std::string, std::map<std::string, IndexEntry>> indices;
  std::vector<BenchScenario> out;
  for (const fs::path& f : files) out.push_back(Load(f, indices));
  std::sort(out.begin(), out.end(), [](const BenchScenario& a, const BenchScenario& b) {
    return a.scenario.name < b.scenario.name;
  });
  for (size_t i = 1; i < out.size(); ++i)
    if (out[i].scenario.name == out[i - 1].scenario.name)
      throw core::InputError(out[i].path, "name",
                             "scenario name '" + out[i].scenario.name + "' is also the name of " +
                                 out[i - 1].path + " (each run's report is named after it)");
  return out;
}

std::vector<int> ShardIndices(int count, const Shard& shard) {
  std::vector<int> out;
  for (int k = shard.index - 1; k < count; k += shard.count) out.push_back(k);
  return out;
}

Shard ParseShard(const std::string& text) {
  const auto bad = [&] {
    return core::InputError("--shard", "", "'" + text + "' is not i/n with 1 <= i <= n (e.g. 2/4)");
  };
  const size_t slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == text.size()) throw bad();
  const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
  const auto digits = [](const std::string& s) {
    return s.size() <= 6 &&
           std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (!digits(a) || !digits(b)) throw bad();
  const Shard s{std::stoi(a), std::stoi(b)};
  if (s.index < 1 || s.count < 1 || s.index > s.count || s.count > 100000) throw bad();
  return s;
}

}  // namespace wg::benchmark
