// Gravity compensation and resting objects: the arm holds q0 in joint impedance for 5 s within
// 1 mrad per joint, and the default cuboid rests on the table without drifting. The wrist F/T
// reading: zero on a hand touching nothing, a push on the palm with its sign, and, computed when
// read, MuJoCo's own force and torque sensors bit for bit.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/scenario.h"
#include "sim/mujoco_handle.h"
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

// The composed model has no force or torque sensor (scene_composer.cc, RemoveWristForceTorque);
// the same model with them, stepped from the simulation's state with its controls, must read
// what WristForceTorqueS computes, while the fingers close, a push acts on the palm and the arm
// moves.
TEST(Hold, TheWristReadingComputedWhenReadIsMuJoCosSensorsBitForBit) {
  const core::Scenario s = core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
  Simulation sim(s);
  std::string xml = sim.composed().xml;
  ASSERT_EQ(xml.find("<force"), std::string::npos) << "the composed model has a force sensor";
  xml.insert(xml.rfind("</mujoco>"), R"(<sensor><force name="t_force" site="hand_ft_site"/>
    <torque name="t_torque" site="hand_ft_site"/></sensor>)");
  ModelPtr m2 = CompileModel(xml, sim.composed().files, "with sensors");
  DataPtr d2(mj_makeData(m2.get()));
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  ASSERT_EQ(m2->nv, m->nv);
  ASSERT_EQ(m2->nsensordata, m->nsensordata + 6);
  const int force = m2->sensor_adr[mj_name2id(m2.get(), mjOBJ_SENSOR, "t_force")];
  const int torque = m2->sensor_adr[mj_name2id(m2.get(), mjOBJ_SENSOR, "t_torque")];
  HandCommand close;
  close.target << 0.3, 2.0, 2.0, 2.0;
  sim.hand().SetCommand(close);
  ArmCommand reach = sim.arm().command();
  reach.q_d(1) += 0.2;
  sim.arm().SetCommand(reach);
  const int palm = mj_name2id(m, mjOBJ_BODY, "hand_palm_link");
  sim.data()->xfrc_applied[6 * palm + 1] = 3.0;
  auto copy = [](mjtNum* to, const mjtNum* from, int n) { std::copy(from, from + n, to); };
  for (int i = 0; i < 1500; ++i) {
    copy(d2->qpos, d->qpos, m->nq);
    copy(d2->qvel, d->qvel, m->nv);
    copy(d2->qacc_warmstart, d->qacc_warmstart, m->nv);
    copy(d2->xfrc_applied, d->xfrc_applied, 6 * m->nbody);
    std::copy(m->eq_active, m->eq_active + m->neq, m2->eq_active);  // the hand's couplings
    d2->time = d->time;
    sim.Step();
    copy(d2->ctrl, d->ctrl, m->nu);
    mj_step(m2.get(), d2.get());
    ASSERT_TRUE(std::equal(d->qpos, d->qpos + m->nq, d2->qpos)) << "not stepped alike at " << i;
    const core::Wrench w = sim.WristForceTorqueS();
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(w(k), d2->sensordata[force + k]) << "force " << k << " at step " << i;
      ASSERT_EQ(w(3 + k), d2->sensordata[torque + k]) << "torque " << k << " at step " << i;
    }
  }
  EXPECT_GT(sim.WristForceTorqueS().head<3>().norm(), 1.0);  // the hand's weight and the push
}

}  // namespace
}  // namespace wg::sim
