// B_grver's pad test against hand-computed pad forces, centroids and shifts.
#include "agent/tactile_verification.h"

#include <gtest/gtest.h>

#include <cmath>

namespace wg::agent {
namespace {

namespace tac = robot::tactile;

// A pressure p on one cell of a pad.
TactileVector OneCell(int pad, int cell, double pressure) {
  TactileVector v = TactileVector::Zero();
  v(pad * tac::kCellsPerPad + cell) = pressure;
  return v;
}

TEST(TactileVerification, PadForceAndCentroidAreTheAreaWeightedSums) {
  TactileVector v = TactileVector::Zero();
  v.segment<tac::kCellsPerPad>(tac::kCellsPerPad).setConstant(2.0);  // F1, uniform 2 N/cm^2
  double area = 0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const tac::Cell& c : tac::FingertipCells())
    area += c.area_cm2, moment += c.area_cm2 * c.center;
  const auto pads = SummarisePads(v, 0.25);
  EXPECT_NEAR(pads[1].force, 2.0 * area, 1e-12);
  EXPECT_LT((pads[1].centroid - moment / area).norm(), 1e-12);
  EXPECT_TRUE(pads[1].contact);
  EXPECT_FALSE(pads[0].contact);
  EXPECT_EQ(pads[2].force, 0.0);
}

TEST(TactileVerification, IdenticalReadingsHold) {
  const TactileVector a = OneCell(2, 4, 10.0) + OneCell(3, 7, 8.0);
  const VerificationResult r = VerifyGrasp(a, a, VerificationParams{});
  EXPECT_TRUE(r.held) << r.reason;
  EXPECT_EQ(r.distance, 0.0);
  EXPECT_EQ(r.pads[2].shift, 0.0);
}

TEST(TactileVerification, AContactThatMovesTwoRowsAlongTheFingerIsASlip) {
  // cells 3 * row + column: row 0 -> row 2 is 12.0 mm along the finger (22.25 -> 34.25 mm, 0.09 mm
  // across)
  const TactileVector a = OneCell(1, 1, 10.0);
  const TactileVector b =
      OneCell(1, 7, 10.0 * tac::FingertipCells()[1].area_cm2 / tac::FingertipCells()[7].area_cm2);
  const VerificationResult r = VerifyGrasp(a, b, VerificationParams{});
  EXPECT_NEAR(r.pads[1].shift, std::hypot(0.012, 0.00009), 1e-9);
  EXPECT_FALSE(r.held);
  EXPECT_NE(r.reason.find("pad F1: the pressure centre moved 12.0 mm (at most 10.0 mm)"),
            std::string::npos)
      << r.reason;
  // one row (6.0 mm) is within the default and a slip for a tighter threshold
  const TactileVector one_row =
      OneCell(1, 4, 10.0 * tac::FingertipCells()[1].area_cm2 / tac::FingertipCells()[4].area_cm2);
  EXPECT_TRUE(VerifyGrasp(a, one_row, VerificationParams{}).held);
  VerificationParams tight;
  tight.max_centroid_shift = 0.005;
  EXPECT_FALSE(VerifyGrasp(a, one_row, tight).held);
}

TEST(TactileVerification, LoadRedistributionWithinAFactorHoldsALostPadDoesNot) {
  const TactileVector a = OneCell(1, 4, 10.0) + OneCell(2, 4, 10.0);
  const TactileVector halved = OneCell(1, 4, 5.0) + OneCell(2, 4, 20.0);
  EXPECT_TRUE(VerifyGrasp(a, halved, VerificationParams{}).held);
  const TactileVector lost = OneCell(1, 4, 1.0) + OneCell(2, 4, 20.0);  // a tenth of alpha
  const VerificationResult r = VerifyGrasp(a, lost, VerificationParams{});
  EXPECT_FALSE(r.held);
  EXPECT_NE(r.reason.find("pad F1 lost its contact"), std::string::npos) << r.reason;
}

TEST(TactileVerification, NewContactsAfterTheGraspAreNoSlip) {
  // a pad that did not touch at the grasp and touches now (the palm meets the object as the
  // load comes on) is no sign of a loss
  const TactileVector a = OneCell(1, 4, 10.0);
  EXPECT_TRUE(VerifyGrasp(a, a + OneCell(0, 10, 5.0), VerificationParams{}).held);
}

TEST(TactileVerification, WithoutAnyPadContactAtTheGraspNothingCanBeVerified) {
  const TactileVector none = OneCell(1, 4, 0.01);  // below the contact threshold
  const VerificationResult r = VerifyGrasp(none, none, VerificationParams{});
  EXPECT_FALSE(r.held);
  EXPECT_TRUE(r.blind);  // B_grver then leaves the verdict to the wrist (WristJudgesHold)
  EXPECT_NE(r.reason.find("no tactile pad"), std::string::npos) << r.reason;
  // a pad that touched and lost its contact is no blind reading
  const VerificationResult lost = VerifyGrasp(OneCell(1, 4, 10.0), none, VerificationParams{});
  EXPECT_FALSE(lost.held);
  EXPECT_FALSE(lost.blind);
}

TEST(TactileVerification, ThePapersDistanceTestComparesTheNormWithDmax) {
  const TactileVector a = OneCell(1, 4, 10.0);
  const TactileVector b = OneCell(1, 4, 13.0);  // ||a - b|| = 3
  VerificationParams paper;
  paper.method = VerificationMethod::kPaperDistance;
  paper.d_max = 3.5;
  EXPECT_TRUE(VerifyGrasp(a, b, paper).held);
  paper.d_max = 2.5;
  const VerificationResult r = VerifyGrasp(a, b, paper);
  EXPECT_FALSE(r.held);
  EXPECT_NEAR(r.distance, 3.0, 1e-12);
  EXPECT_NE(r.reason.find("||alpha - beta|| = 3.000"), std::string::npos) << r.reason;
}

}  // namespace
}  // namespace wg::agent
