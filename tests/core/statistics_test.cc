#include "core/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace wg::core {
namespace {

TEST(AverageRanks, TiesShareTheMeanOfTheirRanks) {
  // sorted: 1 (rank 0), 2 2 (ranks 1, 2 -> 1.5), 5 (rank 3)
  const std::vector<double> r = AverageRanks({2, 5, 1, 2});
  EXPECT_EQ(r, (std::vector<double>{1.5, 3, 0, 1.5}));
}

TEST(Spearman, MonotoneIsOneReversedIsMinusOne) {
  EXPECT_DOUBLE_EQ(SpearmanCorrelation({1, 2, 3, 4}, {10, 20, 30, 1000}), 1.0);
  EXPECT_DOUBLE_EQ(SpearmanCorrelation({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0);
}

TEST(Spearman, HandComputedWithTies) {
  // a = {1, 2, 3, 4, 5} -> ranks {0, 1, 2, 3, 4}, mean 2
  // b = {1, 3, 2, 2, 5} -> ranks {0, 3, 1.5, 1.5, 4}, mean 2
  // deviations a: {-2, -1, 0, 1, 2}, b: {-2, 1, -0.5, -0.5, 2}
  // sum ab = 4 - 1 + 0 - 0.5 + 4 = 6.5, sum aa = 10, sum bb = 4 + 1 + 0.25 + 0.25 + 4 = 9.5
  EXPECT_NEAR(SpearmanCorrelation({1, 2, 3, 4, 5}, {1, 3, 2, 2, 5}), 6.5 / std::sqrt(95.0), 1e-12);
}

TEST(Spearman, ZeroWithoutEnoughSamplesOrSpread) {
  EXPECT_EQ(SpearmanCorrelation({1, 2}, {2, 1}), 0);
  EXPECT_EQ(SpearmanCorrelation({1, 2, 3}, {7, 7, 7}), 0);
}

TEST(Median, OddEvenAndEmpty) {
  EXPECT_EQ(Median({3, 1, 2}), 2);
  EXPECT_EQ(Median({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(UpperMedian({4, 1, 3, 2}), 3);
  EXPECT_EQ(Median({}), 0);
  EXPECT_EQ(UpperMedian({}), 0);
}

TEST(Percentile, InterpolatesBetweenClosestRanks) {
  // sorted 1 2 3 4: the 90th percentile sits at rank 0.9 * 3 = 2.7, between 3 and 4
  EXPECT_DOUBLE_EQ(Percentile({4, 1, 3, 2}, 90), 3.7);
  EXPECT_DOUBLE_EQ(Percentile({4, 1, 3, 2}, 50), Median({4, 1, 3, 2}));
  EXPECT_DOUBLE_EQ(Percentile({4, 1, 3, 2}, 100), 4);
  EXPECT_EQ(Percentile({}, 90), 0);
}

// Newcombe, "Two-sided confidence intervals for the single proportion: comparison of seven
// methods", Statistics in Medicine 17 (1998), Table II, method 3 (score, no continuity
// correction): 81/263 -> 0.2553-0.3662, 15/148 -> 0.0624-0.1605, 0/20 -> 0-0.1611.
TEST(Wilson, MatchesNewcombesTable) {
  const ProportionInterval a = WilsonInterval(81, 263);
  EXPECT_NEAR(a.lo, 0.2553, 5e-5);
  EXPECT_NEAR(a.hi, 0.3662, 5e-5);
  const ProportionInterval b = WilsonInterval(15, 148);
  EXPECT_NEAR(b.lo, 0.0624, 5e-5);
  EXPECT_NEAR(b.hi, 0.1605, 5e-5);
  const ProportionInterval c = WilsonInterval(0, 20);
  EXPECT_NEAR(c.lo, 0.0, 1e-12);
  EXPECT_NEAR(c.hi, 0.1611, 5e-5);
}

TEST(Wilson, SymmetricUnderSwappingSuccessesAndFailuresAndEmptyIsEverything) {
  const ProportionInterval a = WilsonInterval(3, 10), b = WilsonInterval(7, 10);
  EXPECT_NEAR(a.lo, 1 - b.hi, 1e-12);
  EXPECT_NEAR(a.hi, 1 - b.lo, 1e-12);
  const ProportionInterval none = WilsonInterval(0, 0);
  EXPECT_EQ(none.lo, 0);
  EXPECT_EQ(none.hi, 1);
}

}  // namespace
}  // namespace wg::core
