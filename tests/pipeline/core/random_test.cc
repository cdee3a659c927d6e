#include "pipeline/core/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace bifurc {
namespace {

// The reference outputs of SplitMix64 seeded with 0 (Vigna's splitmix64.c; the first values
// every port checks against).
TEST(Random, SplitMix64MatchesTheReferenceSequence) {
  SplitMix64Stream s{0};
  EXPECT_EQ(s.Next(), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(s.Next(), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(s.Next(), 0x06C45D188009454Full);
  // The counter form is the stream's output for that state.
  EXPECT_EQ(SplitMix64(0), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(SplitMix64(kGoldenGamma), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(Mix64(kGoldenGamma), 0xE220A8397B1DCDAFull);
}

TEST(Random, UniformsStayInsideTheirIntervals) {
  EXPECT_GT(UniformNonzero01(0), 0.0);
  EXPECT_EQ(UniformNonzero01(0), 0x1.0p-54);
  // (2^53 - 0.5) / 2^53 is not a double: it rounds (to even) to 1, the one value that reaches it.
  EXPECT_EQ(UniformNonzero01(~0ull), 1.0);
  EXPECT_LT(UniformNonzero01(~0ull - (uint64_t{1} << 11)), 1.0);
  EXPECT_EQ(BoxMuller(1.0, 0.3), 0.0);  // log(1) = 0: finite
  EXPECT_EQ(UniformHalfOpen01(0), 0.0);
  EXPECT_LT(UniformHalfOpen01(~0ull), 1.0);
  // The top 53 bits alone: the 11 low bits do not matter.
  EXPECT_EQ(UniformNonzero01(0x8000000000000000ull), UniformNonzero01(0x80000000000007FFull));
  EXPECT_DOUBLE_EQ(UniformHalfOpen01(0x8000000000000000ull), 0.5);
}

TEST(Random, NormalDrawsHaveUnitMomentsAndUniformsAreFlat) {
  SplitMix64Stream s{12345};
  const int n = 200000;
  double sum = 0, sum2 = 0, sum4 = 0;
  std::vector<int> bins(10, 0);
  for (int i = 0; i < n; ++i) {
    const double z = s.Normal();
    sum += z;
    sum2 += z * z;
    sum4 += z * z * z * z;
    ++bins[static_cast<int>(s.Uniform() * 10)];
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0, 0.01);    // sd of the mean: 1/sqrt(n) = 0.0022
  EXPECT_NEAR(var, 1, 0.015);    // sd: sqrt(2/n) = 0.0032
  EXPECT_NEAR(sum4 / n, 3, 0.1);  // Gaussian kurtosis; sd sqrt(96/n) = 0.022
  // Chi-square of 10 equal bins, 9 degrees of freedom: below 27.9 with probability 0.999.
  double chi2 = 0;
  for (int b : bins) chi2 += (b - n / 10.0) * (b - n / 10.0) / (n / 10.0);
  EXPECT_LT(chi2, 27.9);
}

}  // namespace
}  // namespace bifurc
