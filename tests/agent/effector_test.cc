// The virtual effectors and the plan executor against fake hardware (no MuJoCo).
#include <gtest/gtest.h>

#include <cmath>

#include "agent/gripper_effector.h"
#include "agent/manipulator_effector.h"
#include "agent/plan_executor.h"
#include "core/interpolation.h"
#include "fakes.h"

namespace wg::agent {
namespace {

constexpr double kDt = 0.001;

TEST(Trapezoid, TimingMatchesTheClosedForm) {
  // reaches vmax: T = d / v + v / a
  const core::Trapezoid p = core::Trapezoid::Make(2.0, 1.0, 4.0);
  EXPECT_NEAR(p.Duration(), 2.0 / 1.0 + 1.0 / 4.0, 1e-12);
  EXPECT_NEAR(p.Position(p.Duration()), 2.0, 1e-12);
  EXPECT_NEAR(p.Position(p.Duration() / 2), 1.0, 1e-12);  // symmetric
  // triangle: T = 2 sqrt(d / a), peak velocity sqrt(d a)
  const core::Trapezoid t = core::Trapezoid::Make(0.1, 1.0, 4.0);
  EXPECT_NEAR(t.Duration(), 2 * std::sqrt(0.1 / 4.0), 1e-12);
  EXPECT_NEAR(t.Velocity(t.Duration() / 2), std::sqrt(0.1 * 4.0), 1e-9);
}

TEST(GripperEffector, ProfileNeverExceedsTheMaximumVelocityAndEndsOnTime) {
  testing::FakeHand hand;
  GripperEffector e_gr(hand);
  core::MoveGripperAction a;
  a.q << 0.5, 2.0, 1.0, 1.5;
  a.qdot << 0.5, 1.0, 0.8, 1.2;
  e_gr.StartMove(a, 0.0);
  double t = 0, t_done = -1;
  Eigen::Vector4d previous = hand.Read().q;
  for (int i = 0; i < 5000 && t_done < 0; ++i) {
    if (e_gr.Step(t).state == EffectorState::kDone) t_done = t;
    for (int k = 0; k < 4; ++k) EXPECT_LE(std::abs(e_gr.profile_velocity(k)), a.qdot(k) + 1e-12);
    hand.Advance(kDt);
    t += kDt;
    const Eigen::Vector4d q = hand.Read().q;
    for (int k = 0; k < 4; ++k)
      EXPECT_LE(std::abs(q(k) - previous(k)) / kDt, a.qdot(k) * 1.05 + 1e-9);
    previous = q;
  }
  // the slowest joint: F1, 2.0 rad at 1.0 rad/s with 8 rad/s^2: T = 2 + 1/8; then 0.1 s of
  // stillness
  ASSERT_GT(t_done, 0);
  EXPECT_NEAR(t_done, 2.0 + 1.0 / 8.0 + 0.1, 0.01);
  EXPECT_NEAR((hand.Read().q - a.q).norm(), 0, 1e-9);
}

TEST(GripperEffector, GraspFailsNamingTheFingerInTheAir) {
  testing::FakeHand hand;
  hand.obstacle_ << 1.0, 10.0, 1.2;  // F2 closes freely: no contact
  GripperEffector e_gr(hand);
  core::MoveGripperAction a;
  a.q << 0, 2.0, 2.0, 2.0;
  a.qdot.setConstant(2.0);
  e_gr.StartMove(a, 0.0);
  double t = 0;
  while (e_gr.Step(t).state != EffectorState::kDone && t < 10) hand.Advance(kDt), t += kDt;
  const GraspCheck g = e_gr.Grasp();
  EXPECT_FALSE(g.ok);
  EXPECT_TRUE(g.finger_contact[0]);
  EXPECT_FALSE(g.finger_contact[1]);
  EXPECT_TRUE(g.finger_contact[2]);
  EXPECT_NE(g.reason.find("finger F2 has no contact"), std::string::npos) << g.reason;
  EXPECT_EQ(g.reason.find("F1"), std::string::npos);
}

TEST(ManipulatorEffector, JointMotionPassesThroughTheWaypointsWithTheirVelocities) {
  testing::FakeArm arm;
  ManipulatorEffector e_man(arm);
  core::MoveJointAction a;
  core::JointWaypoint w1, w2;
  w1.q << 0.3, 0.2, 0, -0.5, 0, 0.4, 0.1;
  w1.qdot << 0.1, 0, 0, 0, 0, 0, 0;
  w1.t = 1.0;
  w2.q << 0.5, 0.4, 0.1, -0.7, 0.2, 0.6, 0.3;
  w2.t = 1.5;
  a.s_q = {w1, w2};
  e_man.StartJoint(a, 0.0);
  double t = 0;
  for (; t < 1.0 - 1e-9; t += kDt) e_man.Step(t), arm.Advance(kDt);
  e_man.Step(1.0);
  EXPECT_NEAR((arm.setpoint().q_d - w1.q).norm(), 0, 1e-9);
  EXPECT_NEAR((arm.setpoint().qdot_d - w1.qdot).norm(), 0, 1e-9);
  t = 1.0;
  EffectorStatus s;
  for (int i = 0; i < 3000; ++i) {
    s = e_man.Step(t);
    arm.Advance(kDt);
    t += kDt;
    if (s.state == EffectorState::kDone) break;
  }
  EXPECT_EQ(s.state, EffectorState::kDone);
  EXPECT_NEAR((arm.setpoint().q_d - w2.q).norm(), 0, 1e-9);
  EXPECT_TRUE(arm.setpoint().qdot_d.isZero());  // comes to rest at the end
}

TEST(ManipulatorEffector, TheNullSpaceTargetFollowsThePlannedConfigurations) {
  testing::FakeArm arm;
  arm.reading().q << 0.1, 0.5, 0, -1.4, 0, 1.2, 0;
  ManipulatorEffector e_man(arm);
  const Vector7 q_start = arm.reading().q;
  core::MoveTaskAction a;
  core::TaskWaypoint planned, unplanned;
  planned.X_WE = arm.reading().X_WE;
  planned.t = 1.0;
  planned.q = (Vector7() << 0.3, 0.4, -0.6, -1.3, 0.2, 1.1, 0.5).finished();
  unplanned.X_WE = planned.X_WE;
  unplanned.t = 1.0;
  a.s_r = {planned, unplanned};
  e_man.StartTask(a, 0.0);
  e_man.Step(0.0);
  EXPECT_EQ(arm.setpoint().q_null, q_start);
  double t = 0;
  for (; t < 0.5 - 1e-9; t += kDt) e_man.Step(t), arm.Advance(kDt);
  e_man.Step(0.5);  // halfway to the planned configuration
  EXPECT_NEAR((arm.setpoint().q_null - 0.5 * (q_start + *planned.q)).norm(), 0, 1e-9);
  for (t = 0.5; t < 1.5 + 1e-9; t += kDt) e_man.Step(t), arm.Advance(kDt);
  // a waypoint without a configuration keeps the last one
  EXPECT_NEAR((arm.setpoint().q_null - *planned.q).norm(), 0, 1e-9);
}

TEST(ManipulatorEffector, BlockedJointRaisesTheToleranceErrorAndStops) {
  testing::FakeArm arm;
  arm.Block(3, -0.2);  // joint 4 cannot go below -0.2 rad
  ManipulatorEffector e_man(arm);
  core::MoveJointAction a;
  core::JointWaypoint w;
  w.q << 0, 0, 0, -1.0, 0, 0, 0;
  w.t = 2.0;
  a.s_q = {w};
  e_man.StartJoint(a, 0.0);
  EffectorStatus s;
  double t = 0;
  for (int i = 0; i < 3000 && s.state != EffectorState::kError; ++i)
    s = e_man.Step(t), arm.Advance(kDt), t += kDt;
  ASSERT_EQ(s.state, EffectorState::kError);
  EXPECT_NE(s.reason.find("joint 4 (arm_3_joint) tracking error"), std::string::npos) << s.reason;
  // it stopped commanding the motion: the setpoint holds where the arm is
  const Vector7 held = arm.setpoint().q_d;
  for (int i = 0; i < 100; ++i) e_man.Step(t), arm.Advance(kDt), t += kDt;
  EXPECT_EQ(arm.setpoint().q_d, held);
  EXPECT_NEAR(held(3), -0.2, 1e-9);
}

TEST(ManipulatorEffector, EstimatesTheToolWrenchFromJointTorques) {
  testing::FakeArm arm;
  // a Jacobian of full row rank; an external force F on E gives tau_ext = -J^T F... measured as
  // tau_measured - tau_model = -J^T F (the motors hold it)
  Eigen::Matrix<double, 6, 7> J;
  J << 1, 0, 0, 0.2, 0, 0, 0.1, 0, 1, 0, 0, 0.3, 0, 0, 0, 0, 1, 0, 0, 0.5, 0, 0, 0, 0, 1, 0, 0, 0.2,
      0.1, 0, 0, 0, 1, 0, 0, 0, 0.1, 0, 0, 0, 1, 0.3;
  arm.reading().J_WE = J;
  arm.reading().X_WE.linear() =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  core::Wrench F_W;
  F_W << 0, 0, -4.905, 0.1, 0, 0;  // the weight of 0.5 kg and a small moment, world frame
  arm.tau_ext_ = -J.transpose() * F_W;
  arm.Advance(kDt);
  ManipulatorEffector e_man(arm);
  e_man.HoldHere();
  e_man.Step(0.0);
  const core::Wrench w = e_man.EstimatedToolWrench();
  // in E: world z stays z; the world x moment appears about E's -y (E is turned 90 deg about z)
  EXPECT_NEAR(w(2), -4.905, 1e-9);
  EXPECT_NEAR(w(4), -0.1, 1e-9);
}

TEST(PlanExecutor, RunsActionsInOrderAndReportsTheFailingAction) {
  testing::FakeArm arm;
  testing::FakeHand hand;
  hand.obstacle_ << 1.0, 1.0, 10.0;  // F3 misses the object
  ManipulatorEffector e_man(arm);
  GripperEffector e_gr(hand);
  PlanExecutor exec(e_man, e_gr);
  core::Plan plan;
  core::MoveJointAction mj;
  core::JointWaypoint w;
  w.q << 0.1, 0, 0, 0, 0, 0, 0;
  w.t = 0.5;
  mj.s_q = {w};
  core::MoveGripperAction close;
  close.q << 0, 1.5, 1.5, 1.5;
  plan.actions = {mj, close, core::GraspAction{}, mj};
  exec.Start(plan, 0.0);
  double t = 0;
  ExecutionStatus s;
  for (int i = 0; i < 20000; ++i) {
    s = exec.Step(t);
    if (s.state != ExecutionState::kRunning) break;
    arm.Advance(kDt);
    hand.Advance(kDt);
    t += kDt;
  }
  ASSERT_EQ(s.state, ExecutionState::kFailed);
  EXPECT_EQ(s.action, 2);
  EXPECT_NE(s.reason.find("action 2 (Grasp): finger F3 has no contact"), std::string::npos)
      << s.reason;
  ASSERT_TRUE(exec.grasp().has_value());
  EXPECT_GT(t, 0.5);  // the MoveJoint and the MoveGripper ran first
}

}  // namespace
}  // namespace wg::agent
