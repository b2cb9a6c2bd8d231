// The task-oriented selection of the paper (IV-C) on a grasp set G, the one path from G to G_best:
//   G_ev = EW(G, W): M_g = min over the task wrenches W of WQ_g for every grasp g of G;
//   M_best = the largest M of the grasps that can be executed at all;
//   G_best = {g executable : M_g >= gamma M_best}, best M first.
// A grasp that cannot be executed (its hand inside the workcell, out of the arm's reach) keeps
// its M in G_ev but takes no part in the selection, so it cannot set M_best (an extension of the
// paper, whose planner discards such grasps only after the selection).
//
// Grasps read with deferred planes (grasp_database.h, PlaneLoading::kDeferred) are evaluated only
// when they can matter: an upper bound on M from the contacts alone (quality_bound.h) rules out
// the executable grasps that cannot reach gamma M_best, and only the others have their planes
// loaded and their M evaluated, best bound first. G_best, M_best and the M of every grasp of
// G_best are exactly those of evaluating every grasp; on the shipped boxes' sets the bound rules
// out 80-99 % of the grasps.
#pragma once

#include <functional>
#include <vector>

#include "core/status.h"
#include "grasp/grasp.h"
#include "grasp/wrench_space.h"

namespace wg::grasp {

struct TaskSelection {
  // G_ev: M of every grasp of G, executable or not, whose planes were loaded on entry; of a grasp
  // read with deferred planes only when it was evaluated, NaN otherwise (it cannot be executed,
  // or its bound is below gamma M_best). EvaluateRemaining fills in the NaNs.
  std::vector<double> M;
  std::vector<core::Status> feasible;  // per grasp of G: can it be executed, and if not why
  double M_best = 0;                   // the largest M of the executable grasps
  std::vector<int> G_best;             // indices into G, best M first (ties: lower index first)
  // Fails when G is empty, when no grasp can be executed, or when no executable grasp resists the
  // task wrenches (M_best = 0); G_best is then empty.
  core::Status status;
};

// Whether each grasp of G can be executed at all: one status per grasp, in G's order.
using FeasibilityCheck = std::function<std::vector<core::Status>(const std::vector<GraspRecord>&)>;

// The check for selection without a workcell: every grasp can be executed.
std::vector<core::Status> EveryGraspFeasible(const std::vector<GraspRecord>& G);

// Precondition: 0 < gamma <= 1, else std::invalid_argument. `feasibility` must return one status
// per grasp of G (a broken invariant: aborts otherwise); an empty check means every grasp can be
// executed.
// Loads the deferred planes of the grasps it evaluates (LoadDeferredPlanes: throws
// core::InputError for a corrupt stored hull).
TaskSelection SelectForTask(std::vector<GraspRecord>& G, const WrenchMatrix& W, double gamma,
                            const FeasibilityCheck& feasibility);
// The same for a set whose planes are all loaded, which it does not change (a broken invariant,
// it aborts, when one is deferred); M is then the whole G_ev.
TaskSelection SelectForTask(const std::vector<GraspRecord>& G, const WrenchMatrix& W, double gamma,
                            const FeasibilityCheck& feasibility);

// The grasps whose M was evaluated: those not NaN in M.
int EvaluatedCount(const std::vector<double>& M);

// Evaluates M for every grasp of G whose M is NaN (loading its planes), so that M is the whole
// G_ev: for a caller that ranks grasps outside G_best (the agent's fallback).
// Precondition: M has one entry per grasp of G.
void EvaluateRemaining(std::vector<GraspRecord>& G, const WrenchMatrix& W, std::vector<double>& M);

}  // namespace wg::grasp
