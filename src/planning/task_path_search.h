// The search CheckTaskPath falls back on when its greedy walk fails: the same samples, every IK
// solution at each (the free joint on a grid of TaskPathOptions::search_free_step, every branch),
// and a shortest path through them from the start configuration, where consecutive samples may
// differ by at most max_joint_jump per joint and by the joint speed limits. Its cost is the sum
// of ||dq||^2 plus search_ik_cost_weight times each configuration's IK cost, so that of the
// continuous paths it takes a smooth one clear of limits and of the wrist singularity.
//
// Collisions are checked lazily, on the path found: at a colliding sample every configuration the
// search reached is checked and the colliding ones are removed, and the search is repeated (at
// most search_max_repairs times). Exhaustive over the grid, so "no path" here means that no
// motion through these samples within the jump bound exists at that resolution.
#pragma once

#include "planning/task_path.h"

namespace wg::planning {

// Precondition: `check(q_start)` passed. The result has q (start included, one per sample) and
// q_end and s_r (the configuration at each segment's last sample; CheckTaskPath sets the poses
// and times), or a failure naming the first sample no continuous motion reaches, or the sample
// whose every reachable configuration collides, with the last collision.
TaskPathResult SearchTaskPath(const LwrIk& ik, const core::Pose& X_WB, const core::Vector7& v_max,
                              const core::Vector7& q_start, const TaskPathSamples& samples,
                              const ConfigurationCheck& check, const TaskPathOptions& options);

}  // namespace wg::planning
