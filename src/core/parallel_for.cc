#include "core/parallel_for.h"

#include <algorithm>
#include <exception>
#include <thread>
#include <vector>

namespace wg::core {

void ParallelFor(std::size_t n, std::size_t per_thread,
                 const std::function<void(std::size_t)>& work) {
  const std::size_t threads =
      std::clamp<std::size_t>(n / std::max<std::size_t>(per_thread, 1), 1,
                              std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::exception_ptr> errors(n);
  auto stripe = [&](std::size_t t) {
    for (std::size_t i = t; i < n; i += threads) {
      try {
        work(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(stripe, t);
  stripe(0);
  for (std::thread& th : pool) th.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace wg::core
