// The physics grasp benchmark: a generated top grasp of the paper's cuboid, pulled along gravity,
// holds more than the cuboid's weight; with a tenth of the motor current it slips much earlier.
#include "sim/grasp_benchmark.h"

#include <gtest/gtest.h>

#include "common/paper_cuboid.h"
#include "sim/grasp_generator.h"

namespace wg::sim {
namespace {

core::ObjectSpec Box() { return testing::PaperCuboid(); }

TEST(GraspBenchmark, TopGraspHoldsTheWeightAndSlipsEarlierWithLessSqueeze) {
  GeneratorParams params;
  params.rolls_deg = {0};
  params.standoffs = {0.04};
  GraspGenerator generator(Box(), params);
  std::optional<grasp::GraspRecord> top;
  for (const auto& c : EnumerateCandidates(Box(), params)) {
    // the +z face, the hand's fingers across the box (spread 0)
    if (c.face != 4 || params.preshapes[c.preshape](0) != 0) continue;
    const grasp::CandidateResult r = generator.Simulate(c);
    if (r.grasp && r.grasp->gws.force_closure) {
      top = r.grasp;
      break;
    }
  }
  ASSERT_TRUE(top.has_value()) << "no force-closure top grasp among the candidates";
  HandSimulation hs(Box(), true);
  const Eigen::Vector3d gravity_O(0, 0, -1);
  const GraspTrial strong = RunGraspTrial(hs, *top, gravity_O);
  ASSERT_TRUE(strong.valid) << strong.reason;
  EXPECT_GT(strong.normal_force, 5.0);
  EXPECT_GT(strong.wq_unit, 0.0);  // force closure: it resists a pull in every direction
  EXPECT_GT(strong.slip_force, 0.5 * 9.81) << "the grasp must hold the cuboid's weight";
  GraspTrialParams weak_params;
  weak_params.close_current = 0.15;
  const GraspTrial weak = RunGraspTrial(hs, *top, gravity_O, weak_params);
  ASSERT_TRUE(weak.valid) << weak.reason;
  EXPECT_LT(weak.normal_force, strong.normal_force);
  EXPECT_LT(weak.slip_force, strong.slip_force);
  std::printf("top grasp %lld: N %.1f / %.1f N, slip %.1f / %.1f N (predicted %.1f / %.1f N)\n",
              (long long)top->id, strong.normal_force, weak.normal_force, strong.slip_force,
              weak.slip_force, strong.predicted_force, weak.predicted_force);
}

}  // namespace
}  // namespace wg::sim
