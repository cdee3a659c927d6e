#pragma once
/// @file
/// `ForEachIndex`: work(i) for every i in [0, n) on up to four threads, index i on thread
/// i mod t, and the first failure in index order thrown afterwards, as when the indices ran one
/// after the other (the mask loader of recorded_sweep.cc and the report's frames use it).

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace bifurc {

/// Runs work(i) for i = 0 .. n - 1: on one thread when n < min_parallel, else on up to
/// min(4, cores) threads (this one among them). Every index runs even when others throw; then
/// the exception of the lowest failing index is rethrown. `work` must be safe to call from
/// several threads at once for different indices.
template <typename Work>
void ForEachIndex(size_t n, size_t min_parallel, const Work& work) {
  std::vector<std::exception_ptr> errors(n);
  auto run = [&](size_t first, size_t step) {
    for (size_t i = first; i < n; i += step) {
      try {
        work(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const size_t threads =
      n < min_parallel ? 1 : std::min<size_t>(4, std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(run, t, threads);
  run(0, threads);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace bifurc
