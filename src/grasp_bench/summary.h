// The summary of a physics benchmark's results (summary.json) and its plots (PNG, src/plot):
//  - per strategy, per task family and over all: the chosen grasps' task success by the run's
//    criterion and by DexGraspBench's, with 95 % Wilson intervals, the shake test's success and
//    the median measured k*; task-verified's compute (its trials' wall and simulated seconds);
//  - per predictor (M, epsilon, volume, k_l1 = M x squeeze, k_preload) over every trial:
//    Spearman's rho and Kendall's tau-b against the measured k*, and the ROC AUC for task
//    success, each with a 95 % percentile-bootstrap interval (1000 resamples, seed 1);
//  - the protocol's counts: trials, unstable after release, fingers without contact, simulated
//    seconds per trial and trials per second per core (trials / their summed wall time).
// Everything but keys starting with "wall_seconds" and the rates made from them depends only on
// the results.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "grasp_bench/results_log.h"

namespace wg::grasp_bench {

const std::vector<std::string>& PredictorNames();

nlohmann::json SummariseResults(const std::map<int, CaseLines>& cases, const nlohmann::json& suite);

// OUT/strategies.png (success per strategy and family), OUT/predictors.png (predicted against
// measured k*, log axes, and the ROC curves).
void DrawResults(const std::map<int, CaseLines>& cases, const nlohmann::json& summary,
                 const std::string& out);

// The lines with every key that starts with "wall_seconds" removed, at any depth.
CaseLines StripTimings(const CaseLines& lines);

}  // namespace wg::grasp_bench
