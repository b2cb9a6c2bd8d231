// `bench grasps --videos K`: videos of the K most surprising trials, so that a user sees what the
// measure missed. Surprise is judged against M, the paper's measure: trials that did not hold the
// task taken in order of decreasing M (predicted strong, measured weak) and trials that held taken
// in order of increasing M (the reverse), alternately. Each is simulated again, identically, with
// render/hand_trial_video.h recording it: OUT/videos/CASE_grasp_ID.mp4.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "grasp/grasp.h"
#include "grasp_bench/results_log.h"
#include "grasp_bench/suite.h"

namespace wg::grasp_bench {

// The chosen trial lines, most surprising first.
std::vector<nlohmann::json> SurprisingTrials(const std::map<int, CaseLines>& cases, int k);

// Records each trial's video; `grasp_of(case, id)` gives the grasp. Returns the files written.
std::vector<std::string> RecordTrialVideos(
    const std::vector<nlohmann::json>& trials, const std::vector<Case>& cases,
    const std::function<const grasp::GraspRecord&(const Case&, int64_t)>& grasp_of,
    const std::string& out);

}  // namespace wg::grasp_bench
