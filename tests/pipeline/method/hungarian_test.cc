#include "pipeline/method/hungarian.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace bifurc {
namespace {

// Brute force: minimum over all injective maps of the smaller side into the larger.
double BruteForceMin(const Eigen::MatrixXd& c) {
  const bool wide = c.rows() <= c.cols();
  const int small = wide ? c.rows() : c.cols(), large = wide ? c.cols() : c.rows();
  std::vector<int> perm(large);
  std::iota(perm.begin(), perm.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    double s = 0;
    for (int i = 0; i < small; ++i) s += wide ? c(i, perm[i]) : c(perm[i], i);
    best = std::min(best, s);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

double CostOf(const Eigen::MatrixXd& c, const std::vector<int>& a) {
  double s = 0;
  for (int r = 0; r < c.rows(); ++r)
    if (a[r] >= 0) s += c(r, a[r]);
  return s;
}

void CheckValid(const Eigen::MatrixXd& c, const std::vector<int>& a) {
  ASSERT_EQ(static_cast<int>(a.size()), c.rows());
  std::vector<int> used;
  for (int col : a)
    if (col >= 0) used.push_back(col);
  EXPECT_EQ(static_cast<int>(used.size()), std::min(c.rows(), c.cols()));
  std::sort(used.begin(), used.end());
  EXPECT_TRUE(std::adjacent_find(used.begin(), used.end()) == used.end()) << "column used twice";
}

TEST(Hungarian, MatchesBruteForceOnRandomSquareAndRectangular) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 100);
  std::uniform_int_distribution<int> size(1, 6);
  for (int trial = 0; trial < 400; ++trial) {
    const int n = size(rng), m = trial % 3 == 0 ? n : size(rng);
    Eigen::MatrixXd c(n, m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) c(i, j) = trial % 5 == 0 ? std::floor(u(rng) / 25) : u(rng);
    const auto a = SolveAssignment(c);
    CheckValid(c, a);
    EXPECT_NEAR(CostOf(c, a), BruteForceMin(c), 1e-9) << n << "x" << m << " trial " << trial;
  }
}

TEST(Hungarian, EmptyAndSingle) {
  EXPECT_TRUE(SolveAssignment(Eigen::MatrixXd(0, 3)).empty());
  EXPECT_EQ(SolveAssignment(Eigen::MatrixXd(2, 0)), std::vector<int>({-1, -1}));
  Eigen::MatrixXd one(1, 1);
  one << 5;
  EXPECT_EQ(SolveAssignment(one), std::vector<int>({0}));
}

TEST(Hungarian, PrefersGlobalOptimumOverGreedy) {
  // Greedy would take (0,0)=1 then (1,1)=100; the optimum is 2 + 3.
  Eigen::MatrixXd c(2, 2);
  c << 1, 2, 3, 100;
  EXPECT_EQ(SolveAssignment(c), std::vector<int>({1, 0}));
}

}  // namespace
}  // namespace bifurc
