#include "grasp_bench/case_runner.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <set>

#include "episode/run_services.h"
#include "grasp/preload_quality.h"
#include "grasp/quality.h"
#include "grasp/task_selection.h"
#include "grasp/task_wrenches.h"
#include "grasp_bench/strategies.h"
#include "sim/bench_trial.h"

namespace wg::grasp_bench {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

double Finite(double v) { return std::isfinite(v) ? v : 1e300; }

// Each finger stalls at its own motor's limit: its contacts share one budget of normal force, the
// same for every finger (kFingerForce); the palm pushes back with at most the three fingers' sum.
constexpr double kFingerForce = 10.0;  // [N] a finger's squeeze closing at the agent's current

double FingerBudgetQuality(const grasp::GraspRecord& g, const grasp::WrenchMatrix& W) {
  std::vector<int> group;
  for (const std::string& part : g.parts)
    group.push_back(part == "f1" ? 0 : part == "f2" ? 1 : part == "f3" ? 2 : 3);
  return grasp::GroupBoundedMinQuality(
      g.contacts, group, {kFingerForce, kFingerForce, kFingerForce, 3 * kFingerForce}, W);
}

Candidate Predict(const grasp::GraspRecord& g, double M, const grasp::WrenchMatrix& W) {
  Candidate c;
  c.grasp_id = g.id;
  c.face = g.candidate.face;
  c.M = Finite(M);
  c.epsilon = g.gws.epsilon;
  c.volume = g.gws.volume;
  for (const double f : g.normal_forces) c.squeeze += f;
  c.k_l1 = c.M * c.squeeze;
  c.k_preload = grasp::PreloadMinQuality(g.contacts, g.normal_forces, W);
  c.k_fingers = FingerBudgetQuality(g, W);
  return c;
}

// The distinct columns of W, weakest first for this grasp (the margin stops at the first slip).
std::vector<core::Wrench> MarginWrenches(const grasp::GraspRecord& g,
                                         const grasp::WrenchMatrix& W) {
  std::vector<std::pair<double, core::Wrench>> cols;
  for (int j = 0; j < W.cols(); ++j) {
    const core::Wrench w = W.col(j);
    const bool seen = std::any_of(cols.begin(), cols.end(), [&](const auto& c) {
      return (c.second - w).norm() <= 1e-9 * (1 + w.norm());
    });
    if (!seen) cols.emplace_back(grasp::WrenchQuality(g.gws, w), w);
  }
  std::stable_sort(cols.begin(), cols.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<core::Wrench> out;
  for (const auto& c : cols) out.push_back(c.second);
  return out;
}

sim::TaskTrialSpec TaskOf(const Case& c) {
  const core::ObjectSpec& object = *c.scenario.FindObject(c.scenario.task->object);
  return episode::TaskTrialSpecOf(*c.scenario.task, object, object.X_WO);
}

json ClosedJson(const sim::ClosedGrasp& c) {
  return {{"stalled", c.stalled},
          {"contacts", c.contacts},
          {"normal_force", c.normal_force},
          {"finger_missing", c.finger_missing},
          {"unstable", c.unstable},
          {"release_drift_m", c.release_drift_m},
          {"release_drift_deg", c.release_drift_deg}};
}

json TrialJson(const sim::BenchTrialResult& r) {
  return {{"closed", ClosedJson(r.closed)},
          {"held_run", r.held_run},
          {"held_dex", r.held_dex},
          {"drift_m", r.drift_m},
          {"drift_deg", r.drift_deg},
          {"k_star", r.k_star},
          {"k_per_wrench", r.k_per_wrench},
          {"reason", r.reason},
          {"simulated_seconds", r.simulated_seconds},
          {"wall_seconds", r.wall_seconds}};
}

json ShakeJson(const sim::ShakeResult& r) {
  return {{"closed", ClosedJson(r.closed)},
          {"held_dex", r.held_dex},
          {"held_run", r.held_run},
          {"drift_m", r.drift_m},
          {"drift_deg", r.drift_deg},
          {"lost_along", r.lost_along},
          {"simulated_seconds", r.simulated_seconds},
          {"wall_seconds", r.wall_seconds}};
}

json PredictorsJson(const Candidate& c) {
  return {{"M", c.M},
          {"epsilon", c.epsilon},
          {"volume", c.volume},
          {"squeeze", c.squeeze},
          {"k_l1", c.k_l1},
          {"k_preload", c.k_preload},
          {"k_fingers", c.k_fingers}};
}

json ObjectJson(const core::ObjectSpec& o) {
  return {{"name", o.name},
          {"size", {o.size.x(), o.size.y(), o.size.z()}},
          {"mass", o.mass},
          {"friction", o.friction}};
}

// task-verified: the agent's trial on G_best in order of M; returns the chosen index.
int VerifyTask(const Case& c, const sim::TaskTrialSpec& task, const std::vector<int>& order,
               const std::vector<const grasp::GraspRecord*>& feasible, const grasp::WrenchMatrix& W,
               int max_trials, json& cost) {
  episode::SimGraspTrialRunner runner;
  int best = order.empty() ? 0 : order.front(), tried = 0;
  double best_k = -1, wall = 0, simulated = 0;
  for (const int i : order) {
    if (tried == max_trials) break;
    const grasp::GraspRecord& g = *feasible[i];
    const std::vector<core::Wrench> margin = MarginWrenches(g, W);
    const agent::TrialVerdict v =
        runner.Trial(task.object, task.object.X_WO, *c.scenario.task, g,
                     margin.empty() ? core::Wrench::Zero() : margin.front());
    ++tried;
    wall += v.wall_seconds;
    simulated += v.simulated_seconds;
    if (v.passed) {
      best = i;
      break;
    }
    if (v.k_star > best_k) best_k = v.k_star, best = i;
  }
  cost = {{"trials", tried}, {"simulated_seconds", simulated}, {"wall_seconds", wall}};
  return best;
}

}  // namespace

sim::BenchTrialSpec BenchSpecOf(const Case& c, const grasp::GraspRecord& g) {
  sim::BenchTrialSpec spec;
  spec.task = TaskOf(c);
  const grasp::WrenchMatrix W =
      grasp::ScenarioTaskWrenches(*c.scenario.task, spec.task.object.mass, spec.task.object.X_WO);
  spec.margin_wrenches_O = MarginWrenches(g, W);
  return spec;
}

sim::BenchTrialParams TrialParams() {
  sim::BenchTrialParams params;
  params.task = episode::SimGraspTrialRunner().params();
  return params;
}

CaseLines RunCase(const Suite& suite, const Case& c,
                  const std::vector<grasp::GraspRecord>& grasps) {
  const Clock::time_point t0 = Clock::now();
  const sim::TaskTrialSpec task = TaskOf(c);
  const grasp::WrenchMatrix W =
      grasp::ScenarioTaskWrenches(*c.scenario.task, task.object.mass, task.object.X_WO);
  // feasible: the hand clear of the table; the one path from G to G_best (SelectForTask)
  const grasp::TaskSelection selection = grasp::SelectForTask(
      grasps, W, c.scenario.planner.gamma, [&](const std::vector<grasp::GraspRecord>& G) {
        std::vector<core::Status> status;
        for (const bool ok : sim::GraspsClearOfTable(task.object, G))
          status.push_back(ok ? core::Status::Ok() : core::Status::Fail("hand in the table"));
        return status;
      });
  std::vector<const grasp::GraspRecord*> feasible;
  std::vector<Candidate> candidates;
  std::vector<int> candidate_of(grasps.size(), -1);
  for (size_t i = 0; i < grasps.size(); ++i) {
    if (!selection.feasible[i].ok) continue;
    candidate_of[i] = int(feasible.size());
    feasible.push_back(&grasps[i]);
    candidates.push_back(Predict(grasps[i], selection.M[i], W));
  }
  std::vector<int> g_best;
  for (const int i : selection.G_best) g_best.push_back(candidate_of[i]);
  const uint64_t seed = CaseSeed(suite.seed, c.name);
  std::map<std::string, int> choice;
  json verify_cost = json::object();
  if (!candidates.empty()) {
    const StaticChoices s = ChooseStatic(candidates, g_best, seed);
    choice = {{"task", s.task},
              {"epsilon", s.epsilon},
              {"volume", s.volume},
              {"random", s.random},
              {"first", s.first}};
    choice["task-verified"] =
        VerifyTask(c, task, g_best, feasible, W, suite.verify_trials, verify_cost);
  }
  std::set<int> trialed;
  for (const auto& [name, i] : choice) trialed.insert(i);
  const std::vector<int> sample =
      SampleIndices(int(candidates.size()), suite.sample_grasps, seed ^ 0x5a4d504c45ULL);
  trialed.insert(sample.begin(), sample.end());

  const sim::BenchTrialParams params = TrialParams();
  CaseLines lines;
  std::map<int, sim::BenchTrialResult> measured;
  for (const int i : trialed) {
    const grasp::GraspRecord& g = *feasible[i];
    measured[i] = sim::RunBenchTrial(BenchSpecOf(c, g), g, params);
    std::vector<std::string> chosen_by;
    for (const auto& [name, j] : choice)
      if (j == i) chosen_by.push_back(name);
    json row = {{"kind", "trial"},
                {"case_index", c.index},
                {"case", c.name},
                {"family", c.family},
                {"object", ObjectJson(task.object)},
                {"grasp_id", g.id},
                {"face", grasp::FaceName(g.candidate.face)},
                {"chosen_by", chosen_by},
                {"in_sample", std::binary_search(sample.begin(), sample.end(), i)},
                {"predictors", PredictorsJson(candidates[i])},
                {"measured", TrialJson(measured[i])},
                {"shake", nullptr}};
    if (suite.shake && !chosen_by.empty())
      row["shake"] = ShakeJson(sim::RunShakeTest(task.object, g, params));
    lines.push_back(std::move(row));
  }
  if (!measured.empty()) {
    // oracle: the best measured margin, then held, then the lower id (trialed is in id order)
    int best = measured.begin()->first;
    for (const auto& [i, r] : measured)
      if (std::make_pair(r.k_star, r.held_run) >
          std::make_pair(measured[best].k_star, measured[best].held_run))
        best = i;
    choice["oracle"] = best;
  }
  json choices = json::object();
  for (const auto& [name, i] : choice) choices[name] = feasible[i]->id;
  lines.push_back({{"kind", "case"},
                   {"case_index", c.index},
                   {"case", c.name},
                   {"family", c.family},
                   {"object", ObjectJson(task.object)},
                   {"grasps", grasps.size()},
                   {"feasible", feasible.size()},
                   {"trials", measured.size()},
                   {"choices", choices},
                   {"task_verified_cost", verify_cost},
                   {"wall_seconds", std::chrono::duration<double>(Clock::now() - t0).count()}});
  return lines;
}

}  // namespace wg::grasp_bench
