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

}  // namespace
}  // namespace wg::core
