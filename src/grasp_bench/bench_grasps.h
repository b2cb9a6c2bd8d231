// `wrenchgrasp bench grasps SUITE --out DIR` and `bench merge DIR... --out DIR`: the physics
// benchmark of grasp measures and selection strategies (README "What the physics says").
//  1. OUT/suite.json records the suite; a folder holds the results of one suite and one shard
//     (another suite or shard there is an error, so results never mix).
//  2. The grasp sets of the selected cases' objects are made first (one object at a time, --jobs
//     threads; shared folder --grasp-db-dir), then the cases run on --jobs threads, each case
//     whole (case_runner.h), appended to OUT/results.partial.jsonl (results_log.h); a case already
//     there is not run again (resume after a kill).
//  3. When every selected case is in: OUT/results.jsonl (sorted), OUT/summary.json and the plots
//     (summary.h). Shard i/n takes the cases with index = i-1 mod n; `bench merge` of all shards'
//     folders writes the same results.jsonl and summary as one process would.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "benchmark/scenario_list.h"
#include "sim/grasp_generator.h"

namespace wg::grasp_bench {

struct BenchGraspsOptions {
  std::string suite;
  std::string out;
  std::string grasp_db_dir;  // empty: OUT/grasps
  int jobs = 1;
  int videos = 0;  // videos of the most surprising trials (videos.h)
  benchmark::Shard shard;
  std::function<sim::ProgressFn(const std::string& label)> generation_progress;
  std::function<void(int done, int total, double elapsed, const std::string& name)> progress;
};

struct BenchGraspsResult {
  int cases = 0, selected = 0, already_done = 0, ran = 0;
  int grasp_sets = 0, grasp_sets_generated = 0;
  nlohmann::json summary;
  std::vector<std::string> videos;
};

// Throws core::InputError for a bad suite or a folder of another suite/shard; std::runtime_error
// when a grasp set cannot be made; sim::SimulationError from a diverging trial.
BenchGraspsResult BenchGrasps(const BenchGraspsOptions& options);

// Throws core::InputError when the folders are of different suites, lack results, hold a case
// twice with different results, or miss cases of the suite (naming them).
nlohmann::json MergeResults(const std::vector<std::string>& dirs, const std::string& out);

}  // namespace wg::grasp_bench
