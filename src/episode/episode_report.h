// The JSON report of a run (`wrenchgrasp run --report`): outcome, behaviours with their times,
// perception against the truth, the grasp set and the chosen grasp, the planner's per-grasp
// outcomes, the plan, the tactile verification and the physics verdict.
#pragma once

#include <nlohmann/json.hpp>

#include "episode/episode.h"

namespace wg::episode {

nlohmann::json EpisodeReportJson(const EpisodeResult& result);

}  // namespace wg::episode
