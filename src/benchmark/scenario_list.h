// The scenarios of a benchmark (`bench agent DIR_OR_SCENARIO...`): every *.yaml of each folder
// (plan files, *.plan.yaml, left out) and every file named, loaded and validated, sorted by
// scenario name, each with its task family and expected outcome; and the shard selection.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/scenario.h"

namespace wg::benchmark {

struct BenchScenario {
  std::string path;
  core::Scenario scenario;
  std::string family;    // from the folder's variants.json when it lists the file, else FamilyOf
  std::string expected;  // "success", "failure" or "" (none): variants.json, else expect.outcome
};

// A rotation about world x, y or z -> rotate_x, rotate_y, rotate_z, about another axis -> rotate;
// else a wrench other than gravity -> push; else a move across (a pose translated horizontally)
// -> carry; else lift.
std::string FamilyOf(const core::TaskSpec& task);

// Throws core::InputError for a path that is neither a folder nor a file, a folder without
// scenarios, a scenario without a task, or two scenarios of the same name (their reports would
// collide), naming the files.
std::vector<BenchScenario> ListScenarios(const std::vector<std::string>& inputs);

// --shard i/n (1-based i): the indices k of 0..count-1 with k mod n = i - 1.
struct Shard {
  int index = 1, count = 1;
};
std::vector<int> ShardIndices(int count, const Shard& shard);
// "i/n" with 1 <= i <= n <= 100000; throws core::InputError("--shard", ...) otherwise.
Shard ParseShard(const std::string& text);

}  // namespace wg::benchmark
