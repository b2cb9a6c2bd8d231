// Summary statistics of samples for the benchmarks and tests: ranks, rank correlation, medians.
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

}  // namespace wg::core
