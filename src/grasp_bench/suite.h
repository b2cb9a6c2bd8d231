// A grasp benchmark suite (`bench grasps SUITE`): which objects, which tasks, how many grasps,
// which seed. The cases are scenario variants (src/variants) of a base scenario, so objects and
// tasks follow the documented ranges of `scenarios vary`: for each task family, `tasks_per_family`
// tasks of each of `objects` cuboids. Object k is the same cuboid in every family (variants draw
// an object from (seed, k) alone); its pose on the table and the task are drawn per case.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/scenario.h"
#include "variants/variants.h"

namespace wg::grasp_bench {

struct Suite {
  std::string file;  // where it was loaded from
  std::string name;
  std::string base;  // the base scenario, resolved
  variants::ObjectMode object_mode = variants::ObjectMode::kNew;
  int objects = 2;
  std::vector<std::string> families = variants::DefaultFamilies();
  int tasks_per_family = 1;
  int sample_grasps = 8;  // feasible grasps trialed per case beside the strategies' choices
  int verify_trials = 6;  // task-verified: at most this many of the agent's trials per case
  bool shake = true;      // DexGraspBench's 6-direction test of each strategy's choice
  uint64_t seed = 1;
};

// Throws core::InputError naming the file, key and value.
Suite LoadSuite(const std::string& path);
// What identifies a suite's results (every field but `file`): a results folder belongs to one.
nlohmann::json SuiteJson(const Suite& suite);

struct Case {
  int index = 0;     // position in the suite's case order
  std::string name;  // the variant's name, <family>_<NNNN>
  std::string family;
  int object_index = 0;
  core::Scenario scenario;  // the variant: its task object (with X_WO) and task
};

// The suite's cases: family by family (the suite's order), within a family object after object
// for each task. Deterministic per suite.
std::vector<Case> SuiteCases(const Suite& suite);

}  // namespace wg::grasp_bench
