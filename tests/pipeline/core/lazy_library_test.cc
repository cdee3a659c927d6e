#include "pipeline/core/lazy_library.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

namespace bifurc {
namespace {

TEST(LazyLibrary, BindsFunctionsOfALoadedLibrary) {
  const LazyLibrary libm("libm.so.6");
  double (*cosine)(double) = nullptr;
  libm.Bind(&cosine, "cos");
  ASSERT_NE(cosine, nullptr) << libm.error();
  EXPECT_TRUE(libm.loaded());
  EXPECT_EQ(libm.error(), "");
  EXPECT_EQ(cosine(0.5), std::cos(0.5));
}

TEST(LazyLibrary, AMissingLibraryOrSymbolIsAnErrorNotACrash) {
  const LazyLibrary missing("libbifurc-no-such-library.so.0");
  void (*f)() = nullptr;
  missing.Bind(&f, "anything");
  EXPECT_EQ(f, nullptr);
  EXPECT_FALSE(missing.loaded());
  EXPECT_NE(missing.error().find("libbifurc-no-such-library.so.0"), std::string::npos) << missing.error();

  const LazyLibrary libm("libm.so.6");
  libm.Bind(&f, "bifurc_no_such_symbol");
  EXPECT_EQ(f, nullptr);
  EXPECT_TRUE(libm.loaded());
  EXPECT_EQ(libm.error(), "no symbol bifurc_no_such_symbol");
}

TEST(LazyLibrary, LoadsOnceFromManyThreads) {
  const LazyLibrary libm("libm.so.6");
  std::vector<std::thread> threads;
  std::vector<void*> seen(8, nullptr);
  for (int i = 0; i < 8; ++i) threads.emplace_back([&, i] { seen[i] = libm.Symbol("sin"); });
  for (auto& t : threads) t.join();
  for (void* p : seen) EXPECT_EQ(p, seen[0]);
  EXPECT_NE(seen[0], nullptr);
}

}  // namespace
}  // namespace bifurc
