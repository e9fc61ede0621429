// Work shared over the machine's cores, with results that do not depend on how it was
// shared: parallel_for runs body(i) for every i in [0, n) on `threads` threads, each index
// exactly once; the caller writes results by index and combines them in index order.
#pragma once

#include <cstddef>
#include <functional>

namespace puppet::trainer::tracker {

// The threads to use: `requested` when > 0, else the hardware's count (at least 1).
int worker_threads(int requested);

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& body);

}  // namespace puppet::trainer::tracker
