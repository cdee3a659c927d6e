#include "pipeline/core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

namespace bifurc {
namespace {

TEST(ForEachIndex, EveryIndexRunsOnceOnUpToFourThreads) {
  for (const size_t n : {0, 1, 7, 8, 100}) {
    std::vector<std::atomic<int>> runs(n);
    std::mutex m;
    std::set<std::thread::id> threads;
    ForEachIndex(n, 8, [&](size_t i) {
      ++runs[i];
      std::lock_guard<std::mutex> lock(m);
      threads.insert(std::this_thread::get_id());
    });
    for (size_t i = 0; i < n; ++i) EXPECT_EQ(runs[i], 1) << "n " << n << " index " << i;
    EXPECT_LE(threads.size(), 4u);
    if (n > 0 && n < 8) EXPECT_EQ(threads.size(), 1u) << n;  // below min_parallel: this thread alone
    if (n > 0 && n < 8) EXPECT_EQ(*threads.begin(), std::this_thread::get_id());
  }
}

TEST(ForEachIndex, TheLowestFailingIndexIsThrownAfterEveryIndexRan) {
  std::atomic<int> ran{0};
  try {
    ForEachIndex(40, 8, [&](size_t i) {
      ++ran;
      if (i == 37 || i == 5 || i == 22) throw std::runtime_error("index " + std::to_string(i));
    });
    FAIL() << "nothing thrown";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "index 5");
  }
  EXPECT_EQ(ran, 40);
}

}  // namespace
}  // namespace bifurc
