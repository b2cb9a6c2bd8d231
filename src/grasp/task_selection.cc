#include "grasp/task_selection.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <numeric>
#include <string>

#include "grasp/grasp_database.h"
#include "grasp/quality.h"
#include "grasp/quality_bound.h"
#include "grasp/selection.h"

namespace wg::grasp {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A bound rules a grasp out only when it is below gamma M_best by this fraction: the stored
// planes differ from the hull of the contacts' points by round-off (1e-12, hull_blob.h) and the
// ray test counts faces through the origin within 1e-9 (quality.h).
constexpr double kBoundMargin = 1e-6;
// Grasps evaluated together: their planes are loaded on every core, and M_best rises in steps
// of this many, ruling out more of the rest.
constexpr std::size_t kEvaluateBatch = 16;

// Loads the deferred planes of the grasps G[i], i in its argument.
using PlaneLoader = std::function<void(const std::vector<int>&)>;

// M[i] = M of G[i] for every i of `which`, loading deferred planes first.
void Evaluate(const std::vector<GraspRecord>& G, const std::vector<int>& which,
              const WrenchMatrix& W, const PlaneLoader& load, std::vector<double>& M) {
  if (which.empty()) return;
  load(which);
  std::vector<const WrenchSpace*> spaces;
  for (int i : which) spaces.push_back(&G[i].gws);
  const Eigen::VectorXd m = GwsBatch(spaces).MinQuality(W);
  for (std::size_t k = 0; k < which.size(); ++k) M[which[k]] = m(k);
}

double BestExecutable(const std::vector<double>& M, const std::vector<core::Status>& feasible) {
  double best = 0;
  for (std::size_t i = 0; i < M.size(); ++i)
    if (feasible[i].ok && !std::isnan(M[i])) best = std::max(best, M[i]);
  return best;
}

// The executable grasps with deferred planes that can reach gamma M_best, evaluated best bound
// first; the others stay NaN.
void EvaluateWhereBoundAllows(const std::vector<GraspRecord>& G, const WrenchMatrix& W,
                              double gamma, const std::vector<core::Status>& feasible,
                              const PlaneLoader& load, std::vector<double>& M) {
  std::vector<int> deferred;
  std::vector<QualityBound> bounds;
  for (int i = 0; i < int(G.size()); ++i) {
    if (!G[i].gws.planes_deferred() || !feasible[i].ok) continue;
    deferred.push_back(i);
    bounds.emplace_back(G[i].contacts, W);
  }
  std::vector<int> order(deferred.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return bounds[a].value() > bounds[b].value(); });
  double best = BestExecutable(M, feasible);
  std::vector<int> batch;
  const auto flush = [&] {
    Evaluate(G, batch, W, load, M);
    for (int i : batch) best = std::max(best, M[i]);
    batch.clear();
  };
  for (int k : order) {
    const double threshold = gamma * best;
    // sorted by the first bound: once one is below, every later one is
    if (bounds[k].value() * (1 + kBoundMargin) < threshold) break;
    if (bounds[k].TightenBelow(threshold / (1 + kBoundMargin)) * (1 + kBoundMargin) < threshold)
      continue;
    batch.push_back(deferred[k]);
    if (batch.size() >= kEvaluateBatch) flush();
  }
  flush();
}

// "none of the N grasps can be executed here (e.g. <the first reason>)", or ok when one can.
core::Status AnyFeasible(const std::vector<core::Status>& feasible) {
  for (const core::Status& f : feasible)
    if (f.ok) return core::Status::Ok();
  const std::string example = feasible.empty() ? std::string() : feasible.front().reason;
  return core::Status::Fail("none of the " + std::to_string(feasible.size()) +
                            " grasps can be executed here (e.g. " + example + ")");
}

TaskSelection Select(const std::vector<GraspRecord>& G, const WrenchMatrix& W, double gamma,
                     const FeasibilityCheck& feasibility, const PlaneLoader& load) {
  TaskSelection out;
  out.feasible = feasibility ? feasibility(G) : EveryGraspFeasible(G);
  if (out.feasible.size() != G.size()) {
    std::fprintf(stderr, "SelectForTask: %zu feasibility statuses for %zu grasps\n",
                 out.feasible.size(), G.size());
    std::abort();
  }
  out.M.assign(G.size(), kNaN);
  std::vector<int> loaded;
  for (int i = 0; i < int(G.size()); ++i)
    if (!G[i].gws.planes_deferred()) loaded.push_back(i);
  Evaluate(G, loaded, W, load, out.M);
  EvaluateWhereBoundAllows(G, W, gamma, out.feasible, load, out.M);
  // an executable grasp competes with its M, the others with 0, which never sets M_best; a grasp
  // not evaluated is below gamma M_best, so 0 changes nothing either
  std::vector<double> M_selectable(G.size(), 0);
  for (size_t i = 0; i < G.size(); ++i)
    if (out.feasible[i].ok && !std::isnan(out.M[i])) M_selectable[i] = out.M[i];
  const Selection selection = SelectGrasps(M_selectable, gamma);
  out.M_best = selection.m_best;
  if (!G.empty()) out.status = AnyFeasible(out.feasible);
  if (out.status.ok && !selection.status.ok)
    out.status = core::Status::Fail("task-oriented selection: " + selection.status.reason);
  if (out.status.ok) out.G_best = selection.indices;
  return out;
}

}  // namespace

std::vector<core::Status> EveryGraspFeasible(const std::vector<GraspRecord>& G) {
  return std::vector<core::Status>(G.size());
}

TaskSelection SelectForTask(std::vector<GraspRecord>& G, const WrenchMatrix& W, double gamma,
                            const FeasibilityCheck& feasibility) {
  return Select(G, W, gamma, feasibility,
                [&](const std::vector<int>& which) { LoadDeferredPlanes(G, which); });
}

TaskSelection SelectForTask(const std::vector<GraspRecord>& G, const WrenchMatrix& W, double gamma,
                            const FeasibilityCheck& feasibility) {
  for (const GraspRecord& g : G) {
    if (!g.gws.planes_deferred()) continue;
    std::fprintf(stderr, "SelectForTask: grasp %lld of a const set has deferred planes\n",
                 static_cast<long long>(g.id));
    std::abort();
  }
  return Select(G, W, gamma, feasibility, [](const std::vector<int>&) {});
}

int EvaluatedCount(const std::vector<double>& M) {
  return int(std::count_if(M.begin(), M.end(), [](double m) { return !std::isnan(m); }));
}

void EvaluateRemaining(std::vector<GraspRecord>& G, const WrenchMatrix& W, std::vector<double>& M) {
  if (M.size() != G.size()) {
    std::fprintf(stderr, "EvaluateRemaining: %zu values of M for %zu grasps\n", M.size(), G.size());
    std::abort();
  }
  std::vector<int> missing;
  for (int i = 0; i < int(G.size()); ++i)
    if (std::isnan(M[i])) missing.push_back(i);
  Evaluate(
      G, missing, W, [&](const std::vector<int>& which) { LoadDeferredPlanes(G, which); }, M);
}

}  // namespace wg::grasp
