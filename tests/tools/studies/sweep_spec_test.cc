// Sweep specs: expansion as documented, one-line errors, the Latin hypercube's strata.
#include "tools/studies/sweep_spec.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "pipeline/core/check.h"

namespace bifurc {
namespace {

std::string SpecErrorOf(const std::string& a) {
  try {
    ParseParam(a);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SweepSpec, ExpandsAsDocumented) {
  EXPECT_EQ(GridValues(ParseParam("pipeline.delta_bd_mm=5:40:5")),
            (std::vector<std::string>{"5", "10", "15", "20", "25", "30", "35", "40"}));
  EXPECT_EQ(GridValues(ParseParam("x=0.1:0.3:0.1")), (std::vector<std::string>{"0.1", "0.2", "0.3"}));
  EXPECT_EQ(GridValues(ParseParam("x=0:1:0.4")), (std::vector<std::string>{"0", "0.4", "0.8"}));
  EXPECT_EQ(GridValues(ParseParam("pipeline.delta_t_s=0.01,0.05,0.1")),
            (std::vector<std::string>{"0.01", "0.05", "0.1"}));
  EXPECT_EQ(GridValues(ParseParam("seed=3..6")), (std::vector<std::string>{"3", "4", "5", "6"}));
  EXPECT_EQ(GridValues(ParseParam("segmentation.backend=oracle,classical")),
            (std::vector<std::string>{"oracle", "classical"}));
  EXPECT_EQ(GridValues(ParseParam("a=7")), (std::vector<std::string>{"7"}));
  const auto grid = GridProduct({ParseParam("a=1,2"), ParseParam("b=x,y,z")});
  ASSERT_EQ(grid.size(), 6u);
  EXPECT_EQ(grid[1], (std::vector<std::string>{"1", "y"}));  // the last key varies fastest
  EXPECT_EQ(grid[3], (std::vector<std::string>{"2", "x"}));
}

// The size comes before the rows: a grid over the limit fails at once (it used to build the
// rows first: a fuzzer's 50 x 50 x 50 x 31 grid took seconds), one that is under it is counted.
TEST(SweepSpec, GridSizeIsCountedBeforeTheRowsAreBuilt) {
  const std::vector<ParamSpec> big = {ParseParam("a=1..50"), ParseParam("b=1..50"), ParseParam("c=1..50"),
                                      ParseParam("d=2..32")};
  EXPECT_EQ(GridSize(big), 50u * 50 * 50 * 31);
  std::vector<ParamSpec> huge = big;
  huge.push_back(ParseParam("e=1..1000"));
  try {
    GridProduct(huge);
    ADD_FAILURE() << "a grid of 3.9e9 configurations was accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--param: the grid has more than 10000000 configurations (use --random N, or fewer values)");
  }
  EXPECT_EQ(GridSize({ParseParam("a=1,2"), ParseParam("b=x,y,z")}), 6u);
}

TEST(SweepSpec, BadSpecsAreOneLineNamingKeyAndSpec) {
  EXPECT_EQ(SpecErrorOf("seed=randint(1,9595088888888888810)"),
            "--param seed=randint(1,9595088888888888810): randint(A,B) needs integers within +-9007199254740992 "
            "(got randint(1,9595088888888888810))");
  EXPECT_EQ(SpecErrorOf("pipeline.delta_s_px=5:x"), "--param pipeline.delta_s_px=5:x: A:B:STEP needs numbers (got 5:x)");
  EXPECT_EQ(SpecErrorOf("a=5:1:1"), "--param a=5:1:1: A:B:STEP needs A <= B (got 5:1:1)");
  EXPECT_EQ(SpecErrorOf("a=1:5:0"), "--param a=1:5:0: A:B:STEP needs STEP > 0 (got 1:5:0)");
  EXPECT_EQ(SpecErrorOf("seed=4..1"), "--param seed=4..1: A..B needs A <= B (got 4..1)");
  EXPECT_EQ(SpecErrorOf("seed=1..x"), "--param seed=1..x: A..B needs integers (got 1..x)");
  EXPECT_EQ(SpecErrorOf("a=1,,2"), "--param a=1,,2: a list has an empty value (got 1,,2)");
  EXPECT_EQ(SpecErrorOf("novalue"), "--param novalue: must be KEY=SPEC (got novalue)");
  EXPECT_EQ(SpecErrorOf("a=normal(0,1)"),
            "--param a=normal(0,1): unknown distribution, must be uniform(A,B) | loguniform(A,B) | "
            "randint(A,B) | choice(...) (got normal(0,1))");
  EXPECT_EQ(SpecErrorOf("a=loguniform(0,1)"), "--param a=loguniform(0,1): loguniform(A,B) needs 0 < A < B (got loguniform(0,1))");
  EXPECT_EQ(SpecErrorOf("a=uniform(2)"), "--param a=uniform(2): uniform(A,B) needs two numbers (got uniform(2))");
  try {
    GridValues(ParseParam("a=uniform(1,2)"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--param a=uniform(1,2): a distribution needs --random N");
  }
}

TEST(SweepSpec, LatinHypercubePutsOneSampleInEveryStratum) {
  const std::vector<ParamSpec> specs = {ParseParam("u=uniform(0,1)"), ParseParam("l=loguniform(0.001,1)"),
                                        ParseParam("c=choice(a,b,c,d,e)"), ParseParam("i=randint(1,10)")};
  const int n = 20;
  const auto s = LatinHypercube(specs, n, 7);
  ASSERT_EQ(s.size(), static_cast<size_t>(n));
  std::vector<int> u_strata, l_strata;
  std::map<std::string, int> choices, ints;
  for (const auto& row : s) {
    const double u = std::stod(row[0]), l = std::stod(row[1]);
    EXPECT_GE(u, 0);
    EXPECT_LT(u, 1);
    u_strata.push_back(static_cast<int>(std::floor(u * n)));
    l_strata.push_back(static_cast<int>(std::floor(std::log(l / 0.001) / std::log(1000.0) * n)));
    ++choices[row[2]];
    ++ints[row[3]];
  }
  std::sort(u_strata.begin(), u_strata.end());
  std::sort(l_strata.begin(), l_strata.end());
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(u_strata[i], i);
    EXPECT_EQ(l_strata[i], i);
  }
  for (const auto& [v, count] : choices) EXPECT_EQ(count, 4) << v;  // 20 samples over 5 values
  for (const auto& [v, count] : ints) EXPECT_EQ(count, 2) << v;     // over 10 integers
  EXPECT_EQ(LatinHypercube(specs, n, 7), s);
  EXPECT_NE(LatinHypercube(specs, n, 8), s);
}

TEST(SweepSpec, SampleValueMapsQuantilesAsDocumented) {
  EXPECT_EQ(SampleValue(ParseParam("u=uniform(2,4)"), 0.25), "2.5");
  EXPECT_EQ(SampleValue(ParseParam("l=loguniform(1,100)"), 0.5), "10");
  EXPECT_EQ(SampleValue(ParseParam("i=randint(1,4)"), 0.0), "1");
  EXPECT_EQ(SampleValue(ParseParam("i=randint(1,4)"), 0.999), "4");
  EXPECT_EQ(SampleValue(ParseParam("c=choice(a,b)"), 0.49), "a");
  EXPECT_EQ(SampleValue(ParseParam("c=choice(a,b)"), 0.5), "b");
  EXPECT_EQ(SampleValue(ParseParam("g=1:3:1"), 0.7), "3");
}

// The training stream's draws (tools/python/): a function of (seed, index) alone, spread
// over the range (a histogram of 2000 uniform draws against the expected 200 per tenth).
TEST(SweepSpec, IndependentSampleIsAFunctionOfSeedAndIndexOnly) {
  const std::vector<ParamSpec> specs = {ParseParam("u=uniform(0,1)"), ParseParam("c=choice(a,b,c,d)")};
  EXPECT_EQ(IndependentSample(specs, 1, 42), IndependentSample(specs, 1, 42));
  EXPECT_NE(IndependentSample(specs, 1, 42), IndependentSample(specs, 2, 42));
  EXPECT_NE(IndependentSample(specs, 1, 42)[0], IndependentSample(specs, 1, 43)[0]);
  std::vector<int> tenths(10, 0);
  std::map<std::string, int> choices;
  for (uint64_t i = 0; i < 2000; ++i) {
    const auto v = IndependentSample(specs, 1, i);
    const double u = std::stod(v[0]);
    ASSERT_GE(u, 0);
    ASSERT_LT(u, 1);
    ++tenths[static_cast<int>(u * 10)];
    ++choices[v[1]];
  }
  for (int t = 0; t < 10; ++t) EXPECT_NEAR(tenths[t], 200, 60) << t;  // > 4 sd of a binomial
  EXPECT_EQ(choices.size(), 4u);
  for (const auto& [v, count] : choices) EXPECT_NEAR(count, 500, 100) << v;
}

}  // namespace
}  // namespace bifurc
