#include "grasp_bench/strategies.h"

#include <algorithm>
#include <numeric>
#include <random>

namespace wg::grasp_bench {
namespace {

template <typename Key>
int ArgMax(const std::vector<Candidate>& c, Key key) {
  int best = -1;
  for (int i = 0; i < int(c.size()); ++i)
    if (best < 0 || key(c[i]) > key(c[best])) best = i;
  return best;
}

uint64_t SplitMix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

const std::vector<std::string>& StrategyNames() {
  static const std::vector<std::string> names = {"task",   "task-verified", "epsilon", "volume",
                                                 "random", "first",         "oracle"};
  return names;
}

StaticChoices ChooseStatic(const std::vector<Candidate>& c, const std::vector<int>& g_best,
                           uint64_t case_seed) {
  StaticChoices s;
  if (c.empty()) return s;
  // no grasp resists the task (M_best = 0): the paper's rule has nothing to rank, take the first
  s.task = g_best.empty() ? 0 : g_best.front();
  s.epsilon = ArgMax(c, [](const Candidate& x) { return x.epsilon; });
  s.volume = ArgMax(c, [](const Candidate& x) { return x.volume; });
  std::mt19937_64 g(case_seed);
  s.random = UniformIndex(g(), int(c.size()));
  s.first = 0;
  return s;
}

int UniformIndex(uint64_t draw, int n) { return int(((draw >> 32) * uint64_t(n)) >> 32); }

std::vector<int> SampleIndices(int n, int k, uint64_t seed) {
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  if (k >= n) return all;
  // a partial Fisher-Yates shuffle with the draws mapped here
  std::mt19937_64 g(seed);
  for (int i = 0; i < k; ++i) std::swap(all[i], all[i + UniformIndex(g(), n - i)]);
  all.resize(k);
  std::sort(all.begin(), all.end());
  return all;
}

uint64_t CaseSeed(uint64_t suite_seed, const std::string& name) {
  uint64_t h = 1469598103934665603ULL;
  for (const char ch : name) h = (h ^ uint8_t(ch)) * 1099511628211ULL;
  return SplitMix64(SplitMix64(suite_seed) ^ h);
}

}  // namespace wg::grasp_bench
