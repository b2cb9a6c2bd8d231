// work(i) for every i < n, spread over the machine's cores.
#pragma once

#include <cstddef>
#include <functional>

namespace wg::core {

// Runs work(i) for every i < n on up to hardware_concurrency threads (this one among them), at
// least `per_thread` items each (below that a thread costs more than it saves). Each i runs once;
// the exception rethrown is that of the lowest i, so neither the result nor the error depends on
// the number of threads.
void ParallelFor(std::size_t n, std::size_t per_thread,
                 const std::function<void(std::size_t)>& work);

}  // namespace wg::core
