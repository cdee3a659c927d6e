#pragma once
/// @file
/// Methods side by side (docs/your-method.md, "Compare with BIFURC"): a suite whose runs differ
/// by method or segmentation (their resolved `method` and `segmentation` sections: the arms) gets
/// a table of method x metric, each arm's mean with its 95 % interval, and every other arm's
/// paired difference from the first arm (the reference) over the anatomies both ran (runs
/// whose resolved scenario is the same apart from those two sections), with a paired test:
/// Student's t on the differences of a number, McNemar's exact test on the discordant pairs of
/// a flag. The metrics are the run metrics with a direction and a table heading in the metric
/// registry (pipeline/scoring/metrics.h): error, false positives, success, insertion, IoU.

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tools/studies/suite.h"

namespace bifurc {

/// A mean with its 95 % interval over `n` values (NaN bounds when there are too few).
struct MeanInterval {
  size_t n = 0;
  double mean = 0, lo = 0, hi = 0;
};

/// The mean of numbers with Student's t interval, mean +- t(0.975, n - 1) s / sqrt(n) (n >= 2).
MeanInterval TInterval(const std::vector<double>& values);

/// A rate `successes / n` with Wilson's score interval at 95 % (n >= 1).
MeanInterval WilsonInterval(size_t successes, size_t n);

/// A paired comparison: the mean difference (arm - reference), its 95 % interval (Student's t on
/// the differences), and the two-sided p value of the named test.
struct PairedTest {
  size_t n = 0;                ///< pairs with a value on both sides
  double mean_difference = 0;
  double lo = 0, hi = 0;
  double p_value = 1;
  std::string test;            ///< "paired_t" or "mcnemar_exact"
  size_t discordant_better = 0, discordant_worse = 0;  ///< McNemar: arm true and reference false, and the reverse
};

/// Student's paired t test on differences d_i: t = mean / (s / sqrt(n)), p = 2 P(T_{n-1} > |t|);
/// all differences equal: p = 1 when they are 0, else 0. Needs n >= 2 (else p and the bounds are NaN).
PairedTest PairedT(const std::vector<double>& differences);

/// McNemar's exact test on paired flags (reference[i], arm[i]): with b pairs where only the arm
/// is true and c where only the reference is, p = min(1, 2 P(X <= min(b, c))), X ~ Bin(b + c, 1/2);
/// no discordant pair: p = 1. The mean difference and interval are those of PairedT on the 0/1
/// differences.
PairedTest McNemarExact(const std::vector<bool>& reference, const std::vector<bool>& arm);

/// The comparison table of a suite's runs (SuiteRunResult::arm and anatomy), or null when all runs
/// use one method and segmentation: {reference, arms: [{name, settings, labels, runs}], anatomies,
/// metrics: [{name, label, unit, type, better, arms: [MeanInterval], paired: [null | PairedTest]}]}.
nlohmann::json CompareMethods(const std::vector<SuiteRunResult>& runs);

/// The table as lines for summary.txt ("" for null).
std::string ComparisonText(const nlohmann::json& comparison);

}  // namespace bifurc
