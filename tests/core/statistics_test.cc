#include "core/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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

TEST(Kendall, PerfectOrderIsOneReversedIsMinusOne) {
  EXPECT_DOUBLE_EQ(KendallTau({1, 2, 3, 4, 5}, {0.1, 2, 30, 400, 5000}), 1.0);
  EXPECT_DOUBLE_EQ(KendallTau({1, 2, 3, 4, 5}, {5, 4, 3, 2, 1}), -1.0);
}

TEST(Kendall, HandComputedWithTiesMatchesTauB) {
  // a = {1, 2, 2, 3}, b = {1, 3, 2, 2}; the 6 pairs (i, j):
  // (0,1) a< b< C, (0,2) a< b< C, (0,3) a< b< C, (1,2) a= (tie in a), (1,3) a< b> D, (2,3) a< b=
  // (tie in b): C = 3, D = 1, n0 = 6, ties in a 1, ties in b 1 -> tau_b = 2 / sqrt(5 * 5) = 0.4
  EXPECT_NEAR(KendallTau({1, 2, 2, 3}, {1, 3, 2, 2}), 0.4, 1e-12);
  // a pair tied in both is in neither count: a = {1, 1, 2}, b = {5, 5, 6}: C = 2, D = 0, ties in a
  // 1, in b 1 -> 2 / sqrt(2 * 2) = 1
  EXPECT_NEAR(KendallTau({1, 1, 2}, {5, 5, 6}), 1.0, 1e-12);
}

TEST(Kendall, ZeroWithoutEnoughSamplesOrSpread) {
  EXPECT_EQ(KendallTau({1, 2}, {1, 2}), 0);
  EXPECT_EQ(KendallTau({1, 2, 3}, {4, 4, 4}), 0);
  EXPECT_EQ(KendallTau({}, {}), 0);
}

// The definition, pair by pair, O(n^2): the reference for Knight's algorithm.
double KendallByPairs(const std::vector<double>& a, const std::vector<double>& b) {
  double c = 0, d = 0, ta = 0, tb = 0, n0 = 0;
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = i + 1; j < a.size(); ++j) {
      const double s = (a[i] - a[j]) * (b[i] - b[j]);
      n0 += 1;
      ta += a[i] == a[j];
      tb += b[i] == b[j];
      c += s > 0;
      d += s < 0;
    }
  return (c - d) / std::sqrt((n0 - ta) * (n0 - tb));
}

TEST(Kendall, EqualsThePairwiseDefinitionOnRandomDataWithTies) {
  std::mt19937_64 rng(7);
  for (const int n : {3, 10, 57, 400}) {
    std::vector<double> a(n), b(n);
    for (int i = 0; i < n; ++i) {
      a[i] = double(rng() % 6);  // few levels: many ties
      b[i] = double(rng() % 9) + 0.3 * a[i];
    }
    EXPECT_NEAR(KendallTau(a, b), KendallByPairs(a, b), 1e-12) << "n = " << n;
  }
}

TEST(Roc, PerfectSeparatorHasAucOneAndReversedZero) {
  const std::vector<double> score = {0.9, 0.8, 0.3, 0.1};
  const RocCurve good = ComputeRoc(score, {true, true, false, false});
  EXPECT_DOUBLE_EQ(good.auc, 1.0);
  EXPECT_EQ(good.fpr, (std::vector<double>{0, 0, 0, 0.5, 1}));
  EXPECT_EQ(good.tpr, (std::vector<double>{0, 0.5, 1, 1, 1}));
  EXPECT_DOUBLE_EQ(ComputeRoc(score, {false, false, true, true}).auc, 0.0);
}

TEST(Roc, TiedScoresAreOneDiagonalStep) {
  // every score equal: one step from (0, 0) straight to (1, 1), AUC 1/2
  const RocCurve roc = ComputeRoc({2, 2, 2, 2}, {true, false, false, true});
  EXPECT_EQ(roc.fpr, (std::vector<double>{0, 1}));
  EXPECT_EQ(roc.tpr, (std::vector<double>{0, 1}));
  EXPECT_DOUBLE_EQ(roc.auc, 0.5);
}

TEST(Roc, OneClassEmptyHasNoCurveAndAucOneHalf) {
  const RocCurve roc = ComputeRoc({1, 2, 3}, {true, true, true});
  EXPECT_TRUE(roc.fpr.empty() && roc.tpr.empty());
  EXPECT_EQ(roc.auc, 0.5);
  EXPECT_EQ(ComputeRoc({}, {}).auc, 0.5);
}

TEST(Roc, AucEqualsTheMannWhitneyStatisticOnRandomData) {
  std::mt19937_64 rng(11);
  for (const int n : {5, 40, 300}) {
    std::vector<double> score(n);
    std::vector<bool> positive(n);
    for (int i = 0; i < n; ++i) {
      positive[i] = rng() % 3 == 0;
      score[i] = double(rng() % 10) + (positive[i] ? 2.0 : 0.0);  // coarse: ties across classes
    }
    positive[0] = true, positive[1] = false;
    double u = 0, n_pos = 0, n_neg = 0;
    for (int i = 0; i < n; ++i) {
      n_pos += positive[i];
      n_neg += !positive[i];
      for (int j = 0; j < n; ++j)
        if (positive[i] && !positive[j])
          u += score[i] > score[j] ? 1 : score[i] == score[j] ? 0.5 : 0;
    }
    const RocCurve roc = ComputeRoc(score, positive);
    EXPECT_NEAR(roc.auc, u / (n_pos * n_neg), 1e-12) << "n = " << n;
    EXPECT_EQ(roc.fpr.back(), 1.0);
    EXPECT_EQ(roc.tpr.back(), 1.0);
    for (size_t k = 1; k < roc.fpr.size(); ++k) {
      EXPECT_GE(roc.fpr[k], roc.fpr[k - 1]);
      EXPECT_GE(roc.tpr[k], roc.tpr[k - 1]);
    }
  }
}

TEST(UniformIndex, CoversTheRangeEvenly) {
  std::mt19937_64 rng(3);
  std::vector<int> count(7, 0);
  for (int i = 0; i < 70000; ++i) ++count[UniformIndex(7, rng)];
  // each about 10000; a binomial sd of about 92, so 5 sd is 460
  for (const int c : count) EXPECT_NEAR(c, 10000, 460);
  EXPECT_EQ(UniformIndex(1, rng), 0u);
}

// The mean of `x` over the indices of one resample.
double MeanOf(const std::vector<double>& x, const std::vector<int>& idx) {
  double s = 0;
  for (const int i : idx) s += x[i];
  return s / double(idx.size());
}

std::vector<double> Normal(int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> x(n);
  // Irwin-Hall: the sum of 12 uniforms minus 6 is close to a standard normal
  for (double& v : x) {
    v = -6;
    for (int k = 0; k < 12; ++k) v += double(rng() >> 11) * 0x1.0p-53;
  }
  return x;
}

TEST(Bootstrap, ContainsTheSampleStatisticAndIsDeterministicPerSeed) {
  const std::vector<double> x = Normal(200, 5);
  const auto mean = [&](const std::vector<int>& idx) { return MeanOf(x, idx); };
  std::vector<int> all(x.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = int(i);
  const double sample_mean = mean(all);
  const ProportionInterval a = BootstrapInterval(int(x.size()), mean, 1000, 42);
  EXPECT_LT(a.lo, sample_mean);
  EXPECT_GT(a.hi, sample_mean);
  // the standard error of the mean is about 1 / sqrt(200) = 0.071: a 95 % interval about 0.28 wide
  EXPECT_NEAR(a.hi - a.lo, 2 * 1.96 / std::sqrt(200.0), 0.06);
  const ProportionInterval again = BootstrapInterval(int(x.size()), mean, 1000, 42);
  EXPECT_EQ(a.lo, again.lo);
  EXPECT_EQ(a.hi, again.hi);
  const ProportionInterval other = BootstrapInterval(int(x.size()), mean, 1000, 43);
  EXPECT_TRUE(a.lo != other.lo || a.hi != other.hi);
}

TEST(Bootstrap, NarrowsWithMoreSamplesAndWithALowerLevel) {
  const std::vector<double> small = Normal(50, 1), large = Normal(800, 1);
  const auto width = [](const std::vector<double>& x, double level) {
    const ProportionInterval i = BootstrapInterval(
        int(x.size()), [&](const std::vector<int>& idx) { return MeanOf(x, idx); }, 800, 9, level);
    return i.hi - i.lo;
  };
  // the width falls as 1 / sqrt(n): 16 times the samples, a quarter of the width
  EXPECT_NEAR(width(large, 0.95) / width(small, 0.95), 0.25, 0.08);
  EXPECT_LT(width(large, 0.5), width(large, 0.95));
}

TEST(Bootstrap, UndefinedResamplesAreLeftOutAndNothingGivesZero) {
  int calls = 0;
  const auto sometimes = [&](const std::vector<int>&) { return ++calls % 2 ? NAN : 1.0; };
  const ProportionInterval i = BootstrapInterval(10, sometimes, 100, 1);
  EXPECT_EQ(calls, 100);
  EXPECT_EQ(i.lo, 1.0);
  EXPECT_EQ(i.hi, 1.0);
  const ProportionInterval none = BootstrapInterval(0, sometimes, 100, 1);
  EXPECT_EQ(none.lo, 0);
  EXPECT_EQ(none.hi, 0);
}

}  // namespace
}  // namespace wg::core
