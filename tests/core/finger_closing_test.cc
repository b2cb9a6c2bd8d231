#include "core/finger_closing.h"

#include <gtest/gtest.h>

#include "robot/barrett_hand.h"

namespace wg::core {
namespace {

// From lift_up's preshape (every finger at 0.5 rad) to contacts that differ by 0.26 rad.
const Eigen::Vector4d kPreshape(0, 0.5, 0.5, 0.5);
const Eigen::Vector4d kContact(0.05, 1.056, 1.056, 1.314);

TEST(FingerClosing, EveryFingerArrivesShortOfItsContactAtTheSameTime) {
  const FingerClosing c = PlanFingerClosing(kPreshape, kContact, FingerClosingParams{});
  const double time_f3 = (c.reach.q(3) - kPreshape(3)) / c.reach.qdot(3);
  for (int f = 1; f < 4; ++f) {
    EXPECT_NEAR(c.reach.q(f), kContact(f) - 0.1, 1e-12) << f;
    EXPECT_NEAR((c.reach.q(f) - kPreshape(f)) / c.reach.qdot(f), time_f3, 1e-12) << f;
  }
  // the longest travel goes at the full speed: F3's 0.714 rad in 1.428 s
  EXPECT_DOUBLE_EQ(c.reach.qdot(3), 0.5);
  EXPECT_NEAR(time_f3, 0.714 / 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(c.reach.q(0), kContact(0));
}

TEST(FingerClosing, TheSqueezeGoesBeyondTheContactsAtOneSpeed) {
  const FingerClosing c = PlanFingerClosing(kPreshape, kContact, FingerClosingParams{});
  for (int f = 1; f < 4; ++f) {
    EXPECT_NEAR(c.squeeze.q(f), kContact(f) + 0.35, 1e-12) << f;
    EXPECT_DOUBLE_EQ(c.squeeze.qdot(f), 0.5) << f;
    EXPECT_DOUBLE_EQ(c.squeeze.current(f), 0.8) << f;
    EXPECT_DOUBLE_EQ(c.reach.current(f), 0.8) << f;
  }
  // both moves start from where the previous one ended: the squeeze's travel is margin + squeeze
  for (int f = 1; f < 4; ++f) EXPECT_NEAR(c.squeeze.q(f) - c.reach.q(f), 0.45, 1e-12);
}

TEST(FingerClosing, AFingerAlreadyWithinTheMarginStaysAndTheSqueezeStopsAtTheJointLimit) {
  const Eigen::Vector4d from(0, 1.0, 0.5, 0.5);
  const Eigen::Vector4d contact(0, 1.05, 1.0, 2.3);
  const FingerClosing c = PlanFingerClosing(from, contact, FingerClosingParams{});
  EXPECT_DOUBLE_EQ(c.reach.q(1), 1.0);  // 0.05 rad from its contact: does not move first
  EXPECT_DOUBLE_EQ(c.reach.qdot(1), 0.5);
  EXPECT_NEAR(c.reach.q(3), 2.2, 1e-12);
  EXPECT_DOUBLE_EQ(c.reach.qdot(3), 0.5);
  EXPECT_NEAR(c.reach.qdot(2), 0.5 * 0.4 / 1.7, 1e-12);
  EXPECT_DOUBLE_EQ(c.squeeze.q(3), robot::barrett::kProximalMax);
}

}  // namespace
}  // namespace wg::core
