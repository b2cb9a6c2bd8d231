// The hand-only task trial against physics outcomes with a known answer: a generated top grasp of
// the paper's cuboid lifts it with margin; the same grasp on a slippery or a much heavier cuboid,
// or under a push far beyond the squeeze, loses it; the margin grows as the load shrinks.
#include "sim/task_trial.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "common/paper_cuboid.h"
#include "core/hold_criterion.h"
#include "sim/grasp_generator.h"
#include "sim/tactile.h"

namespace wg::sim {
namespace {

core::ObjectSpec Box() { return testing::PaperCuboid(); }

const grasp::GraspRecord& TopGrasp() {
  static const grasp::GraspRecord top = [] {
    GeneratorParams params;
    params.rolls_deg = {0};
    params.standoffs = {0.04};
    GraspGenerator generator(Box(), params);
    for (const auto& c : EnumerateCandidates(Box(), params)) {
      if (c.face != 4 || params.preshapes[c.preshape](0) != 0) continue;  // +z, fingers across
      const grasp::CandidateResult r = generator.Simulate(c);
      if (r.grasp && r.grasp->gws.force_closure) return *r.grasp;
    }
    throw std::runtime_error("no force-closure top grasp among the candidates");
  }();
  return top;
}

// The cuboid resting on the table at (0.6, 0, 0.85), turned 20 deg about z, lifted by `lift`.
TaskTrialSpec Lift(const core::ObjectSpec& object, double lift = 0.1) {
  TaskTrialSpec spec;
  spec.object = object;
  spec.object.X_WO = core::Pose::Identity();
  spec.object.X_WO.linear() =
      Eigen::AngleAxisd(-20 * M_PI / 180, Eigen::Vector3d::UnitZ()).matrix();
  spec.object.X_WO.translation() << 0.6, 0, 0.75 + object.size.z() / 2;
  core::Pose up = spec.object.X_WO;
  up.translation().z() += lift;
  spec.X_WO_task = {up};
  // gravity in O at the lifted pose: the wrench that sets a lift's M
  spec.weakest_O.setZero();
  spec.weakest_O.head<3>() = up.linear().transpose() * Eigen::Vector3d(0, 0, -9.81 * object.mass);
  return spec;
}

TEST(TaskTrial, TopGraspLiftsThePapersCuboidWithMargin) {
  const TaskTrialResult r = RunTaskTrial(Lift(Box()), TopGrasp());
  EXPECT_TRUE(r.closed);
  EXPECT_TRUE(r.held_task) << r.reason;
  EXPECT_TRUE(r.passed) << r.reason;
  EXPECT_GE(r.k_star, TaskTrialParams{}.safety_factor);
  EXPECT_LT(r.drift_m, 0.01);
  EXPECT_GT(r.normal_force, 5.0);
  EXPECT_GE(r.contacts, 2);
  // the pads after closing, as the agent's Grasp reads them: cells within the sensor's range, and
  // the force they feel (pressure x cell area) part of the hand's normal force on the object
  EXPECT_GE(r.pressure_closed.minCoeff(), 0.0);
  EXPECT_LE(r.pressure_closed.maxCoeff(), kPressureMaxCount * kPressureLsb);
  double pad_force = 0;
  for (int p = 0; p < robot::tactile::kPads; ++p)
    for (int k = 0; k < kCellsPerPad; ++k)
      pad_force +=
          r.pressure_closed(p * kCellsPerPad + k) * robot::tactile::PadCells(p)[k].area_cm2;
  EXPECT_GT(pad_force, 0.25) << "the fingertips of a top grasp press their pads";
  EXPECT_LE(pad_force, 1.05 * r.normal_force);
  // closing (<= 3 s), settling, 2 s of lift at 5 cm/s, the margin ramp
  EXPECT_GT(r.simulated_seconds, 2.0);
  std::printf(
      "top grasp %lld: k* %.2f, drift %.1f mm %.1f deg, squeeze %.1f N, %.2f s wall for "
      "%.1f s simulated\n",
      (long long)TopGrasp().id, r.k_star, r.drift_m * 1e3, r.drift_deg, r.normal_force,
      r.wall_seconds, r.simulated_seconds);
}

// The trial must leave the run room: a grasp whose drift through the task exceeds the hold bound
// over the safety factor does not pass, though it held. Here the factor is raised until the bound
// over it is half the drift this grasp shows.
TEST(TaskTrial, AGraspThatDriftsBeyondTheBoundOverTheSafetyFactorDoesNotPass) {
  const TaskTrialResult loose = RunTaskTrial(Lift(Box()), TopGrasp());
  ASSERT_TRUE(loose.passed) << loose.reason;
  ASSERT_GT(loose.drift_m, 0);
  TaskTrialParams strict;
  strict.safety_factor = 2 * core::kHeldMaxDrift / loose.drift_m;
  const TaskTrialResult r = RunTaskTrial(Lift(Box()), TopGrasp(), strict);
  EXPECT_TRUE(r.held_task);
  EXPECT_FALSE(r.passed);
  EXPECT_DOUBLE_EQ(r.drift_m, loose.drift_m);  // the same physics, judged more strictly
  EXPECT_NE(r.reason.find("drifted"), std::string::npos) << r.reason;
}

TEST(TaskTrial, ASlipperyCuboidSlidesOutOfTheSameGrasp) {
  core::ObjectSpec slippery = Box();
  slippery.friction = 0.05;
  const TaskTrialResult r = RunTaskTrial(Lift(slippery), TopGrasp());
  EXPECT_FALSE(r.passed);
  EXPECT_FALSE(r.held_task && r.k_star >= 1.5) << r.reason;
}

TEST(TaskTrial, ACuboidFarHeavierThanTheSqueezeCanHoldIsLost) {
  core::ObjectSpec heavy = Box();
  heavy.mass = 20.0;
  const TaskTrialResult r = RunTaskTrial(Lift(heavy), TopGrasp());
  EXPECT_FALSE(r.held_task) << "k* " << r.k_star;
  EXPECT_FALSE(r.passed);
}

TEST(TaskTrial, APushFarBeyondTheGraspSlipsAtItsPose) {
  TaskTrialSpec spec = Lift(Box());
  core::TaskWrenchSpec push;
  push.wrench << 0, 150, 0, 0, 0, 0;
  spec.user_wrenches = {push};
  const TaskTrialResult r = RunTaskTrial(spec, TopGrasp());
  EXPECT_FALSE(r.held_task);
  EXPECT_NE(r.reason.find("task wrench 0 at task pose 0"), std::string::npos) << r.reason;
}

// The ramp stops at the safety factor (k* is capped there); raised far, it measures the margin.
TEST(TaskTrial, TheMarginGrowsAsTheLoadShrinks) {
  core::ObjectSpec light = Box(), heavier = Box();
  light.mass = 0.3;
  heavier.mass = 1.2;
  TaskTrialParams far;
  far.safety_factor = 10;  // the drift bound over it stays above this grasp's 0.1 mm
  const TaskTrialResult a = RunTaskTrial(Lift(light), TopGrasp(), far);
  const TaskTrialResult b = RunTaskTrial(Lift(heavier), TopGrasp(), far);
  ASSERT_TRUE(a.held_task) << a.reason;
  ASSERT_TRUE(b.held_task) << b.reason;
  EXPECT_LT(b.k_star, far.safety_factor) << "the heavier box slips before the ramp's end";
  EXPECT_GT(a.k_star, b.k_star);
  std::printf("k* %.2f at 0.3 kg, %.2f at 1.2 kg\n", a.k_star, b.k_star);
}

// Stopping the ramp at the safety factor changes no verdict: the physics up to k = factor is the
// same, so the grasp passes with k* = factor exactly when a longer ramp finds k* >= factor.
TEST(TaskTrial, TheRampStopsAtTheSafetyFactor) {
  const TaskTrialResult capped = RunTaskTrial(Lift(Box()), TopGrasp());
  TaskTrialParams longer;
  longer.safety_factor = 4;
  const TaskTrialResult measured = RunTaskTrial(Lift(Box()), TopGrasp(), longer);
  ASSERT_TRUE(capped.passed) << capped.reason;
  EXPECT_EQ(capped.k_star, TaskTrialParams{}.safety_factor);
  EXPECT_GE(measured.k_star, TaskTrialParams{}.safety_factor);
  EXPECT_EQ(capped.drift_m, measured.drift_m);  // the task's drift, before the ramp
  // 1 / margin_rate seconds per unit of k
  EXPECT_NEAR(measured.simulated_seconds - capped.simulated_seconds,
              (std::min(measured.k_star, 4.0) - capped.k_star) / longer.margin_rate, 0.01);
}

TEST(TaskTrial, IsDeterministic) {
  const TaskTrialResult a = RunTaskTrial(Lift(Box()), TopGrasp());
  const TaskTrialResult b = RunTaskTrial(Lift(Box()), TopGrasp());
  EXPECT_EQ(a.k_star, b.k_star);
  EXPECT_EQ(a.drift_m, b.drift_m);
  EXPECT_EQ(a.normal_force, b.normal_force);
}

}  // namespace
}  // namespace wg::sim
