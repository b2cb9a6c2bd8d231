// `bench agree SUITE --results DIR --out OUT`: does the hand-only benchmark trial predict what the
// whole agent does with the same grasp? For `pairs` trials of a finished `bench grasps` folder
// (half that held the task, half that did not, evenly spread over the results in case order), the
// case is written as a scenario (OUT/scenarios/CASE.yaml) and the whole agent runs it with only
// that grasp (`run --grasp-id`, no hand-only trial), as child processes. A pair is comparable when
// the agent carried the object through the task (outcome success, or a failure in B_tkex with the
// object grasped: not out of reach, not a missed grasp, not stopped by the verification); the
// agreement is the share of comparable pairs where the run's physics verdict `held` equals the
// trial's `held_run`. OUT/agreement.json lists every pair. Deterministic for a results folder.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace wg::grasp_bench {

struct AgreementOptions {
  std::string suite, results, out, grasp_db_dir, binary;
  int pairs = 30;
  int jobs = 1;
};

// Throws core::InputError for a suite or results folder that do not match or lack trials.
nlohmann::json MeasureAgreement(const AgreementOptions& options);

}  // namespace wg::grasp_bench
