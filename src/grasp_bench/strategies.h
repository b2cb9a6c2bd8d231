// Grasp selection strategies of the physics benchmark, each choosing one grasp of a case's
// feasible set (pure; candidates in grasp-id order, ties go to the lower id):
//   task           the paper's rule: G_best = {M >= gamma M_best} (grasp/selection.h), then the
//                  lowest IK cost; the hand-only benchmark models no arm, so the best M of G_best
//   task-verified  G_best in order of M, each re-simulated with the agent's own hand-only task
//                  trial (sim/task_trial.h, closing on the free object as the agent will) until
//                  one passes, at most `verify_trials`; none passing: the best trial margin
//   epsilon        the largest Ferrari-Canny epsilon
//   volume         the largest GWS volume
//   random         uniform over the feasible set, seeded per case
//   first          the lowest grasp id (the generator's order)
//   oracle         the best measured k* among the grasps trialed (then held, then the lower id)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace wg::grasp_bench {

const std::vector<std::string>& StrategyNames();

struct Candidate {
  int64_t grasp_id = 0;
  int face = 0;
  double M = 0, epsilon = 0, volume = 0;
  double squeeze = 0;    // [N] total stored normal force
  double k_l1 = 0;       // M x squeeze: the L1 GWS's predicted multiplier
  double k_preload = 0;  // grasp/preload_quality.h, each contact bounded by its stored force
  double k_fingers = 0;  // the same LP, one budget per finger (case_runner.cc)
};

// The indices (into `c`) chosen by task, epsilon, volume, random and first; -1 for an empty set.
struct StaticChoices {
  int task = -1, epsilon = -1, volume = -1, random = -1, first = -1;
};
// `g_best`: indices into `c` of G_best, best M first, from grasp::SelectForTask (the one path
// from G to G_best); task takes its first, or the first candidate when G_best is empty.
StaticChoices ChooseStatic(const std::vector<Candidate>& c, const std::vector<int>& g_best,
                           uint64_t case_seed);

// `k` distinct indices of 0..n-1 (all of them when k >= n), sorted; deterministic per seed.
std::vector<int> SampleIndices(int n, int k, uint64_t seed);

// A case's seed from the suite's seed and the case name (FNV-1a, then SplitMix64).
uint64_t CaseSeed(uint64_t suite_seed, const std::string& case_name);

// A uniform integer in [0, n) from a 64-bit draw (Lemire's multiply-shift, no modulo bias worth
// mentioning for n << 2^32), so that results do not depend on the standard library.
int UniformIndex(uint64_t draw, int n);

}  // namespace wg::grasp_bench
