// The summary of a benchmark of the agent (`bench agent`): per task family the runs, successes,
// the success rate with its 95 % Wilson interval, failure classes by behaviour and by normalised
// reason, wall time per run, the confusion matrix of the agent's outcome against the physics
// verdict `held`, and per expected outcome whether the runs matched. Computed from the reports
// alone, so it is the same whatever order, --jobs or sharding produced them; every wall-time field
// is named wall_seconds* so that comparisons can leave timings aside.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "benchmark/scenario_list.h"

namespace wg::benchmark {

// One scenario and what its run left: the `run` report (exit 0 or 1), or the record the runner
// writes in its place when the child ended otherwise (outcome "error", exit_code, signal, reason).
struct RunRecord {
  BenchScenario scenario;
  nlohmann::json report;
};

// The reason with every number replaced by '#' ("segment 0, sample 6/17" -> "segment #, sample
// #/#"); digits inside names ("F1", "B_grver2", "box-53a1c") stay. A parenthesised detail of
// more than 80 characters (B_plan's list of why each grasp failed) becomes "(...)".
std::string NormaliseReason(const std::string& reason);

// The summary document (summary.json). Records may come in any order.
nlohmann::json Summarise(const std::vector<RunRecord>& records);

// Draws summary.png from a summary document: the success rate per family with the Wilson
// intervals, and the confusion matrix with the failure classes by behaviour.
void DrawSummary(const nlohmann::json& summary, const std::string& png_path);

}  // namespace wg::benchmark
