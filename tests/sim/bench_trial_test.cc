// The physics benchmark's trial against outcomes with a known answer: a generated top grasp of the
// paper's cuboid, held while the fingers close, lifts it with margin; with a finger that never
// reaches the object the grasp slips at once; doubling the friction raises k* of a grasp that
// fails by sliding; a cuboid far heavier than the squeeze can hold fails the task; a grasp from
// below the table is not feasible; a trial repeats bit for bit.
#include "sim/bench_trial.h"

#include <gtest/gtest.h>

#include "common/paper_cuboid.h"
#include "sim/grasp_generator.h"

namespace wg::sim {
namespace {

core::ObjectSpec Box() { return testing::PaperCuboid(); }

// The first force-closure grasp of the cuboid approaching `face` with the fingers across.
grasp::GraspRecord GraspOnFace(int face) {
  GeneratorParams params;
  params.rolls_deg = {0};
  params.standoffs = {0.04};
  GraspGenerator generator(Box(), params);
  for (const auto& c : EnumerateCandidates(Box(), params)) {
    if (c.face != face || params.preshapes[c.preshape](0) != 0) continue;
    const grasp::CandidateResult r = generator.Simulate(c);
    if (r.grasp && r.grasp->gws.force_closure) return *r.grasp;
  }
  throw std::runtime_error("no force-closure grasp on the face");
}

const grasp::GraspRecord& TopGrasp() {
  static const grasp::GraspRecord top = GraspOnFace(4);
  return top;
}

// The cuboid resting on the table at (0.6, 0, 0.75), lifted by 10 cm; k* against gravity.
BenchTrialSpec Lift(const core::ObjectSpec& object) {
  BenchTrialSpec spec;
  spec.task.object = object;
  spec.task.object.X_WO = core::Pose::Identity();
  spec.task.object.X_WO.translation() << 0.6, 0, 0.75 + object.size.z() / 2;
  core::Pose up = spec.task.object.X_WO;
  up.translation().z() += 0.1;
  spec.task.X_WO_task = {up};
  core::Wrench g = core::Wrench::Zero();
  g.head<3>() = Eigen::Vector3d(0, 0, -9.81 * object.mass);
  spec.margin_wrenches_O = {g};
  return spec;
}

TEST(BenchTrial, TopGraspHeldWhileClosingLiftsTheCuboidWithMargin) {
  const BenchTrialResult r = RunBenchTrial(Lift(Box()), TopGrasp(), {});
  EXPECT_TRUE(r.closed.stalled);
  EXPECT_FALSE(r.closed.unstable) << r.closed.release_drift_m;
  EXPECT_EQ(r.closed.finger_missing, "");
  EXPECT_TRUE(r.held_run) << r.reason;
  EXPECT_TRUE(r.held_dex);
  EXPECT_GT(r.k_star, 1.0);
  ASSERT_EQ(r.k_per_wrench.size(), 1u);
  EXPECT_EQ(r.k_per_wrench[0], r.k_star);
  // held while closing: the contacts are the stored ones, the pose has not moved
  EXPECT_LT(r.closed.release_drift_m, 0.002);
  EXPECT_GT(r.closed.normal_force, 5.0);
  std::printf("top grasp: k* %.2f, %d contacts, %.1f N, %.1f s simulated in %.2f s\n", r.k_star,
              r.closed.contacts, r.closed.normal_force, r.simulated_seconds, r.wall_seconds);
}

TEST(BenchTrial, AFingerThatNeverTouchesLosesTheObjectAtOnce) {
  grasp::GraspRecord g = TopGrasp();
  // F3 opposes F1 and F2 across the top: kept open, it never reaches the cuboid
  g.q_gr(3) = 0;
  g.q_pre(3) = 0;
  const BenchTrialResult r = RunBenchTrial(Lift(Box()), g, {});
  EXPECT_EQ(r.closed.finger_missing, "F3");
  EXPECT_FALSE(r.held_run);
  EXPECT_EQ(r.k_star, 0);
}

TEST(BenchTrial, DoublingTheFrictionRaisesTheMarginOfASlidingGrasp) {
  core::ObjectSpec slippery = Box();
  slippery.friction = 0.2;
  core::ObjectSpec grippy = slippery;
  grippy.friction = 0.4;
  const BenchTrialResult a = RunBenchTrial(Lift(slippery), TopGrasp(), {});
  const BenchTrialResult b = RunBenchTrial(Lift(grippy), TopGrasp(), {});
  std::printf("k* at friction 0.2: %.2f (%s), at 0.4: %.2f\n", a.k_star, a.reason.c_str(),
              b.k_star);
  EXPECT_GT(b.k_star, a.k_star + 0.2);
}

TEST(BenchTrial, ACuboidBeyondTheSqueezeFailsTheTask) {
  core::ObjectSpec heavy = Box();
  heavy.mass = 20.0;
  const BenchTrialResult r = RunBenchTrial(Lift(heavy), TopGrasp(), {});
  EXPECT_FALSE(r.held_run);
  EXPECT_EQ(r.k_star, 0);
}

TEST(BenchTrial, RepeatsBitForBit) {
  const BenchTrialResult a = RunBenchTrial(Lift(Box()), TopGrasp(), {});
  const BenchTrialResult b = RunBenchTrial(Lift(Box()), TopGrasp(), {});
  EXPECT_EQ(a.k_star, b.k_star);
  EXPECT_EQ(a.drift_m, b.drift_m);
  EXPECT_EQ(a.closed.normal_force, b.closed.normal_force);
  EXPECT_EQ(a.simulated_seconds, b.simulated_seconds);
}

TEST(BenchTrial, AGraspFromBelowTheTableIsNotFeasible) {
  const BenchTrialSpec spec = Lift(Box());
  const std::vector<bool> clear =
      GraspsClearOfTable(spec.task.object, {TopGrasp(), GraspOnFace(5)});
  EXPECT_TRUE(clear[0]);
  EXPECT_FALSE(clear[1]);
}

TEST(ShakeTest, TopGraspAndOpenFinger) {
  const ShakeResult held = RunShakeTest(Lift(Box()).task.object, TopGrasp(), {});
  grasp::GraspRecord open = TopGrasp();
  open.q_gr(3) = open.q_pre(3) = 0;
  const ShakeResult lost = RunShakeTest(Lift(Box()).task.object, open, {});
  std::printf(
      "shake: top grasp held %d (drift %.4f m, %.1f deg, lost along '%s'); open F3 held %d "
      "(lost along '%s')\n",
      held.held_dex, held.drift_m, held.drift_deg, held.lost_along.c_str(), lost.held_dex,
      lost.lost_along.c_str());
  EXPECT_FALSE(lost.held_dex);
  EXPECT_NE(lost.lost_along, "");
  // 6 directions x 2 s after closing and release, unless lost early
  EXPECT_GT(held.simulated_seconds, held.held_dex ? 12.0 : 0.0);
}

}  // namespace
}  // namespace wg::sim
