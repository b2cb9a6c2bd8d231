// GWS construction per grasp, and M for 1000 grasps against a 100-wrench task: the stacked
// matrix product (GwsBatch) vs a naive per-plane loop (WrenchQuality) vs one LP per wrench (GLPK).
// The grasp database: bytes per grasp and the time to open a set and load it (planes rebuilt
// from the stored facets) against rebuilding the hulls with qhull.
//   BM_GraspSetLoad: a set of 1000 generator-like grasps (2-6 contacts on the faces of the
//     0.06 x 0.06 x 0.20 m box, 8-edge cones, mu 0.8) written once to a temporary file, or the
//     file named by $WG_GRASP_DB (its first object) -> open + LoadGrasps per iteration (wall
//     time, and CPU time summed over the decoding threads), bytes_per_grasp, planes_per_grasp;
//     /deferred:1 leaves the planes for the selection (PlaneLoading::kDeferred).
//   BM_GraspSetSelect: the same load and then SelectForTask against gravity, as B_plan does:
//     /deferred:1 rebuilds only the planes of the grasps the bound cannot rule out (evaluated).
//   BM_QhullRebuildPerGrasp: BuildWrenchSpace of the same grasps' contacts (no volume), what a
//     rebuild on load without the facets would cost.
#include <benchmark/benchmark.h>
#include <glpk.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <vector>

#include "grasp/grasp_database.h"
#include "grasp/quality.h"
#include "grasp/task_selection.h"
#include "grasp/task_wrenches.h"
#include "grasp/wrench_space.h"
#include "tests/grasp/lp_quality.h"

namespace wg::grasp {
namespace {

// Fingertip-like grasps: contacts on a sphere of radius 4-6 cm, normals within ~20 deg of the
// centre, 8-edge cones, mu 0.5; mostly force closure with 3-4 contacts.
std::vector<ContactSet> Grasps(int count, int contacts, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<ContactSet> sets;
  for (int i = 0; i < count; ++i) {
    ContactSet set;
    set.params.mu = 0.5;
    set.params.cone_edges = 8;
    for (int k = 0; k < contacts; ++k) {
      const Eigen::Vector3d d = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      Contact c;
      c.p = (0.04 + 0.02 * u(rng)) * d;
      c.n =
          (-d + 0.35 * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized() * u(rng)).normalized();
      set.contacts.push_back(c);
    }
    sets.push_back(set);
  }
  return sets;
}

// 50 gravity wrenches (0.5 kg) at poses rotated about random axes plus 50 random wrenches.
WrenchMatrix Task() {
  std::mt19937 rng(99);
  std::normal_distribution<double> g(0, 1);
  TaskWrenchSpec spec;
  spec.mass = 0.5;
  for (int k = 0; k < 50; ++k) {
    core::Pose X = core::Pose::Identity();
    X.linear() = Eigen::AngleAxisd(0.05 * k, Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized())
                     .toRotationMatrix();
    spec.poses_WO.push_back(X);
  }
  for (int k = 0; k < 50; ++k) {
    core::Wrench w;
    w << g(rng), g(rng), g(rng), 0.05 * g(rng), 0.05 * g(rng), 0.05 * g(rng);
    spec.user.push_back({w, WrenchFrame::kObject});
  }
  return TaskWrenchSet(spec);
}

const std::vector<WrenchSpace>& Built() {
  static const std::vector<WrenchSpace> grasps = [] {
    std::vector<WrenchSpace> out;
    for (const ContactSet& s : Grasps(500, 3, 1)) out.push_back(BuildWrenchSpace(s));
    for (const ContactSet& s : Grasps(500, 4, 2)) out.push_back(BuildWrenchSpace(s));
    return out;
  }();
  return grasps;
}

void BM_BuildL1Gws(benchmark::State& state) {
  const std::vector<ContactSet> sets = Grasps(64, static_cast<int>(state.range(0)), 7);
  GwsOptions options;
  options.compute_volume = state.range(1) != 0;
  size_t i = 0;
  double facets = 0, fc = 0, built = 0;
  for (auto _ : state) {
    const WrenchSpace gws = BuildWrenchSpace(sets[i++ % sets.size()], options);
    benchmark::DoNotOptimize(gws.offsets.data());
    facets += gws.n_planes();
    fc += gws.force_closure;
    built += 1;
  }
  state.counters["facets_per_grasp"] = facets / built;
  state.counters["force_closure_frac"] = fc / built;
}
// args: contacts, compute_volume
BENCHMARK(BM_BuildL1Gws)
    ->Args({3, 1})
    ->Args({4, 1})
    ->Args({3, 0})
    ->Args({4, 0})
    ->Unit(benchmark::kMicrosecond);

void BM_BuildLInfGws(benchmark::State& state) {
  const std::vector<ContactSet> sets = Grasps(16, static_cast<int>(state.range(0)), 8);
  GwsOptions options;
  options.norm = GwsNorm::kLInf;
  options.max_linf_points = 1000000;
  size_t i = 0;
  double facets = 0, built = 0;
  for (auto _ : state) {
    const WrenchSpace gws = BuildWrenchSpace(sets[i++ % sets.size()], options);
    facets += gws.n_planes();
    built += 1;
  }
  state.counters["facets_per_grasp"] = facets / built;
}
BENCHMARK(BM_BuildLInfGws)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

void BM_MinQualityBatch1000x100(benchmark::State& state) {
  const GwsBatch batch(Built());
  const WrenchMatrix W = Task();
  for (auto _ : state) {
    const Eigen::VectorXd M = batch.MinQuality(W);
    benchmark::DoNotOptimize(M.data());
  }
  state.counters["grasps"] = batch.size();
  state.counters["wrenches"] = static_cast<double>(W.cols());
}
BENCHMARK(BM_MinQualityBatch1000x100)->Unit(benchmark::kMillisecond);

void BM_MinQualityNaiveLoop1000x100(benchmark::State& state) {
  const std::vector<WrenchSpace>& grasps = Built();
  const WrenchMatrix W = Task();
  for (auto _ : state) {
    double sum = 0;
    for (const WrenchSpace& g : grasps) sum += MinQuality(g, W);
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_MinQualityNaiveLoop1000x100)->Unit(benchmark::kMillisecond);

// One LP per (grasp, wrench) on the primitive wrenches, as an LP-based evaluator would do.
void BM_MinQualityLpPerWrench(benchmark::State& state) {
  // 20 of the grasps (LPs are slow); the time per 1000 grasps is extrapolated in the counter
  const int count = 20;
  std::vector<WrenchMatrix> prims;
  for (const auto& list : {Grasps(count / 2, 3, 1), Grasps(count / 2, 4, 2)}) {
    for (const ContactSet& s : list) {
      WrenchMatrix p(6, 0);
      for (const Contact& c : s.contacts) {
        const WrenchMatrix pc = PrimitiveWrenches(c, s.params, s.com);
        p.conservativeResize(6, p.cols() + pc.cols());
        p.rightCols(pc.cols()) = pc;
      }
      prims.push_back(p);
    }
  }
  const WrenchMatrix W = Task();
  for (auto _ : state) {
    double sum = 0;
    for (const WrenchMatrix& p : prims) {
      double m = 1e300;
      for (int j = 0; j < W.cols(); ++j) m = std::min(m, testing::LpQuality(p, W.col(j), false));
      sum += m;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["grasps"] = count;
  // seconds per 1000 grasps = (time per iteration) * 1000 / count
  state.counters["s_per_1000_grasps"] = benchmark::Counter(
      count / 1000.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_MinQualityLpPerWrench)->Unit(benchmark::kMillisecond);

// A grasp like the generator's: 2-6 contacts (3 most often, as in the shipped set) on the box's
// faces with inward normals; pose and joints in range for the row decoder.
GraspRecord GeneratorLikeGrasp(std::mt19937& rng, int index) {
  std::uniform_real_distribution<double> u(-1, 1);
  const int counts[] = {2, 3, 3, 3, 3, 3, 4, 4, 5, 6, 6, 6};
  const Eigen::Vector3d half(0.03, 0.03, 0.10);
  GraspRecord g;
  g.object = "box";
  g.candidate.index = index;
  g.candidate.standoff = 0.04;
  g.q_pre << 0.5, 0.5, 0.5, 0.5;
  g.q_gr << 0.5, 1.2, 1.2, 1.2;
  g.q_gr_distal << 0.4, 0.4, 0.4;
  g.contacts.params.mu = 0.8;
  g.contacts.r_max = half.norm();
  const int n = counts[std::uniform_int_distribution<int>(0, 11)(rng)];
  for (int k = 0; k < n; ++k) {
    const int face = std::uniform_int_distribution<int>(0, 5)(rng);
    const int axis = face / 2;
    const double sign = face % 2 ? -1 : 1;
    Contact c;
    for (int i = 0; i < 3; ++i) c.p(i) = 0.9 * half(i) * u(rng);
    c.p(axis) = sign * half(axis);
    c.n = -sign * Eigen::Vector3d::Unit(axis);
    c.t = DefaultTangent(c.n);
    g.contacts.contacts.push_back(c);
    g.parts.push_back(k == 0 ? "palm" : "f" + std::to_string(1 + (k - 1) % 3));
    g.normal_forces.push_back(10);
  }
  g.gws = BuildWrenchSpace(g.contacts);
  return g;
}

// The database the load benchmarks read: $WG_GRASP_DB, else a synthetic one made once.
struct LoadFixture {
  std::string path, object;
  std::vector<ContactSet> contacts;  // of the first grasps, for the qhull comparison

  LoadFixture() {
    if (const char* env = std::getenv("WG_GRASP_DB")) {
      path = env;
      object = GraspDatabase(path, OpenMode::kReadOnly).ListObjects().at(0).key.name;
    } else {
      path = (std::filesystem::temp_directory_path() /
              ("wg_gws_bench_" + std::to_string(getpid()) + ".sqlite"))
                 .string();
      object = "box";
      GraspDatabase db(path, OpenMode::kCreate);
      ObjectKey key;
      key.name = object;
      key.size << 0.06, 0.06, 0.20;
      key.friction = 0.8;
      key.n_candidates = 1000;
      const int64_t id = db.EnsureObject(key);
      std::mt19937 rng(3);
      std::vector<CandidateResult> batch;
      for (int i = 0; i < key.n_candidates; ++i)
        batch.push_back({i, CandidateOutcome::kGrasp, GeneratorLikeGrasp(rng, i)});
      db.CommitBatch(id, batch);
      db.MarkComplete(id);
    }
    for (const GraspRecord& g : GraspDatabase(path, OpenMode::kReadOnly).LoadGrasps(object)) {
      if (contacts.size() == 50) break;
      contacts.push_back(g.contacts);
    }
  }
  ~LoadFixture() {
    if (!std::getenv("WG_GRASP_DB")) std::filesystem::remove(path);
  }
};

const LoadFixture& Fixture() {
  static const LoadFixture fixture;
  return fixture;
}

// Arg 0: PlaneLoading::kNow, 1: kDeferred (planes left for the selection).
PlaneLoading LoadingOf(const benchmark::State& state) {
  return state.range(0) == 0 ? PlaneLoading::kNow : PlaneLoading::kDeferred;
}
// Both loadings, timed by wall clock with the CPU time of every decoding thread beside it.
void EveryPlaneAndDeferred(benchmark::internal::Benchmark* b) {
  b->ArgName("deferred")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
  b->MeasureProcessCPUTime()->UseRealTime();
}

void BM_GraspSetLoad(benchmark::State& state) {
  const LoadFixture& f = Fixture();
  size_t grasps = 0, planes = 0;
  for (auto _ : state) {
    const GraspDatabase db(f.path, OpenMode::kReadOnly);
    const std::vector<GraspRecord> set = db.LoadGrasps(f.object, LoadingOf(state));
    grasps = set.size();
    planes = 0;
    for (const GraspRecord& g : set) planes += g.gws.n_planes();
  }
  state.counters["grasps"] = double(grasps);
  state.counters["planes_per_grasp"] = double(planes) / grasps;
  state.counters["bytes_per_grasp"] = double(std::filesystem::file_size(f.path)) / grasps;
}
BENCHMARK(BM_GraspSetLoad)->Apply(EveryPlaneAndDeferred);

// Load + the task-oriented selection against gravity on the upright object (gamma 0.9, every
// grasp executable): what B_plan needs from a set. evaluated = grasps whose M was computed.
void BM_GraspSetSelect(benchmark::State& state) {
  const LoadFixture& f = Fixture();
  const WrenchMatrix W = GravityWrenches(0.5, {0, 0, -9.81}, {core::Pose::Identity()});
  int evaluated = 0;
  size_t grasps = 0;
  for (auto _ : state) {
    const GraspDatabase db(f.path, OpenMode::kReadOnly);
    std::vector<GraspRecord> set = db.LoadGrasps(f.object, LoadingOf(state));
    const TaskSelection s = SelectForTask(set, W, 0.9, {});
    benchmark::DoNotOptimize(s.G_best.data());
    evaluated = EvaluatedCount(s.M);
    grasps = set.size();
  }
  state.counters["grasps"] = double(grasps);
  state.counters["evaluated"] = evaluated;
}
BENCHMARK(BM_GraspSetSelect)->Apply(EveryPlaneAndDeferred);

void BM_QhullRebuildPerGrasp(benchmark::State& state) {
  const std::vector<ContactSet>& sets = Fixture().contacts;
  GwsOptions options;
  options.compute_volume = false;
  size_t i = 0;
  for (auto _ : state) {
    const WrenchSpace gws = BuildWrenchSpace(sets[i++ % sets.size()], options);
    benchmark::DoNotOptimize(gws.offsets.data());
  }
}
BENCHMARK(BM_QhullRebuildPerGrasp)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace wg::grasp

BENCHMARK_MAIN();
