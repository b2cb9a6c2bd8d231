// IK benchmarks: the closed-form LWR IK per free-joint sample and per full sweep, and side by
// side with KDL's numerical ChainIkSolverPos_NR_JL on the same 10,000 seeded reachable poses.
// Run: build-ik/bench/ik_bench  (or with --benchmark_filter=...)
// Recorded (Release, 2 shared cores, load ~2.4): per sample 2.0 us (6.2 solutions), sweep of 594
// samples 0.84 ms (3,108 solutions), unreachable sweep 0.78 us; KDL NR_JL one call from zero
// 546 us, 63.0 % success; side by side on 10,000 poses: analytic 100 % (sweep 0.86 ms, exact q3
// 2.0 us), KDL with 5 ms random restarts 94.92 %, 1.38 ms (1.6x the sweep, 686x one sample).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/frames.hpp>
#include <random>
#include <vector>

#include "planning/ik_lwr.h"
#include "robot/arm_model.h"

namespace wg {
namespace {

constexpr int kNumPoses = 10000;
constexpr unsigned kSeed = 20240606;

struct Fixture {
  robot::ArmModel arm;
  planning::LwrIk ik{arm};
  std::vector<core::Vector7> q;  // the configurations the poses come from
  std::vector<core::Pose> X;     // X_BF = FK(q)

  Fixture() {
    std::mt19937 rng(kSeed);
    for (int k = 0; k < kNumPoses; ++k) {
      core::Vector7 v;
      for (int i = 0; i < 7; ++i) {
        v(i) = std::uniform_real_distribution<double>(arm.lower()(i), arm.upper()(i))(rng);
      }
      q.push_back(v);
      X.push_back(arm.FlangePose(v));
    }
  }
};

const Fixture& F() {
  static const Fixture f;
  return f;
}

KDL::Frame ToKdl(const core::Pose& X) {
  const Eigen::Matrix3d& R = X.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
}

// The KDL chain built by hand from the same URDF (kdl_parser is not packaged): one segment per
// joint on the path, with the joint's origin as the segment's tip frame, as kdl_parser does.
KDL::Chain KdlChain(const robot::ArmModel& arm) {
  const robot::KinematicTree& t = arm.tree();
  KDL::Chain chain;
  for (int ji : t.PathJoints(arm.config().base_link, arm.config().flange_link)) {
    const robot::Joint& j = t.joints()[ji];
    const KDL::Frame origin = ToKdl(j.X_PJ);
    const std::string& child = t.links()[j.child_link].name;
    if (j.movable()) {
      const KDL::Vector axis(j.axis.x(), j.axis.y(), j.axis.z());
      chain.addSegment(KDL::Segment(
          child, KDL::Joint(j.name, origin.p, origin.M * axis, KDL::Joint::RotAxis), origin));
    } else {
      chain.addSegment(KDL::Segment(child, KDL::Joint(j.name, KDL::Joint::Fixed), origin));
    }
  }
  return chain;
}

struct Kdl {
  KDL::Chain chain;
  KDL::JntArray lo{7}, hi{7};
  KDL::ChainFkSolverPos_recursive fk{chain};
  KDL::ChainIkSolverVel_pinv vel{chain};
  KDL::ChainIkSolverPos_NR_JL pos;
  explicit Kdl(const robot::ArmModel& arm, double eps)
      : chain(KdlChain(arm)), pos(chain, lo, hi, fk, vel, 100, eps) {
    for (int i = 0; i < 7; ++i) {
      lo(i) = arm.lower()(i);
      hi(i) = arm.upper()(i);
    }
    pos.setJointLimits(lo, hi);
  }
};

// One free-joint sample: the free joint at the configuration's own value.
void BM_AnalyticIkPerSample(benchmark::State& state) {
  const Fixture& f = F();
  std::vector<planning::IkSolution> out;
  out.reserve(planning::LwrIk::kMaxSolutionsPerSample);
  int k = 0;
  int64_t solutions = 0;
  for (auto _ : state) {
    out.clear();
    solutions += f.ik.SolveInto(f.X[k], f.q[k](2), &out);
    benchmark::DoNotOptimize(out.data());
    k = (k + 1) % kNumPoses;
  }
  state.counters["solutions/sample"] =
      benchmark::Counter(static_cast<double>(solutions), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_AnalyticIkPerSample);

// The full sweep over arm_2_joint at 0.01 rad (594 samples).
void BM_AnalyticIkSweep(benchmark::State& state) {
  const Fixture& f = F();
  int k = 0;
  int64_t solutions = 0;
  for (auto _ : state) {
    const planning::IkResult r = f.ik.SolveSweep(f.X[k]);
    solutions += static_cast<int64_t>(r.solutions.size());
    benchmark::DoNotOptimize(r.solutions.data());
    k = (k + 1) % kNumPoses;
  }
  state.counters["samples"] = static_cast<double>(f.ik.FreeValues().size());
  state.counters["solutions/sweep"] =
      benchmark::Counter(static_cast<double>(solutions), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_AnalyticIkSweep)->Unit(benchmark::kMicrosecond);

void BM_AnalyticIkSweepUnreachable(benchmark::State& state) {
  const Fixture& f = F();
  const core::Pose far = core::MakePose({1.5, 0.2, 0.4}, Eigen::Quaterniond::Identity());
  for (auto _ : state) benchmark::DoNotOptimize(f.ik.SolveSweep(far).solutions.size());
}
BENCHMARK(BM_AnalyticIkSweepUnreachable);

// KDL NR_JL, one call per pose from the zero seed (100 iterations, eps 1e-5).
void BM_KdlNrJlPerCall(benchmark::State& state) {
  const Fixture& f = F();
  Kdl kdl(f.arm, 1e-5);
  KDL::JntArray seed(7), result(7);
  int k = 0;
  int64_t ok = 0;
  for (auto _ : state) {
    ok += kdl.pos.CartToJnt(seed, ToKdl(f.X[k]), result) >= 0;
    k = (k + 1) % kNumPoses;
  }
  state.counters["success"] =
      benchmark::Counter(static_cast<double>(ok), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_KdlNrJlPerCall)->Unit(benchmark::kMicrosecond);

// All 10,000 poses once through each solver, in one run:
//  - analytic_sweep: SolveSweep at 0.01 rad, success = at least one solution;
//  - analytic_exact: one sample at the pose's own q3, success = the source q is recovered;
//  - kdl: NR_JL (eps 1e-5) from a random seed, restarting from new random seeds until it
//    converges or 5 ms pass (the TRAC-IK README's protocol for "KDL").
// Times are mean wall times per pose [us]; the ratios are KDL / analytic.
void BM_SideBySide10k(benchmark::State& state) {
  const Fixture& f = F();
  Kdl kdl(f.arm, 1e-5);
  using Clock = std::chrono::steady_clock;
  for (auto _ : state) {
    std::mt19937 rng(kSeed + 1);
    int sweep_ok = 0, exact_ok = 0, kdl_ok = 0;
    double sweep_us = 0, exact_us = 0, kdl_us = 0;
    std::vector<planning::IkSolution> out;
    out.reserve(8);
    for (int k = 0; k < kNumPoses; ++k) {
      auto t0 = Clock::now();
      const planning::IkResult r = f.ik.SolveSweep(f.X[k]);
      sweep_us += std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
      sweep_ok += !r.solutions.empty();

      out.clear();
      t0 = Clock::now();
      f.ik.SolveInto(f.X[k], f.q[k](2), &out);
      exact_us += std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
      bool found = false;
      for (const auto& s : out) found = found || (s.q - f.q[k]).cwiseAbs().maxCoeff() < 1e-6;
      exact_ok += found;

      const KDL::Frame target = ToKdl(f.X[k]);
      KDL::JntArray seed(7), result(7);
      t0 = Clock::now();
      bool converged = false;
      while (!converged) {
        for (int i = 0; i < 7; ++i) {
          seed(i) = std::uniform_real_distribution<double>(kdl.lo(i), kdl.hi(i))(rng);
        }
        converged = kdl.pos.CartToJnt(seed, target, result) >= 0;
        if (std::chrono::duration<double, std::milli>(Clock::now() - t0).count() > 5.0) break;
      }
      kdl_us += std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
      kdl_ok += converged;
    }
    // the hand-built KDL chain must be the URDF's: FK agreement on the source configurations
    double fk_err = 0;
    for (int k = 0; k < 100; ++k) {
      KDL::JntArray qk(7);
      for (int i = 0; i < 7; ++i) qk(i) = f.q[k](i);
      KDL::Frame X;
      kdl.fk.JntToCart(qk, X);
      fk_err = std::max(fk_err, (X.p - ToKdl(f.X[k]).p).Norm());
    }
    const double n = kNumPoses;
    state.counters["kdl_fk_max_err_m"] = fk_err;
    state.counters["analytic_sweep_success_%"] = 100.0 * sweep_ok / n;
    state.counters["analytic_sweep_us"] = sweep_us / n;
    state.counters["analytic_exact_success_%"] = 100.0 * exact_ok / n;
    state.counters["analytic_exact_us"] = exact_us / n;
    state.counters["kdl_success_%"] = 100.0 * kdl_ok / n;
    state.counters["kdl_us"] = kdl_us / n;
    state.counters["kdl/analytic_sweep"] = kdl_us / sweep_us;
    state.counters["kdl/analytic_exact"] = kdl_us / exact_us;
  }
}
BENCHMARK(BM_SideBySide10k)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace wg

BENCHMARK_MAIN();
