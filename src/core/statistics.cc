#include "core/statistics.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>
#include <utility>

namespace wg::core {

std::vector<double> AverageRanks(const std::vector<double>& v) {
  std::vector<int> idx(v.size());
  for (size_t i = 0; i < v.size(); ++i) idx[i] = int(i);
  std::sort(idx.begin(), idx.end(), [&](int x, int y) { return v[x] < v[y]; });
  std::vector<double> r(v.size());
  for (size_t i = 0; i < idx.size();) {
    // a run of equal values i..j shares the mean of ranks i..j
    size_t j = i;
    while (j + 1 < idx.size() && v[idx[j + 1]] == v[idx[i]]) ++j;
    for (size_t k = i; k <= j; ++k) r[idx[k]] = 0.5 * (i + j);
    i = j + 1;
  }
  return r;
}

double SpearmanCorrelation(const std::vector<double>& a, const std::vector<double>& b) {
  assert(a.size() == b.size());
  const std::vector<double> ra = AverageRanks(a), rb = AverageRanks(b);
  const double n = double(a.size());
  if (n < 3) return 0;
  double ma = 0, mb = 0;
  for (size_t i = 0; i < a.size(); ++i) ma += ra[i] / n, mb += rb[i] / n;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    sab += (ra[i] - ma) * (rb[i] - mb);
    saa += (ra[i] - ma) * (ra[i] - ma);
    sbb += (rb[i] - mb) * (rb[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0;
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double UpperMedian(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double rank = std::clamp(p, 0.0, 100.0) / 100.0 * double(v.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(rank));
  const size_t above = std::min(below + 1, v.size() - 1);
  return v[below] + (rank - double(below)) * (v[above] - v[below]);
}

ProportionInterval WilsonInterval(int successes, int trials, double z) {
  assert(successes >= 0 && successes <= trials);
  if (trials <= 0) return {0, 1};
  const double n = trials, p = successes / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

namespace {

// Pairs within runs of equal values of `v` (in the order of `idx`, sorted so that equal values are
// adjacent) by `same`: sum of t (t - 1) / 2 over the runs.
template <typename Same>
int64_t TiedPairs(const std::vector<int>& idx, Same same) {
  int64_t pairs = 0;
  for (size_t i = 0; i < idx.size();) {
    size_t j = i + 1;
    while (j < idx.size() && same(idx[i], idx[j])) ++j;
    const int64_t t = int64_t(j - i);
    pairs += t * (t - 1) / 2;
    i = j;
  }
  return pairs;
}

// Sorts idx[lo, hi) by b ascending and returns the number of strict inversions it removed (pairs
// i < j with b[idx[i]] > b[idx[j]]).
int64_t MergeCountInversions(std::vector<int>& idx, std::vector<int>& scratch, size_t lo, size_t hi,
                             const std::vector<double>& b) {
  if (hi - lo < 2) return 0;
  const size_t mid = lo + (hi - lo) / 2;
  int64_t inversions = MergeCountInversions(idx, scratch, lo, mid, b) +
                       MergeCountInversions(idx, scratch, mid, hi, b);
  size_t i = lo, j = mid, k = lo;
  while (i < mid && j < hi) {
    if (b[idx[j]] < b[idx[i]]) {
      inversions += int64_t(mid - i);  // idx[j] is below every element left in the lower half
      scratch[k++] = idx[j++];
    } else {
      scratch[k++] = idx[i++];
    }
  }
  while (i < mid) scratch[k++] = idx[i++];
  while (j < hi) scratch[k++] = idx[j++];
  std::copy(scratch.begin() + lo, scratch.begin() + hi, idx.begin() + lo);
  return inversions;
}

}  // namespace

double KendallTau(const std::vector<double>& a, const std::vector<double>& b) {
  assert(a.size() == b.size());
  const size_t n = a.size();
  if (n < 3) return 0;
  std::vector<int> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(),
            [&](int x, int y) { return a[x] < a[y] || (a[x] == a[y] && b[x] < b[y]); });
  const int64_t n0 = int64_t(n) * int64_t(n - 1) / 2;
  const int64_t ties_a = TiedPairs(idx, [&](int x, int y) { return a[x] == a[y]; });
  const int64_t ties_ab =
      TiedPairs(idx, [&](int x, int y) { return a[x] == a[y] && b[x] == b[y]; });
  // In a-order (b ascending within a tie of a) every strict b inversion is a discordant pair.
  std::vector<int> scratch(n);
  const int64_t discordant = MergeCountInversions(idx, scratch, 0, n, b);
  const int64_t ties_b = TiedPairs(idx, [&](int x, int y) { return b[x] == b[y]; });
  // concordant = n0 - ties_a - ties_b + ties_ab - discordant (pairs tied in both were subtracted
  // twice)
  const double numerator = double(n0 - ties_a - ties_b + ties_ab - 2 * discordant);
  const double denominator = std::sqrt(double(n0 - ties_a) * double(n0 - ties_b));
  return denominator > 0 ? numerator / denominator : 0;
}

RocCurve ComputeRoc(const std::vector<double>& score, const std::vector<bool>& positive) {
  assert(score.size() == positive.size());
  RocCurve roc;
  const int64_t n_pos = std::count(positive.begin(), positive.end(), true);
  const int64_t n_neg = int64_t(positive.size()) - n_pos;
  if (n_pos == 0 || n_neg == 0) {
    roc.auc = 0.5;
    return roc;
  }
  std::vector<int> idx(score.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](int x, int y) { return score[x] > score[y]; });
  roc.fpr.push_back(0);
  roc.tpr.push_back(0);
  int64_t tp = 0, fp = 0;
  for (size_t i = 0; i < idx.size();) {
    // every sample with this score passes the threshold at once: one (diagonal) step
    size_t j = i;
    for (; j < idx.size() && score[idx[j]] == score[idx[i]]; ++j) (positive[idx[j]] ? tp : fp)++;
    const double fpr = double(fp) / double(n_neg), tpr = double(tp) / double(n_pos);
    roc.auc += (fpr - roc.fpr.back()) * 0.5 * (tpr + roc.tpr.back());
    roc.fpr.push_back(fpr);
    roc.tpr.push_back(tpr);
    i = j;
  }
  return roc;
}

uint64_t UniformIndex(uint64_t n, std::mt19937_64& engine) {
  assert(n > 0);
  // 2^64 mod n values at the bottom of the engine's range would make the low residues more
  // likely; drawing again when one comes up leaves a range that is a multiple of n.
  const uint64_t reject_below = (0 - n) % n;
  uint64_t x = engine();
  while (x < reject_below) x = engine();
  return x % n;
}

ProportionInterval BootstrapInterval(
    int n, const std::function<double(const std::vector<int>&)>& statistic, int resamples,
    uint64_t seed, double level) {
  assert(level > 0 && level < 1);
  if (n <= 0 || resamples <= 0) return {0, 0};
  std::mt19937_64 engine(seed);
  std::vector<int> sample(n);
  std::vector<double> values;
  values.reserve(resamples);
  for (int r = 0; r < resamples; ++r) {
    for (int& i : sample) i = int(UniformIndex(uint64_t(n), engine));
    const double v = statistic(sample);
    if (std::isfinite(v)) values.push_back(v);
  }
  if (values.empty()) return {0, 0};
  return {Percentile(values, 50 * (1 - level)), Percentile(values, 50 * (1 + level))};
}

}  // namespace wg::core
