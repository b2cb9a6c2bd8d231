// The BarrettHand model: coupling, TorqueSwitch breakaway, worm brake, velocity limit, tactile
// pads. Hand-only bench (no gravity, object fixed in the world), see sim/hand_simulation.h.
#include <gtest/gtest.h>

#include <cmath>

#include "robot/barrett_hand.h"
#include "sim/hand_simulation.h"

namespace wg::sim {
namespace {

core::ObjectSpec Box(double x, double y, double z) {
  core::ObjectSpec o;
  o.name = "box";
  o.size << x, y, z;
  o.mass = 0.5;
  o.friction = 0.8;
  return o;
}

// E above the box's top face (approach = -z of the object), F1/F2 towards +y.
core::Pose TopApproach(double height_of_E) {
  core::Pose X = core::Pose::Identity();
  X.linear().col(0) = Eigen::Vector3d(-1, 0, 0);
  X.linear().col(1) = Eigen::Vector3d(0, 1, 0);
  X.linear().col(2) = Eigen::Vector3d(0, 0, -1);
  X.translation() << 0, 0, height_of_E;
  return X;
}
// E beside the +x face (approach = -x of the object).
core::Pose SideApproach(double distance_of_E) {
  core::Pose X = core::Pose::Identity();
  X.linear().col(0) = Eigen::Vector3d(0, 0, 1);
  X.linear().col(1) = Eigen::Vector3d(0, 1, 0);
  X.linear().col(2) = Eigen::Vector3d(-1, 0, 0);
  X.translation() << distance_of_E, 0, 0;
  return X;
}
using robot::barrett::CoupledDistal;
using robot::barrett::kPalmSurface;

HandCommand Close(double current, double velocity = 1.0) {
  HandCommand c;
  c.target << 0, kProximalMax, kProximalMax, kProximalMax;
  c.max_velocity.setConstant(velocity);
  c.max_current.setConstant(current);
  return c;
}

TEST(Hand, FreeClosingFollowsTheCouplingToTheProximalLimit) {
  HandSimulation hs(Box(0.06, 0.06, 0.2));
  hs.PlaceHand(SideApproach(1.0), Eigen::Vector4d::Zero());  // far from the object
  hs.hand().SetCommand(Close(1.5, 1.0));
  double worst_coupling = 0, fastest = 0;
  for (int i = 0; i < 3500; ++i) {
    hs.Step();
    const HandState s = hs.hand_state();
    for (int k = 0; k < 3; ++k) {
      worst_coupling =
          std::max(worst_coupling, std::abs(s.q_distal(k) - CoupledDistal(s.q(k + 1))));
      EXPECT_FALSE(s.broken_away[k]);
    }
    for (int k = 1; k < 4; ++k)
      fastest =
          std::max(fastest, std::abs(hs.data()->qvel[hs.model()->jnt_dofadr[mj_name2id(
                                hs.model(), mjOBJ_JOINT,
                                ("hand_f" + std::to_string(k) + "_proximal_joint").c_str())]]));
  }
  const HandState s = hs.hand_state();
  for (int k = 1; k < 4; ++k) EXPECT_NEAR(s.q(k), kProximalMax, 0.01);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.q_distal(k), CoupledDistal(kProximalMax), 0.01);
  EXPECT_LT(worst_coupling, 2e-3);
  EXPECT_LT(fastest, 1.0 * 1.2);  // the hardware's velocity limit (20 % for the start transient)
  EXPECT_GT(fastest, 0.9);
}

TEST(Hand, BlockedProximalLinksBreakAwayAndTheDistalsKeepClosing) {
  // a wide box whose top face (0.03 m above the palm) blocks the rising proximal links early
  HandSimulation hs(Box(0.16, 0.16, 0.2));
  hs.PlaceHand(TopApproach(0.1 + kPalmSurface + 0.03), Eigen::Vector4d::Zero());
  hs.hand().SetCommand(Close(1.5, 1.0));
  std::array<double, 3> q_at_break{-1, -1, -1}, distal_at_break{};
  for (int i = 0; i < 3000; ++i) {
    hs.Step();
    const HandState s = hs.hand_state();
    for (int k = 0; k < 3; ++k)
      if (s.broken_away[k] && q_at_break[k] < 0) {
        q_at_break[k] = s.q(k + 1);
        distal_at_break[k] = s.q_distal(k);
      }
  }
  const HandState s = hs.hand_state();
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(s.broken_away[k]) << "finger " << k + 1;
    EXPECT_LT(q_at_break[k], 1.0) << "the proximal link must be stopped early by the box";
    EXPECT_NEAR(s.q(k + 1), q_at_break[k], 0.02) << "proximal held by its worm after breakaway";
    EXPECT_GT(s.q_distal(k) - distal_at_break[k], 0.1) << "the distal keeps closing alone";
    EXPECT_GT(s.q_distal(k), CoupledDistal(s.q(k + 1)) + 0.1) << "coupling released";
  }
  // opening re-engages the clutch and restores the coupling
  HandCommand open = Close(1.5, 1.0);
  open.target.setZero();
  hs.hand().SetCommand(open);
  for (int i = 0; i < 3000; ++i) hs.Step();
  const HandState o = hs.hand_state();
  for (int k = 0; k < 3; ++k) {
    EXPECT_FALSE(o.broken_away[k]);
    EXPECT_NEAR(o.q(k + 1), 0.0, 0.02);
    EXPECT_NEAR(o.q_distal(k), CoupledDistal(o.q(k + 1)), 0.01);
  }
}

TEST(Hand, CurrentLimitBoundsTheSqueezeAndTheWormHoldsWithoutCurrent) {
  // side grasp: fingertips on the box's side faces; the squeeze grows with the current limit
  double squeeze[2], held = 0;
  const double currents[2] = {0.3, 0.6};
  for (int c = 0; c < 2; ++c) {
    HandSimulation hs(Box(0.06, 0.06, 0.2));
    hs.PlaceHand(SideApproach(0.03 + kPalmSurface + 0.04), Eigen::Vector4d::Zero());
    // slow closing: the worm locks in any impact overshoot, which would add to the squeeze
    hs.hand().SetCommand(Close(currents[c], 0.3));
    for (int i = 0; i < 6000; ++i) hs.Step();
    squeeze[c] = hs.TotalContactForce();
    // blocked fingers: every motor at its current limit
    for (int k = 1; k < 4; ++k)
      EXPECT_NEAR(hs.hand_state().torque(k), currents[c] * HandControllerParams{}.torque_per_amp,
                  1e-9);
    if (c == 1) {
      // switch the current off: the non-back-drivable worm keeps the fingers closed
      const Eigen::Vector4d q_before = hs.hand_state().q;
      HandCommand off = hs.hand().command();
      off.max_current.setZero();
      hs.hand().SetCommand(off);
      for (int i = 0; i < 1000; ++i) hs.Step();
      held = hs.TotalContactForce();
      EXPECT_LT((hs.hand_state().q - q_before).cwiseAbs().maxCoeff(), 0.01);
    }
  }
  EXPECT_GT(squeeze[0], 1.0);
  // a larger current limit squeezes harder (not exactly in proportion: how the finger torque splits
  // into normal and friction force at a static contact depends on how the contact was reached)
  EXPECT_GT(squeeze[1], 1.4 * squeeze[0]) << squeeze[0] << " " << squeeze[1];
  EXPECT_LT(squeeze[1], 2.2 * squeeze[0]) << squeeze[0] << " " << squeeze[1];
  EXPECT_GT(held, 0.3 * squeeze[1]);
}

TEST(Hand, TactilePadsSeeTheFingertipContactsAndAgreeWithTouchSensors) {
  HandSimulation hs(Box(0.06, 0.06, 0.2));
  hs.PlaceHand(SideApproach(0.03 + kPalmSurface + 0.04), Eigen::Vector4d::Zero());
  hs.hand().SetCommand(Close(0.4, 1.0));
  for (int i = 0; i < 3000; ++i) hs.Step();
  const TactileReading t = hs.tactile();
  for (int pad = 1; pad < 4; ++pad) {
    ASSERT_GT(t.touch_sensor(pad), 0.5) << "fingertip " << pad << " must touch";
    // the sum over the cells equals MuJoCo's own touch sensor of the pad (independent)
    double sensed = 0;
    for (int k = 0; k < kCellsPerPad; ++k)
      sensed += t.pressure(pad * kCellsPerPad + k) * FingertipCells()[k].area_cm2;
    EXPECT_NEAR(sensed, t.touch_sensor(pad), 0.05 * t.touch_sensor(pad)) << "pad " << pad;
    // the box face meets the tip region: some distal rows read, the rows at the pad's base do not
    double near_tip = 0;
    for (int k = 9; k < 24; ++k) near_tip += t.pressure(pad * kCellsPerPad + k);
    EXPECT_GT(near_tip, 0);
    for (int k = 0; k < 6; ++k) EXPECT_EQ(t.pressure(pad * kCellsPerPad + k), 0.0) << "cell " << k;
  }
  EXPECT_EQ(t.touch_sensor(0), 0.0);
  for (int k = 0; k < kCellsPerPad; ++k) EXPECT_EQ(t.pressure(k), 0.0) << "palm cell " << k;
  EXPECT_EQ(t.saturated_cells, 0);
}

TEST(Hand, PalmCellsUnderAPressedFaceReadAndFarCellsDoNot) {
  // the palm pressed 0.01 mm into a small box (0.03 x 0.03 footprint centred on the palm): MuJoCo
  // puts the box-on-box contact points at the four corners (+-15, +-15) mm
  HandSimulation hs(Box(0.03, 0.03, 0.2));
  hs.PlaceHand(TopApproach(0.1 + kPalmSurface - 0.00001), Eigen::Vector4d::Zero());
  for (int i = 0; i < 500; ++i) hs.Step();
  const TactileReading t = hs.tactile();
  ASSERT_GT(t.touch_sensor(0), 0.5);
  double sensed = 0;
  for (int k = 0; k < kCellsPerPad; ++k) sensed += t.pressure(k) * PalmCells()[k].area_cm2;
  EXPECT_NEAR(sensed, t.touch_sensor(0), 0.05 * t.touch_sensor(0));
  int far = 0, near = 0;
  for (int k = 0; k < kCellsPerPad; ++k) {
    const Eigen::Vector3d c = PalmCells()[k].center * 1e3;  // mm
    double nearest = 1e9;
    for (double sx : {-15.0, 15.0})
      for (double sy : {-15.0, 15.0})
        nearest = std::min(nearest, std::hypot(c.x() - sx, c.y() - sy));
    if (nearest > 12.0) {
      EXPECT_EQ(t.pressure(k), 0.0) << "far cell " << k;
      ++far;
    } else if (nearest < 5.0) {
      EXPECT_GT(t.pressure(k), 0.0) << "cell " << k << " next to a contact";
      ++near;
    }
  }
  EXPECT_EQ(near, 4);
  EXPECT_GE(far, 8);
  EXPECT_EQ(t.saturated_cells, 0);
}

}  // namespace
}  // namespace wg::sim
