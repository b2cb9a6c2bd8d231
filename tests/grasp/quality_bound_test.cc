// The support-function bound on M (grasp/quality_bound.h) against the exact M of the planes: it
// never falls below, it is exact where the hull's supporting plane is normal to the ray, and its
// search tightens it.
#include "grasp/quality_bound.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "grasp/quality.h"
#include "grasp/wrench_space.h"
#include "tests/grasp/grasp_fixtures.h"

namespace wg::grasp {
namespace {
using testing::W6;

// Bounds may exceed M by round-off of the hull's planes (~1e-12 relative), never by more.
constexpr double kRoundOff = 1e-9;

WrenchMatrix RandomWrenches(std::mt19937& rng, int count) {
  std::normal_distribution<double> g(0, 1);
  WrenchMatrix W(6, count);
  for (int j = 0; j < count; ++j)
    W.col(j) = W6(g(rng), g(rng), g(rng), 0.05 * g(rng), 0.05 * g(rng), 0.05 * g(rng));
  return W;
}

TEST(QualityBound, NeverBelowTheExactMOfRandomGraspsBeforeOrAfterTightening) {
  std::mt19937 rng(20261217);
  std::vector<double> ratios, first_ratios;
  for (int trial = 0; trial < 400; ++trial) {
    const ContactModel model =
        trial % 3 == 0 ? ContactModel::kSoftFinger : ContactModel::kPointWithFriction;
    const ContactSet set = testing::RandomGrasp(rng, 2 + trial % 3, model);
    const WrenchMatrix W = RandomWrenches(rng, 1 + trial % 4);
    const double M = MinQuality(BuildWrenchSpace(set), W);
    QualityBound bound(set, W);
    const double first = bound.value();
    EXPECT_GE(first, M * (1 - kRoundOff)) << "trial " << trial;
    const double tightened = bound.TightenBelow(0);  // below 0 is never reached: a full search
    EXPECT_GE(tightened, M * (1 - kRoundOff)) << "trial " << trial;
    EXPECT_LE(tightened, first);
    EXPECT_EQ(bound.value(), tightened);
    if (M > 0) ratios.push_back(tightened / M), first_ratios.push_back(first / M);
  }
  // the search is what makes the bound useful: on these grasps u = r alone is ~4x M at the median
  // (26x at p90), the search's bound ~1.5x (4x)
  ASSERT_GT(ratios.size(), 100u);
  std::sort(ratios.begin(), ratios.end());
  std::sort(first_ratios.begin(), first_ratios.end());
  EXPECT_LT(ratios[ratios.size() / 2], 2.0);
  EXPECT_LT(ratios[ratios.size() / 2], 0.5 * first_ratios[first_ratios.size() / 2]);
  EXPECT_LT(ratios[ratios.size() * 9 / 10], 0.5 * first_ratios[first_ratios.size() * 9 / 10]);
}

// One frictionless contact at the com pushing along +z: the hull is the segment from 0 to the
// primitive e_z, so a push of f into the contact is held up to WQ = 1 / f, and a wrench with
// any sideways part not at all.
ContactSet OneFrictionlessContact() {
  ContactSet set;
  set.params.model = ContactModel::kFrictionless;
  set.contacts.push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), std::nullopt, {}});
  return set;
}

TEST(QualityBound, IsExactWhereTheSupportingPlaneIsNormalToTheRay) {
  WrenchMatrix W(6, 1);
  W.col(0) = W6(0, 0, -4, 0, 0, 0);
  QualityBound bound(OneFrictionlessContact(), W);
  EXPECT_NEAR(bound.value(), 0.25, 1e-15);
  EXPECT_NEAR(MinQuality(BuildWrenchSpace(OneFrictionlessContact()), W), 0.25, 1e-12);
}

TEST(QualityBound, TheSearchTightensTowardsTheZeroQualityOfARayLeavingAFlatHull) {
  WrenchMatrix W(6, 1);
  W.col(0) = W6(-1, 0, -1, 0, 0, 0);  // -w = (1, 0, 1): along the segment and off it
  QualityBound bound(OneFrictionlessContact(), W);
  // u = r: h(r) = r.e_z = 1, |r|^2 = 2
  EXPECT_NEAR(bound.value(), 0.5, 1e-15);
  EXPECT_EQ(MinQuality(BuildWrenchSpace(OneFrictionlessContact()), W), 0);
  // u = r - e_z = e_x has h(u) = 0 and u.r = 1: the search finds WQ = 0 in its first round
  EXPECT_EQ(bound.TightenBelow(0.05), 0);
}

TEST(QualityBound, EdgeCasesMatchWrenchQuality) {
  const ContactSet set = OneFrictionlessContact();
  EXPECT_EQ(QualityBound(set, WrenchMatrix(6, 0)).value(), INFINITY);  // M of no wrench
  WrenchMatrix zero = WrenchMatrix::Zero(6, 1);
  EXPECT_EQ(QualityBound(set, zero).value(), INFINITY);
  WrenchMatrix nan = WrenchMatrix::Zero(6, 1);
  nan(0, 0) = NAN;
  EXPECT_EQ(QualityBound(set, nan).value(), 0);  // WrenchQuality gives 0 here too
  ContactSet invalid = set;
  invalid.contacts[0].n = Eigen::Vector3d(0, 0, 2);  // not a unit normal: no hull points
  WrenchMatrix down(6, 1);
  down.col(0) = W6(0, 0, -1, 0, 0, 0);
  EXPECT_EQ(QualityBound(invalid, down).value(), INFINITY);  // no bound: evaluate it
}

}  // namespace
}  // namespace wg::grasp
