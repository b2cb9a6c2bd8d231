// Planning the default scenario (scenes/lift_up.yaml, default top grasp) end to end: the whole
// manipulation planner (paper steps 1-5) per iteration, a different RRT seed each time, with the
// median total and the median split between IK, RRT (its collision checks included) and the other
// collision checks as counters; plus the collision check and the grasp-pose IK sweep alone.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "core/scenario.h"
#include "core/statistics.h"
#include "planning/manipulation_planner.h"

namespace wg::planning {
namespace {

struct Setup {
  core::Scenario scenario = core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
  robot::ArmModel arm = [] {
    robot::ArmModelConfig c;
    c.hand_required = true;
    return robot::ArmModel(c);
  }();
  CollisionWorld world = CollisionWorld::FromScenario(arm, scenario);
  LwrIk ik{arm};
  SelectedGrasp grasp = TopGrasp(world, 0);
};

const Setup& Get() {
  static const Setup* s = new Setup();
  return *s;
}

void BM_PlanDefaultScenario(benchmark::State& state) {
  const Setup& s = Get();
  const ManipulationProblem problem = ProblemFromScenario(s.scenario, s.world, {s.grasp});
  std::vector<double> total, ik, rrt, rrt_checks, checks;
  unsigned seed = 1;
  int failures = 0;
  for (auto _ : state) {
    ManipulationOptions options;
    options.seed = seed++;
    const ManipulationPlanner planner(s.world, s.ik, options);
    const ManipulationResult r = planner.Plan(problem);
    benchmark::DoNotOptimize(r.plan.actions.data());
    failures += !r.status.ok;
    total.push_back(r.time.total);
    ik.push_back(r.time.ik);
    rrt.push_back(r.time.rrt);
    rrt_checks.push_back(r.time.rrt_checks);
    checks.push_back(r.time.checks);
  }
  state.counters["median_total_ms"] = 1e3 * core::Median(total);
  state.counters["max_total_ms"] = 1e3 * *std::max_element(total.begin(), total.end());
  state.counters["median_ik_ms"] = 1e3 * core::Median(ik);
  state.counters["median_rrt_ms"] = 1e3 * core::Median(rrt);
  state.counters["median_rrt_checks_ms"] = 1e3 * core::Median(rrt_checks);
  state.counters["median_checks_ms"] = 1e3 * core::Median(checks);
  state.counters["failures"] = failures;
}
BENCHMARK(BM_PlanDefaultScenario)->Iterations(30)->Unit(benchmark::kMillisecond);

void BM_CollisionCheck(benchmark::State& state) {
  const Setup& s = Get();
  const HandConfig hand(0, 0.3, 0.3, 0.3);
  for (auto _ : state) benchmark::DoNotOptimize(s.world.IsFree(s.scenario.robot.q0, hand));
}
BENCHMARK(BM_CollisionCheck)->Unit(benchmark::kMicrosecond);

void BM_GraspPoseIkSweep(benchmark::State& state) {
  const Setup& s = Get();
  const core::Pose X_BE = s.world.X_WB().inverse() * s.world.objects()[0].X_WO * s.grasp.X_OE;
  for (auto _ : state) benchmark::DoNotOptimize(s.ik.SolveSweep(X_BE, IkFrame::kHand));
}
BENCHMARK(BM_GraspPoseIkSweep)->Unit(benchmark::kMillisecond);

void BM_WorldFromScenario(benchmark::State& state) {
  const Setup& s = Get();
  for (auto _ : state) benchmark::DoNotOptimize(CollisionWorld::FromScenario(s.arm, s.scenario));
}
BENCHMARK(BM_WorldFromScenario)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace wg::planning

BENCHMARK_MAIN();
