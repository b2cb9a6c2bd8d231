#include "grasp/task_selection.h"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "grasp/quality.h"
#include "grasp/selection.h"

namespace wg::grasp {
namespace {

std::vector<double> TaskQualities(const std::vector<GraspRecord>& G, const WrenchMatrix& W) {
  if (G.empty()) return {};
  std::vector<const WrenchSpace*> spaces;
  for (const GraspRecord& g : G) spaces.push_back(&g.gws);
  const Eigen::VectorXd M = GwsBatch(spaces).MinQuality(W);
  return std::vector<double>(M.data(), M.data() + M.size());
}

// "none of the N grasps can be executed here (e.g. <the first reason>)", or ok when one can.
core::Status AnyFeasible(const std::vector<core::Status>& feasible) {
  for (const core::Status& f : feasible)
    if (f.ok) return core::Status::Ok();
  const std::string example = feasible.empty() ? std::string() : feasible.front().reason;
  return core::Status::Fail("none of the " + std::to_string(feasible.size()) +
                            " grasps can be executed here (e.g. " + example + ")");
}

}  // namespace

std::vector<core::Status> EveryGraspFeasible(const std::vector<GraspRecord>& G) {
  return std::vector<core::Status>(G.size());
}

TaskSelection SelectForTask(const std::vector<GraspRecord>& G, const WrenchMatrix& W, double gamma,
                            const FeasibilityCheck& feasibility) {
  TaskSelection out;
  out.M = TaskQualities(G, W);
  out.feasible = feasibility ? feasibility(G) : EveryGraspFeasible(G);
  if (out.feasible.size() != G.size()) {
    std::fprintf(stderr, "SelectForTask: %zu feasibility statuses for %zu grasps\n",
                 out.feasible.size(), G.size());
    std::abort();
  }
  // an executable grasp competes with its M, the others with 0, which never sets M_best
  std::vector<double> M_selectable = out.M;
  for (size_t i = 0; i < G.size(); ++i)
    if (!out.feasible[i].ok) M_selectable[i] = 0;
  const Selection selection = SelectGrasps(M_selectable, gamma);
  out.M_best = selection.m_best;
  if (!G.empty()) out.status = AnyFeasible(out.feasible);
  if (out.status.ok && !selection.status.ok)
    out.status = core::Status::Fail("task-oriented selection: " + selection.status.reason);
  if (out.status.ok) out.G_best = selection.indices;
  return out;
}

}  // namespace wg::grasp
