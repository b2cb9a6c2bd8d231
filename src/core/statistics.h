// Summary statistics of samples for the benchmarks and tests: ranks, rank correlations, medians,
// percentiles, binomial confidence intervals, ROC curves and bootstrap intervals.
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <vector>

namespace wg::core {

// 0-based ranks in ascending order; equal values share the average of their ranks.
std::vector<double> AverageRanks(const std::vector<double>& v);

// Spearman's rank correlation: the Pearson correlation of the average ranks. 0 when there are
// fewer than 3 samples or either sample has no spread. Precondition: a.size() == b.size().
double SpearmanCorrelation(const std::vector<double>& a, const std::vector<double>& b);

// The middle value, the mean of the two middle values for an even count; 0 when empty.
double Median(std::vector<double> v);
// The middle value, the upper of the two middle values for an even count; 0 when empty.
double UpperMedian(std::vector<double> v);

// The p-th percentile (p in [0, 100]) by linear interpolation between closest ranks (the
// "linear" method of NumPy and R's type 7); 0 when empty.
double Percentile(std::vector<double> v, double p);

// A two-sided confidence interval of a binomial proportion.
struct ProportionInterval {
  double lo = 0, hi = 0;
};
// Wilson's score interval for `successes` of `trials` at the normal quantile z (1.959964 for
// 95 %): unlike the Wald interval it stays within [0, 1] and keeps its coverage near 0 and 1 and
// for few trials. [0, 1] when there are no trials. Precondition: 0 <= successes <= trials.
ProportionInterval WilsonInterval(int successes, int trials, double z = 1.959963984540054);

// Kendall's tau-b: (concordant - discordant pairs) / sqrt((n0 - ties in a) (n0 - ties in b)),
// n0 = n (n - 1) / 2, so ties in either sample are handled (a pair tied in both counts in neither
// numerator term). 0 when there are fewer than 3 samples or either sample has no spread. Knight's
// algorithm: one sort and one counting merge sort, O(n log n). Precondition: a.size() ==
// b.size(), every value finite.
double KendallTau(const std::vector<double>& a, const std::vector<double>& b);

// A receiver operating characteristic: the false and true positive rates as the threshold on the
// score falls from above the largest score (0, 0) to below the smallest (1, 1).
struct RocCurve {
  std::vector<double> fpr, tpr;
  double auc = 0;
};
// A higher score predicts positive. Equal scores are one threshold step, so a run of ties is one
// diagonal segment and the trapezoid AUC equals the Mann-Whitney U / (n_pos n_neg) with a tied
// positive-negative pair counting 1/2: the probability that a random positive outscores a random
// negative. When either class is empty there is no curve: fpr and tpr are empty and auc is 0.5
// (no information). Precondition: score.size() == positive.size(), every score finite.
RocCurve ComputeRoc(const std::vector<double>& score, const std::vector<bool>& positive);

// A uniform integer in [0, n) from one engine, by rejection of the biased tail, so the sequence for
// a seed is the same with every standard library (std::uniform_int_distribution's is not).
// Precondition: n > 0.
uint64_t UniformIndex(uint64_t n, std::mt19937_64& engine);

// The percentile bootstrap interval of a statistic of n samples: `resamples` index sets of size n
// drawn with replacement from 0..n-1 (std::mt19937_64 seeded with `seed`, UniformIndex), the
// statistic evaluated on each, and the (1 - level) / 2 and (1 + level) / 2 percentiles of those
// values (Percentile). Deterministic for a seed. A statistic that is undefined on a resample may
// return NaN: such values are left out (all undefined, or n <= 0 or resamples <= 0: {0, 0}).
// Precondition: 0 < level < 1.
ProportionInterval BootstrapInterval(
    int n, const std::function<double(const std::vector<int>&)>& statistic, int resamples,
    uint64_t seed, double level = 0.95);

}  // namespace wg::core
