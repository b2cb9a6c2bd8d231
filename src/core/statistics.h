// Summary statistics of samples for the benchmarks and tests: ranks, rank correlation, medians,
// percentiles and binomial confidence intervals.
#pragma once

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

}  // namespace wg::core
