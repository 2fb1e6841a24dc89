// Runs fn(0) .. fn(n - 1) on `threads` threads; each index once, in order of the index as
// threads become free, so the slowest jobs listed first finish together.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

namespace plugtherm::sim::experiment {

inline void ParallelFor(size_t n, int threads, const std::function<void(size_t)>& fn) {
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i; (i = next++) < n;) fn(i);
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, threads); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

}  // namespace plugtherm::sim::experiment
