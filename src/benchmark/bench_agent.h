// `wrenchgrasp bench agent`: the agent run on every scenario of a list, each as a child process of
// the wrenchgrasp binary, N at a time, sharing one folder of grasp databases, then summarised.
//  1. The pre-pass makes the missing grasp sets in this process, one object at a time with `jobs`
//     threads, so that parallel runs only read the databases and no SQLite file ever has two
//     writers.
//  2. Each scenario without a report runs as `BINARY run SCEN --report OUT/reports/NAME.json
//     --grasp-db-dir D`, its output in OUT/logs/NAME.log. A child that ends otherwise than with
//     exit 0 or 1 (2 bad input, 3 simulation error, a signal) gets an error record in place of its
//     report (outcome "error", exit_code, signal, reason), so it counts in the summary and is not
//     run again on resume.
//  3. OUT/summary.json and OUT/summary.png over the reports of the whole list, written only when
//     every scenario of the list has one (a shard that ran alone leaves it to the last one).
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "benchmark/scenario_list.h"
#include "sim/grasp_generator.h"

namespace wg::benchmark {

struct BenchAgentOptions {
  std::vector<std::string> inputs;  // scenario files and folders
  std::string out;
  std::string grasp_db_dir;  // empty: OUT/grasps
  int jobs = 1;              // children at a time, and threads of grasp generation
  Shard shard;
  bool generate_only = false, summarise_only = false;
  std::string binary;  // the wrenchgrasp binary the children run
  // A progress callback for the generation of one grasp set (label: which set); may be empty.
  std::function<sim::ProgressFn(const std::string& label)> generation_progress;
  // After each finished run: runs done and to do in this call, seconds since the runs started.
  std::function<void(int done, int total, double elapsed, const std::string& name)> run_progress;
};

struct BenchAgentResult {
  int scenarios = 0;     // in the whole list
  int selected = 0;      // in this shard
  int already_done = 0;  // of the selection, with a report before this call (resumed)
  int ran = 0;           // children started
  int errors = 0;        // children that ended otherwise than with exit 0 or 1 (error records)
  int stopped = 0;       // children stopped from outside: no report, to run again
  int grasp_sets = 0;    // distinct grasp sets of the pre-pass (of this shard)
  int grasp_sets_generated = 0;
  std::vector<std::string> missing_reports;  // scenarios of the whole list still without a report
  bool summary_written = false;
  nlohmann::json summary;  // when written
};

// Throws core::InputError for bad input (and, with summarise_only, when reports are missing,
// naming every such scenario); std::runtime_error when a grasp set cannot be made or a child
// cannot be started.
BenchAgentResult BenchAgent(const BenchAgentOptions& options);

// The distinct grasp databases of the task objects of `scenarios` in `db_dir`, sorted by path,
// each with the first scenario's object that needs it.
struct GraspSetNeed {
  std::string path;
  core::ObjectSpec object;
};
std::vector<GraspSetNeed> GraspSetsOf(const std::vector<BenchScenario>& scenarios,
                                      const std::string& db_dir);

// Where a scenario's report is.
std::string ReportPath(const std::string& out, const std::string& scenario_name);

}  // namespace wg::benchmark
