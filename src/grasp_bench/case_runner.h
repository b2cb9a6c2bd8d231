// One case of the physics benchmark: the feasible grasps of the case's object at its pose on the
// table, every predictor for each, the strategies' choices, the benchmark trials of the chosen
// grasps and of a seeded sample, and the shake test of the chosen ones. Its lines go to the
// results file (results_log.h); the case depends only on the suite, the case and the grasp set.
#pragma once

#include <vector>

#include "grasp/grasp.h"
#include "grasp_bench/results_log.h"
#include "grasp_bench/suite.h"
#include "sim/bench_trial.h"

namespace wg::grasp_bench {

CaseLines RunCase(const Suite& suite, const Case& c, const std::vector<grasp::GraspRecord>& grasps);

// The benchmark trial of one grasp of a case as RunCase runs it (for videos of chosen trials).
sim::BenchTrialSpec BenchSpecOf(const Case& c, const grasp::GraspRecord& g);
// The trial parameters, the same for every case: the agent's hand-only trial's
// (episode::SimGraspTrialRunner).
sim::BenchTrialParams TrialParams();

}  // namespace wg::grasp_bench
