// Plan execution on the simulated hardware: tracking bounds of e_man in both modes, tolerance
// errors, Grasp in the air, and the shipped top-grasp plan lifting the paper's cuboid.
#include <gtest/gtest.h>

#include <cmath>

#include "agent/gripper_effector.h"
#include "agent/manipulator_effector.h"
#include "agent/plan_executor.h"
#include "core/plan.h"
#include "core/scenario.h"
#include "sim/agent_hardware.h"
#include "sim/simulation.h"

namespace wg::sim {
namespace {

struct Bench {
  core::Scenario scenario = core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
  Simulation sim{scenario};
  SimArm arm{sim};
  SimHand hand{sim};
  agent::ManipulatorEffector e_man{arm};
  agent::GripperEffector e_gr{hand};
  agent::PlanExecutor exec{e_man, e_gr};
};

TEST(Execution, JointTrajectoryIsTrackedAndSettlesWithin2Mrad) {
  Bench b;
  core::MoveJointAction a;
  const Vector7 q0 = b.scenario.robot.q0;
  Vector7 d1, d2;
  d1 << 0.3, -0.2, 0.3, 0.3, -0.4, 0.3, 0.5;
  d2 << -0.2, 0.1, -0.2, 0.2, 0.3, -0.2, -0.4;
  a.s_q = {
      {q0 + d1, (d2 - d1) * 0.2, 1.5}, {q0 + d2, Vector7::Zero(), 1.5}, {q0, Vector7::Zero(), 1.0}};
  b.e_man.StartJoint(a, 0.0);
  double worst = 0;
  while (b.e_man.Step(b.sim.time()).state == agent::EffectorState::kRunning) {
    b.sim.Step();
    worst = std::max(worst, (b.e_man.setpoint().q_d - b.sim.arm_state().q).cwiseAbs().maxCoeff());
  }
  ASSERT_EQ(b.e_man.status().state, agent::EffectorState::kDone) << b.e_man.status().reason;
  for (int i = 0; i < 1000; ++i) b.e_man.Step(b.sim.time()), b.sim.Step();
  // stated bound: 10 mrad while moving up to ~0.6 rad/s with the default 1000..200 Nm/rad
  EXPECT_LT(worst, 0.010) << "largest tracking error " << worst;
  EXPECT_LT((b.sim.arm_state().q - q0).cwiseAbs().maxCoeff(), 2e-3);
  std::printf("joint tracking: largest error %.4f rad, final %.5f rad\n", worst,
              (b.sim.arm_state().q - q0).cwiseAbs().maxCoeff());
}

TEST(Execution, CartesianLineIsFollowedWithTheOrientationHeld) {
  Bench b;
  b.sim.StepFor(0.2);
  const core::Pose X0 = b.sim.arm_state().X_WE;
  core::MoveTaskAction a;
  core::Pose X1 = X0;
  X1.translation() += Eigen::Vector3d(0, 0.2, 0);
  a.s_r = {{X1, 2.0, std::nullopt}};
  b.e_man.StartTask(a, b.sim.time());
  double off_line = 0, rot = 0;
  while (b.e_man.Step(b.sim.time()).state == agent::EffectorState::kRunning) {
    b.sim.Step();
    const core::Pose X = b.sim.arm_state().X_WE;
    const Eigen::Vector3d d = X.translation() - X0.translation();
    off_line =
        std::max(off_line, Eigen::Vector2d(d.x(), d.z()).norm());  // distance from the y line
    rot = std::max(rot, core::RotationDistance(X.linear(), X0.linear()));
  }
  ASSERT_EQ(b.e_man.status().state, agent::EffectorState::kDone) << b.e_man.status().reason;
  EXPECT_LT((b.sim.arm_state().X_WE.translation() - X1.translation()).norm(), 0.002);
  // stated bounds: 3 mm off the line, 1 deg of rotation (1000 N/m, 300 Nm/rad)
  EXPECT_LT(off_line, 0.003);
  EXPECT_LT(rot, 1.0 * M_PI / 180);
  std::printf("cartesian line: %.2f mm off the line, %.3f deg rotation\n", off_line * 1e3,
              rot * 180 / M_PI);
}

TEST(Execution, MotionBlockedByTheTableRaisesTheToleranceErrorAndStops) {
  Bench b;
  b.sim.StepFor(0.1);
  core::MoveTaskAction a;
  core::Pose X = b.sim.arm_state().X_WE;
  X.translation().z() = 0.70;  // below the table top (0.75 m)
  a.s_r = {{X, 3.0, std::nullopt}};
  b.e_man.StartTask(a, b.sim.time());
  while (b.e_man.Step(b.sim.time()).state == agent::EffectorState::kRunning && b.sim.time() < 5)
    b.sim.Step();
  ASSERT_EQ(b.e_man.status().state, agent::EffectorState::kError);
  EXPECT_NE(b.e_man.status().reason.find("hand position error"), std::string::npos)
      << b.e_man.status().reason;
  EXPECT_NE(b.e_man.status().reason.find("world z"), std::string::npos) << b.e_man.status().reason;
  // it stops commanding the motion: the arm stays where it was stopped
  const Vector7 q_stop = b.sim.arm_state().q;
  for (int i = 0; i < 500; ++i) b.e_man.Step(b.sim.time()), b.sim.Step();
  EXPECT_LT((b.sim.arm_state().q - q_stop).cwiseAbs().maxCoeff(), 0.01);
  EXPECT_GT(b.sim.arm_state().X_WE.translation().z(), 0.75);
}

TEST(Execution, GraspWithTheFingersInTheAirFailsNamingThem) {
  Bench b;
  core::Plan plan = core::ParsePlan(
      "actions:\n  - MoveGripper: {q: [0, 1.2, 1.2, 1.2], qdot: [2, 2, 2, 2], current: [1, 1, 1, "
      "1]}\n"
      "  - Grasp: {}\n",
      "test");
  b.exec.Start(plan, 0);
  while (b.exec.Step(b.sim.time()).state == agent::ExecutionState::kRunning && b.sim.time() < 5)
    b.sim.Step();
  ASSERT_EQ(b.exec.status().state, agent::ExecutionState::kFailed);
  EXPECT_EQ(b.exec.status().action, 1);
  for (const char* f : {"F1", "F2", "F3"})
    EXPECT_NE(b.exec.status().reason.find(std::string("finger ") + f + " has no contact"),
              std::string::npos)
        << b.exec.status().reason;
}

TEST(Execution, ShippedTopGraspPlanLiftsAndHoldsTheCuboid) {
  Bench b;
  const core::Plan plan =
      core::LoadPlan(std::string(WG_SOURCE_DIR) + "/scenes/lift_up_top_grasp.plan.yaml");
  const double m = b.scenario.objects[0].mass;
  const core::Pose X_WO0 = b.sim.ObjectPose("box");
  b.exec.Start(plan, 0);
  double f_free = 0;
  int n_free = 0;
  core::Pose X_EO_grasp;
  bool grasped = false;
  while (b.exec.Step(b.sim.time()).state == agent::ExecutionState::kRunning && b.sim.time() < 30) {
    // the free hand, on its way down (action 2, the approach): the force estimate's zero
    if (b.exec.status().action == 2) {
      f_free += b.e_man.EstimatedToolWrench().head<3>().norm(), ++n_free;
    }
    if (b.exec.grasp() && !grasped) {
      grasped = true;
      X_EO_grasp = b.sim.arm_state().X_WE.inverse() * b.sim.ObjectPose("box");
    }
    b.sim.Step();
  }
  ASSERT_EQ(b.exec.status().state, agent::ExecutionState::kSucceeded) << b.exec.status().reason;
  // hold for 3 s, averaging the force estimate over the last 0.5 s
  core::Wrench f_hold = core::Wrench::Zero();
  for (int i = 0; i < 3000; ++i) {
    b.exec.Step(b.sim.time());
    b.sim.Step();
    if (i >= 2500) f_hold += b.e_man.EstimatedToolWrench() / 500.0;
  }
  const core::Pose X_WO = b.sim.ObjectPose("box");
  const double lifted = X_WO.translation().z() - X_WO0.translation().z();
  // 0.1 m commanded; the 500 N/m grasping stiffness sags under the load by ~m g / K + hand effects
  EXPECT_NEAR(lifted, 0.10, 0.01);
  const auto drift = core::ComparePoses(X_EO_grasp, b.sim.arm_state().X_WE.inverse() * X_WO);
  EXPECT_LT(drift.position, 0.005);
  EXPECT_LT(drift.rotation, 3.0 * M_PI / 180);
  // the load-data determination after Grasp found the object's weight from the joint torques,
  // and the controller's model carries it: what is left of the estimated tool force is the
  // difference between the identified and the true load, and the wrist F/T sensor (the
  // simulator's truth) sees the whole weight pulling the hand down along world z
  ASSERT_TRUE(b.exec.load() && b.exec.load()->estimate.ok);
  EXPECT_NEAR(b.exec.load()->estimate.mass, m, 0.1 * m);
  const double rise = f_hold.head<3>().norm() - f_free / std::max(1, n_free);
  EXPECT_NEAR(rise, 0, 0.15 * m * 9.81) << "hold " << f_hold.transpose();
  const core::Wrench truth = b.sim.WristWrenchE();
  const Eigen::Vector3d truth_W = b.sim.arm_state().X_WE.linear() * truth.head<3>();
  EXPECT_NEAR(truth_W.z(), -m * 9.81, 0.15 * m * 9.81) << truth.transpose();
  const Eigen::Vector3d load_W(0, 0, -b.exec.load()->estimate.mass * 9.81);
  EXPECT_NEAR((truth_W - load_W - b.sim.arm_state().X_WE.linear() * f_hold.head<3>()).norm(), 0,
              0.15 * m * 9.81)
      << truth.transpose();
  std::printf(
      "top grasp: lifted %.1f mm, drift %.2f mm / %.2f deg, tool force left %.2f N (m g = %.2f "
      "N)\n",
      lifted * 1e3, drift.position * 1e3, drift.rotation * 180 / M_PI, rise, m * 9.81);
}

}  // namespace
}  // namespace wg::sim
