// core::ParallelFor: every index once, whatever the counts; the lowest index's error wins.
#include "core/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace wg::core {
namespace {

TEST(ParallelFor, RunsEveryIndexOnce) {
  for (std::size_t n : {0u, 1u, 3u, 8u, 1000u})
    for (std::size_t per_thread : {0u, 1u, 4u, 5000u}) {
      std::vector<std::atomic<int>> runs(n);
      ParallelFor(n, per_thread, [&](std::size_t i) { ++runs[i]; });
      for (std::size_t i = 0; i < n; ++i)
        ASSERT_EQ(runs[i].load(), 1) << "n " << n << ", per thread " << per_thread << ", i " << i;
    }
}

TEST(ParallelFor, UsesMoreThanOneThreadWhenThereIsEnoughWork) {
  if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "one core";
  std::mutex mutex;
  std::set<std::thread::id> threads;
  ParallelFor(64, 1, [&](std::size_t) {
    std::lock_guard<std::mutex> lock(mutex);
    threads.insert(std::this_thread::get_id());
  });
  EXPECT_GE(threads.size(), 2u);
}

TEST(ParallelFor, RethrowsTheLowestIndexsError) {
  for (int repeat = 0; repeat < 20; ++repeat) {
    try {
      ParallelFor(100, 1, [](std::size_t i) {
        if (i % 7 == 3) throw std::runtime_error("item " + std::to_string(i));
      });
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "item 3");
    }
  }
}

}  // namespace
}  // namespace wg::core
