// Grasp generation throughput on the paper's 0.06 x 0.06 x 0.20 m cuboid with the default
// generator parameters (0.03 m rays, 4 rolls, 3 preshapes, 2 standoffs: 1344 candidates). The
// second argument of BM_SimulateCandidate: 0 = the generator as shipped (with the closing probe),
// 1 = its reference mode (every candidate closed to the stall: the code before the probe, same
// grasps).
//   BM_SimulateCandidate/v/mode: one generator on one thread, closing at v / 10 rad/s, 336
//     distinct candidates taken evenly over the whole grid -> candidates per second per core
//     (items_per_second, CPU time), physics steps and simulated ms per candidate by phase, probe
//     checks per candidate, share rejected by the probe, probe violations (must be 0).
//   BM_Generate/jobs/rotations/object: GenerateGrasps into a fresh database for the whole
//     grid, with or without GeneratorParams::cuboid_rotations, on the paper's box (0) or a box of
//     three different edges (1) -> candidates/s and grasps/s (wall; rotated results count as done
//     candidates), the share actually simulated, database bytes per grasp, share in force closure.
//
// Measured in one sitting (2 cores, Release, while other builds kept the load average at 5-6, so
// every figure is below an idle machine's; mode 1 -> mode 0, i.e. before -> after):
//   BM_SimulateCandidate/20: 30.2 -> 32.9 candidates/s per core (CPU time), 1020 -> 791 steps
//     per candidate (closing 960 -> 731 simulated ms), 21.7 % of candidates rejected by the
//     probe of 26.2 % rejected, 57 probe checks per candidate
//   BM_SimulateCandidate/40: 47.4 -> 63.4 candidates/s per core, 579 -> 455 steps
//   BM_ClosingProbe: 1.4 ms for the whole path (99 checks)
//   BM_Generate/1, then over the first 336 candidates: 28.5 -> 30.8 candidates/s (wall)
//   BM_Generate/2, the same: 32.4 -> 37.6 candidates/s (wall; no second core was free),
//     38.1 kB per grasp (schema 1), 53 % of candidates force closure, 76 % give a grasp
// BM_Generate on the whole grid, one sitting on an idle machine, one job, without -> with the
// cuboid's rotations: the paper's box 44.6 -> 169 candidates/s (the CLI), a 0.07 x 0.09 x 0.16 m
// box 45.3 -> 90.8 candidates/s (simulated_share 1 -> 0.5; 4.08 -> 4.19 kB per grasp), the same
// grasps and outcomes.
// The release before, the CLI on the whole grid (1344 candidates, `wrenchgrasp grasps generate
// --json`), its previous binary -> it: --jobs 1 27.1 -> 29.5 /s, --jobs 2 26.8 -> 30.8 /s, the
// same 1064 grasps.
// Database size: 38.1 kB per grasp with schema 1 (the GWS planes as ~650 x 7 doubles), 3.8 kB
// with schema 2 (the planes as hull facets, see bench/gws_bench.cc).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "sim/grasp_generator.h"
#include "tests/common/paper_cuboid.h"

namespace wg::sim {
namespace {

core::ObjectSpec Box() { return testing::PaperCuboid(); }

// Arg 1 of BM_SimulateCandidate: 0 = the generator as shipped (GraspGenerator::Mode::kFast), 1 =
// the reference mode without the closing probe (the algorithm before it; the same grasps).
GraspGenerator::Mode ModeArg(int64_t arg) {
  return arg ? GraspGenerator::Mode::kReference : GraspGenerator::Mode::kFast;
}

void BM_SimulateCandidate(benchmark::State& state) {
  GeneratorParams params;
  params.close_velocity = 0.1 * static_cast<double>(state.range(0));  // [rad/s] x 10
  const std::vector<grasp::GraspCandidate> candidates = EnumerateCandidates(Box(), params);
  GraspGenerator generator(Box(), params, ModeArg(state.range(1)));
  size_t i = 0;
  int64_t n = 0, grasps = 0, rejected = 0;
  for (auto _ : state) {
    const grasp::CandidateResult r = generator.Simulate(candidates[i]);
    grasps += r.grasp.has_value();
    rejected += r.outcome == grasp::CandidateOutcome::kTooFewContacts;
    i = (i + 37) % candidates.size();  // stride over faces, rolls, preshapes and standoffs
    ++n;
  }
  const GeneratorStats& s = generator.stats();
  const double dt_ms = 1e3 * s.timestep;
  state.SetItemsProcessed(n);
  state.counters["steps_per_candidate"] = double(s.steps()) / n;
  state.counters["sim_ms_approach"] = dt_ms * s.approach_steps / n;
  state.counters["sim_ms_backoff"] = dt_ms * s.backoff_steps / n;
  state.counters["sim_ms_close"] = dt_ms * s.close_steps / n;
  state.counters["sweep_checks"] = double(s.sweep_checks) / n;
  state.counters["probe_checks"] = double(s.probe_checks) / n;
  state.counters["grasp_share"] = double(grasps) / n;
  state.counters["rejected_share"] = double(rejected) / n;
  state.counters["probe_rejects"] = double(s.probe_rejects) / n;
  state.counters["probe_violations"] = double(s.probe_violations);
}
// the default closing velocity (2 rad/s, near the BH8-280's ~2.4 rad/s) and a faster one, each
// as shipped and in the reference mode; 336 distinct candidates (a quarter of the grid) each
BENCHMARK(BM_SimulateCandidate)
    ->Args({20, 0})
    ->Args({20, 1})
    ->Args({40, 0})
    ->Args({40, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(336);

// The closing probe alone, from the open hand 5 mm before the +x face (samples the whole path).
void BM_ClosingProbe(benchmark::State& state) {
  const GeneratorParams params;
  GraspGenerator generator(Box(), params);
  grasp::GraspCandidate c;
  c.preshape = 1;
  generator.simulation().PlaceHand(CandidatePose(Box(), c, 0.005), params.preshapes[1]);
  unsigned parts = 0;
  for (auto _ : state) parts |= generator.PartsInReachWhileClosing();
  benchmark::DoNotOptimize(parts);
  state.counters["checks_per_probe"] =
      double(generator.stats().probe_checks) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_ClosingProbe)->Unit(benchmark::kMicrosecond);

void BM_Generate(benchmark::State& state) {
  const int jobs = static_cast<int>(state.range(0));
  GeneratorParams params;
  params.cuboid_rotations = state.range(1) != 0;
  const core::ObjectSpec object = state.range(2) ? testing::ThreeEdgeCuboid() : Box();
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("wg_grasps_bench_" + std::to_string(getpid()) + ".sqlite"))
                               .string();
  GenerateReport report;
  int64_t bytes = 0;
  for (auto _ : state) {
    for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(path + s);
    grasp::GraspDatabase db(path, grasp::OpenMode::kCreate);
    GenerateOptions options;
    options.jobs = jobs;
    report = GenerateGrasps(db, object, params, options);
    state.PauseTiming();
    bytes = db.FileBytes();
    state.ResumeTiming();
  }
  for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(path + s);
  state.counters["candidates"] = report.simulated;
  state.counters["candidates_per_s"] = report.simulated / report.seconds;
  state.counters["simulated_share"] =
      double(report.simulated - report.stats.rotated) / report.simulated;
  state.counters["grasps_per_s"] = report.grasps / report.seconds;
  state.counters["bytes_per_grasp"] = report.grasps ? double(bytes) / report.grasps : 0;
  state.counters["force_closure_share"] = double(report.force_closure) / report.simulated;
  state.counters["grasp_share"] = double(report.grasps) / report.simulated;
  state.counters["probe_rejects"] = double(report.stats.probe_rejects);
}
// jobs, cuboid_rotations, object (0 the paper's box, 1 the one of three different edges): the
// whole grid, the generator as shipped
BENCHMARK(BM_Generate)
    ->Args({1, 0, 0})
    ->Args({1, 1, 0})
    ->Args({2, 1, 0})
    ->Args({1, 0, 1})
    ->Args({1, 1, 1})
    ->Args({2, 1, 1})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
}  // namespace wg::sim

BENCHMARK_MAIN();
