// Methods side by side (tools/studies/comparison.h): the intervals and paired tests against closed
// forms, and the table of a suite's runs against counts made here.
#include "tools/studies/comparison.h"

#include <gtest/gtest.h>

#include <cmath>

namespace bifurc {
namespace {

using json = nlohmann::json;

TEST(Comparison, ThePairedTTestMatchesItsClosedFormForTwoDegreesOfFreedom) {
  // Differences 1, 2, 3: mean 2, sd 1, t = 2 / (1 / sqrt 3) = 2 sqrt 3 on 2 degrees of freedom,
  // whose CDF is 1/2 + t / (2 sqrt(2 + t^2)): p = 1 - t / sqrt(2 + t^2).
  const PairedTest p = PairedT({1, 2, 3});
  const double t = 2 * std::sqrt(3.0);
  EXPECT_EQ(p.n, 3u);
  EXPECT_DOUBLE_EQ(p.mean_difference, 2);
  EXPECT_NEAR(p.p_value, 1 - t / std::sqrt(2 + t * t), 1e-12);
  // The interval: t(0.975, 2) solves 1/2 + q / (2 sqrt(2 + q^2)) = 0.975, q = sqrt(2 x^2 / (1 - x^2))
  // with x = 0.95.
  const double q = std::sqrt(2 * 0.95 * 0.95 / (1 - 0.95 * 0.95));
  EXPECT_NEAR(p.lo, 2 - q / std::sqrt(3.0), 1e-10);
  EXPECT_NEAR(p.hi, 2 + q / std::sqrt(3.0), 1e-10);
  EXPECT_EQ(p.test, "paired_t");
  // One degree of freedom: the Cauchy distribution, p = 1 - 2 atan(|t|) / pi. Differences 0, 2:
  // mean 1, sd sqrt 2, t = 1 / (sqrt 2 / sqrt 2) = 1: p = 1/2.
  EXPECT_NEAR(PairedT({0, 2}).p_value, 0.5, 1e-12);
  // Degenerate spreads.
  EXPECT_EQ(PairedT({0, 0, 0}).p_value, 1);
  EXPECT_EQ(PairedT({1.5, 1.5}).p_value, 0);
  EXPECT_TRUE(std::isnan(PairedT({1}).p_value));
}

TEST(Comparison, McNemarsExactTestIsTheBinomialTailOfTheDiscordantPairs) {
  // Five pairs where only the arm succeeds, none the other way: p = 2 (1/2)^5.
  std::vector<bool> ref(8, false), arm(8, false);
  for (int i = 0; i < 5; ++i) arm[i] = true;
  ref[6] = arm[6] = true;  // concordant pairs do not count
  const PairedTest p = McNemarExact(ref, arm);
  EXPECT_NEAR(p.p_value, 2 * std::pow(0.5, 5), 1e-15);
  EXPECT_EQ(p.discordant_better, 5u);
  EXPECT_EQ(p.discordant_worse, 0u);
  EXPECT_NEAR(p.mean_difference, 5.0 / 8, 1e-15);
  // Six against one: 2 (C(7,0) + C(7,1)) / 2^7 = 16 / 128.
  std::vector<bool> r2(7, false), a2(7, true);
  r2[0] = true;
  a2[0] = false;
  EXPECT_NEAR(McNemarExact(r2, a2).p_value, 16.0 / 128, 1e-15);
  // Balanced discordance caps at 1; none at all is 1.
  EXPECT_EQ(McNemarExact({true, false}, {false, true}).p_value, 1);
  EXPECT_EQ(McNemarExact({true, true}, {true, true}).p_value, 1);
}

TEST(Comparison, TheIntervalsAreWilsonsAndStudentsT) {
  // Wilson at 8 of 10 with z = 1.959963984540054.
  const double z = 1.959963984540054, n = 10, ph = 0.8;
  const double centre = (ph + z * z / (2 * n)) / (1 + z * z / n);
  const double half = z * std::sqrt(ph * (1 - ph) / n + z * z / (4 * n * n)) / (1 + z * z / n);
  const MeanInterval w = WilsonInterval(8, 10);
  EXPECT_DOUBLE_EQ(w.mean, 0.8);
  EXPECT_NEAR(w.lo, centre - half, 1e-12);
  EXPECT_NEAR(w.hi, centre + half, 1e-12);
  // Student's t on 1, 2, 3 (2 degrees of freedom, as above).
  const double q = std::sqrt(2 * 0.95 * 0.95 / (1 - 0.95 * 0.95));
  const MeanInterval t = TInterval({1, 2, 3});
  EXPECT_NEAR(t.lo, 2 - q / std::sqrt(3.0), 1e-10);
  EXPECT_NEAR(t.hi, 2 + q / std::sqrt(3.0), 1e-10);
}

// A finished run of arm `arm` on anatomy `anatomy` with these metrics.
SuiteRunResult ComparisonRun(const std::string& label, const std::string& arm, const std::string& anatomy, bool success,
                   json error) {
  SuiteRunResult r;
  r.run.label = label;
  r.run.id = label + "/" + anatomy;
  r.arm_settings = {{"method.backend", arm}, {"segmentation.backend", "oracle"}};
  r.arm = r.arm_settings.dump();
  r.anatomy = anatomy;
  r.metrics = {{"success", success}, {"target_bifurcation_error_mm", error}, {"false_positives", success ? 0 : 1},
               {"insertion_hit", success}, {"mean_iou", 1.0}};
  return r;
}

TEST(Comparison, ASuiteOfTwoMethodsIsTabledByArmAndPairedByAnatomy) {
  EXPECT_TRUE(CompareMethods({ComparisonRun("a", "bifurc", "s1", true, 1.0), ComparisonRun("a", "bifurc", "s2", true, 2.0)}).is_null());
  // Arm 2 errs 1, 2 and 3 mm more on s1..s3 and has no value on s4; s5 only in arm 1.
  const std::vector<SuiteRunResult> runs = {
      ComparisonRun("ref", "bifurc", "s1", true, 1.0),    ComparisonRun("ref", "bifurc", "s2", true, 2.0),
      ComparisonRun("ref", "bifurc", "s3", false, 3.0),   ComparisonRun("ref", "bifurc", "s4", true, 4.0),
      ComparisonRun("ref", "bifurc", "s5", true, 5.0),    ComparisonRun("other", "command", "s1", false, 2.0),
      ComparisonRun("other", "command", "s2", false, 4.0), ComparisonRun("other", "command", "s3", false, 6.0),
      ComparisonRun("other", "command", "s4", false, nullptr)};
  const json c = CompareMethods(runs);
  ASSERT_FALSE(c.is_null());
  EXPECT_EQ(c["anatomies"], 5);
  ASSERT_EQ(c["arms"].size(), 2u);
  EXPECT_EQ(c["arms"][0]["name"], "method.backend=bifurc");
  EXPECT_EQ(c["arms"][1]["name"], "method.backend=command");
  EXPECT_EQ(c["arms"][1]["runs"], 4);
  const auto metric = [&](const std::string& name) -> const json& {
    for (const json& m : c["metrics"])
      if (m["name"] == name) return m;
    throw std::runtime_error("no " + name);
  };
  const json& error = metric("target_bifurcation_error_mm");
  EXPECT_EQ(error["arms"][0]["n"], 5);
  EXPECT_DOUBLE_EQ(error["arms"][0]["mean"].get<double>(), 3);
  EXPECT_TRUE(error["paired"][0].is_null());
  const json& d = error["paired"][1];
  EXPECT_EQ(d["n"], 3);  // s1..s3: both have a value
  EXPECT_DOUBLE_EQ(d["mean_difference"].get<double>(), 2);
  const double t = 2 * std::sqrt(3.0);
  EXPECT_NEAR(d["p_value"].get<double>(), 1 - t / std::sqrt(2 + t * t), 1e-12);
  const json& success = metric("success");
  EXPECT_DOUBLE_EQ(success["arms"][0]["mean"].get<double>(), 0.8);
  EXPECT_EQ(success["paired"][1]["test"], "mcnemar_exact");
  EXPECT_EQ(success["paired"][1]["n"], 4);  // s1..s4
  EXPECT_EQ(success["paired"][1]["discordant_worse"], 3);
  EXPECT_NEAR(success["paired"][1]["p_value"].get<double>(), 2 * std::pow(0.5, 3), 1e-15);
  // The metrics compared are the registry's with a direction and a heading.
  std::vector<std::string> names;
  for (const json& m : c["metrics"]) names.push_back(m["name"]);
  EXPECT_EQ(names, (std::vector<std::string>{"target_bifurcation_error_mm", "false_positives", "success",
                                             "insertion_hit", "mean_iou", "cannulation_success"}));
  EXPECT_NE(ComparisonText(c).find("arm 2: method.backend=command (4 runs)"), std::string::npos) << ComparisonText(c);
}

}  // namespace
}  // namespace bifurc
