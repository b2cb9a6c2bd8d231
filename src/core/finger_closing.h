// How the BarrettHand's fingers close on an object: one source for the planner's plan and the
// hand-only task trial, so that the trial closes as the agent does.
//
// From the preshape the fingers travel different angles to their contacts (on lift_up's top grasp
// F3 travels 0.26 rad more than F1 and F2). Closed at one speed, the first fingers to touch push
// the object alone until the last arrives (0.5 s there). A free object slides into the hand, but
// one standing on the table is held at its base by friction and tips instead: 4 degrees and 11 mm
// in the hand on lift_up, which the carry then takes to the task pose. So the fingers close in two
// moves: each at its own speed to `reach_margin` short of the grasp's contact angle, all arriving
// together, then at one speed to `squeeze` beyond it, so they touch within a few milliseconds of
// each other and squeeze alike.
#pragma once

#include <Eigen/Core>

#include "core/plan.h"

namespace wg::core {

struct FingerClosingParams {
  double velocity = 0.5;         // [rad/s] the fastest finger's, and every finger's when squeezing
  double current = 0.8;          // [A] the fingers' current limit in both moves
  double spread_velocity = 1.0;  // [rad/s] the spread goes to q_gr's angle in the first move
  double spread_current = 1.5;   // [A]
  double squeeze = 0.35;         // [rad] commanded beyond q_gr (the paper: +20 deg)
  // [rad] short of q_gr where the first move ends: above the fingers' contact-angle error from a
  // few millimetres of perception or arm error (about 0.015 rad per millimetre at the fingertip)
  double reach_margin = 0.1;
};

struct FingerClosing {
  MoveGripperAction reach;    // to reach_margin short of every contact, arriving together
  MoveGripperAction squeeze;  // then on, at one speed, to squeeze beyond q_gr
};

// The two moves from the hand configuration q_from (spread, F1, F2, F3) to the grasp's q_gr. A
// finger already within reach_margin of its contact does not move in the first.
FingerClosing PlanFingerClosing(const Eigen::Vector4d& q_from, const Eigen::Vector4d& q_gr,
                                const FingerClosingParams& p);

}  // namespace wg::core
