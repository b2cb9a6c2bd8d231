// Gravity compensation and resting objects: the arm holds q0 in joint impedance for 5 s within
// 1 mrad per joint, and the default cuboid rests on the table without drifting.
#include <gtest/gtest.h>

#include "core/scenario.h"
#include "sim/simulation.h"

namespace wg::sim {
namespace {

TEST(Hold, ArmHoldsQ0AndObjectRestsFor5Seconds) {
  const core::Scenario s = core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
  Simulation sim(s);
  const core::Pose X_start = sim.ObjectPose("box");
  double worst = 0;
  for (int i = 0; i < 5000; ++i) {
    sim.Step();
    worst = std::max(worst, (sim.arm_state().q - s.robot.q0).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-3);
  const auto drift = core::ComparePoses(X_start, sim.ObjectPose("box"));
  EXPECT_LT(drift.position, 0.5e-3);
  EXPECT_LT(drift.rotation, 0.1 * M_PI / 180);
  EXPECT_NEAR(sim.time(), 5.0, 1e-9);
}

TEST(Hold, WithoutGravityCompensationTheArmSags) {
  // the same hold with the bias term cancelled by a feed-forward: the arm must visibly sag,
  // which shows that the compensation above is what holds it
  const core::Scenario s = core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
  Simulation sim(s);
  ArmCommand c = sim.arm().command();
  sim.Step();
  for (int i = 0; i < 500; ++i) {
    for (int j = 0; j < 7; ++j) c.tau(j) = -sim.data()->qfrc_bias[sim.arm().dofs()[j]];
    sim.arm().SetCommand(c);
    sim.Step();
  }
  EXPECT_GT((sim.arm_state().q - s.robot.q0).cwiseAbs().maxCoeff(), 5e-3);
}

TEST(Hold, WristSensorReadsTheHandAsWeightless) {
  // at rest with nothing touching the hand, the environment wrench on the hand is zero
  const core::Scenario s = core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
  Simulation sim(s);
  sim.StepFor(0.5);
  const core::Wrench w = sim.WristWrenchE();
  EXPECT_LT(w.head<3>().norm(), 0.05) << w.transpose();
  EXPECT_LT(w.tail<3>().norm(), 0.01) << w.transpose();
  // closing the fingers in the air moves the hand's centre of mass: still nothing touches it
  HandCommand close;
  close.target << 0, 2.0, 2.0, 2.0;
  sim.hand().SetCommand(close);
  sim.StepFor(2.5);
  const core::Wrench c = sim.WristWrenchE();
  EXPECT_LT(c.head<3>().norm(), 0.05) << c.transpose();
  EXPECT_LT(c.tail<3>().norm(), 0.01) << c.transpose();
}

TEST(Hold, WristSensorSeesAPushOnTheHandWithTheRightSign) {
  // a known external force on the palm (xfrc_applied) must come out as that force, in E
  const core::Scenario s = core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
  Simulation sim(s);
  sim.StepFor(0.3);
  const int palm = mj_name2id(sim.model(), mjOBJ_BODY, "hand_palm_link");
  const Eigen::Vector3d f_W(0, 0, -5.0);  // 5 N down, through the palm's centre of mass
  for (int i = 0; i < 3; ++i) sim.data()->xfrc_applied[6 * palm + i] = f_W(i);
  sim.StepFor(1.0);
  const core::Wrench w = sim.WristWrenchE();
  const Eigen::Vector3d f_E = sim.arm_state().X_WE.linear().transpose() * f_W;
  EXPECT_NEAR((w.head<3>() - f_E).norm(), 0, 0.05) << w.transpose() << " vs " << f_E.transpose();
}

}  // namespace
}  // namespace wg::sim
