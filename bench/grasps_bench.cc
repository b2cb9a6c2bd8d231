// Grasp generation throughput on the paper's 0.06 x 0.06 x 0.20 m cuboid with the default
// generator parameters (0.03 m rays, 4 rolls, 3 preshapes, 2 standoffs: 1344 candidates).
//   BM_SimulateCandidate/v: one generator on one thread, closing at v / 10 rad/s, candidates taken
//   evenly over the whole grid
//     -> candidates per second per core (items_per_second), physics steps per candidate.
//   BM_Generate/jobs: GenerateGrasps into a fresh database for the first `kSubset` candidates of
//     an evenly strided grid -> candidates/s and grasps/s, database bytes per grasp, share of
//     candidates that end in force closure.
//
// Measured (2 shared cores, Release, load ~1.5), `build/bench/grasps_bench`:
//   BM_SimulateCandidate/20: 30.0 ms/candidate = 33.3 candidates/s per core, 1023 steps each
//   BM_SimulateCandidate/40: 21.0 ms/candidate = 47.5 candidates/s per core, 580 steps each
//   BM_Generate/1 (336 candidates): 30.4 candidates/s, 23.2 grasps/s
//   BM_Generate/2 (336 candidates): 58.9 candidates/s, 45.0 grasps/s, 38.1 kB per grasp (schema
//     1; schema 2 stores the planes as facets, 3.8 kB per grasp, see bench/gws_bench.cc),
//     53 % of candidates force closure, 76 % give a grasp
// The whole default grid with the CLI (`wrenchgrasp grasps generate --scenario
// scenes/lift_up.yaml --db full.sqlite --jobs 2`): 1344 candidates in 22.0 s (61.2 /s), 1064
// grasps (48.5 /s), 783 force closure (58 % of candidates), 40.7 MB with schema 1 (38.2 kB per
// grasp, the GWS planes as ~650 x 7 doubles), 4.0 MB with schema 2 (3.8 kB per grasp).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "sim/grasp_generator.h"

namespace wg::sim {
namespace {

core::ObjectSpec Box() {
  core::ObjectSpec o;
  o.name = "box";
  o.size << 0.06, 0.06, 0.20;
  o.mass = 0.5;
  o.friction = 0.8;
  return o;
}

void BM_SimulateCandidate(benchmark::State& state) {
  GeneratorParams params;
  params.close_velocity = 0.1 * static_cast<double>(state.range(0));  // [rad/s] x 10
  const std::vector<grasp::GraspCandidate> candidates = EnumerateCandidates(Box(), params);
  GraspGenerator generator(Box(), params);
  size_t i = 0;
  int64_t n = 0, grasps = 0;
  for (auto _ : state) {
    const grasp::CandidateResult r = generator.Simulate(candidates[i]);
    grasps += r.grasp.has_value();
    i = (i + 37) % candidates.size();  // stride over faces, rolls, preshapes and standoffs
    ++n;
  }
  state.SetItemsProcessed(n);
  state.counters["steps_per_candidate"] = double(generator.steps()) / n;
  state.counters["grasp_share"] = double(grasps) / n;
}
// the default closing velocity (2 rad/s, near the BH8-280's ~2.4 rad/s) and a faster one
BENCHMARK(BM_SimulateCandidate)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond)->MinTime(5.0);

void BM_Generate(benchmark::State& state) {
  const int jobs = static_cast<int>(state.range(0));
  const GeneratorParams params;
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
    options.limit = 336;  // a quarter of the grid: faces +x and half of -x
    report = GenerateGrasps(db, Box(), params, options);
    state.PauseTiming();
    bytes = db.FileBytes();
    state.ResumeTiming();
  }
  for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(path + s);
  state.counters["candidates_per_s"] = report.simulated / report.seconds;
  state.counters["grasps_per_s"] = report.grasps / report.seconds;
  state.counters["bytes_per_grasp"] = report.grasps ? double(bytes) / report.grasps : 0;
  state.counters["force_closure_share"] = double(report.force_closure) / report.simulated;
  state.counters["grasp_share"] = double(report.grasps) / report.simulated;
}
BENCHMARK(BM_Generate)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace wg::sim

BENCHMARK_MAIN();
