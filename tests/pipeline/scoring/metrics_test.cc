// The metric registry: every run metric computed from a Score, the aggregates against sums
// worked out by hand, and docs/metrics.md generated from the entries.
#include "pipeline/scoring/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace bifurc {
namespace {

using json = nlohmann::json;

json RunOf(bool covered, bool found, double error_mm, int fps, bool hit, bool range_empty, double iou) {
  json m;
  m["target_covered"] = covered;
  m["target_found"] = found;
  m["target_bifurcation_error_mm"] = found ? json(error_mm) : json(nullptr);
  m["false_positives"] = fps;
  m["success"] = fps == 0 && (found || !covered);
  m["insertion_range_empty"] = range_empty;
  m["insertion_range_available"] = !range_empty;
  m["insertion_hit"] = hit;
  m["mean_iou"] = iou;
  return m;
}

TEST(Metrics, NamesAreUniqueAndEveryRunMetricIsInTheJson) {
  std::set<std::string> names;
  for (const RunMetric& m : RunMetricList()) EXPECT_TRUE(names.insert(m.name).second) << m.name;
  std::set<std::string> aggregates;
  for (const AggregateMetric& m : AggregateMetricList()) EXPECT_TRUE(aggregates.insert(m.name).second) << m.name;
  Score s;
  s.target_covered = s.target_found = true;
  s.target_error_mm = 3.5;
  s.false_positives = 2;
  SegmentationQuality q;
  q.mean_iou = 0.7;
  q.mean_dice = 0.8;
  const json with = RunMetricsJson(s, &q), without = RunMetricsJson(s, nullptr);
  // typing_accuracy only when typing is on; the needle's metrics only when a needle was planned.
  size_t needle_metrics = 0;
  for (const RunMetric& m : RunMetricList()) needle_metrics += m.applies != nullptr;
  EXPECT_EQ(needle_metrics, 13u);
  EXPECT_EQ(with.size(), RunMetricList().size() - 1 - needle_metrics);
  EXPECT_FALSE(with.contains("needle_sent"));
  EXPECT_FALSE(with.contains("typing_accuracy"));
  s.typing_accuracy = 0.75;
  EXPECT_EQ(RunMetricsJson(s, &q)["typing_accuracy"].get<double>(), 0.75);
  EXPECT_EQ(with["target_bifurcation_error_mm"].get<double>(), 3.5);
  EXPECT_EQ(with["false_positives"].get<int>(), 2);
  EXPECT_EQ(with["mean_dice"].get<double>(), 0.8);
  EXPECT_FALSE(without.contains("mean_iou"));
  EXPECT_TRUE(RunMetricsJson(Score{}, nullptr)["target_bifurcation_error_mm"].is_null());
  // A needle not sent: needle_sent false, its outcome null; a sent one: its flags and distance.
  Score n = s;
  n.needle = NeedleOutcome{};
  const json unsent = RunMetricsJson(n, &q);
  EXPECT_EQ(unsent.size(), RunMetricList().size() - 4);  // typing_accuracy set above; no robot
  EXPECT_FALSE(unsent.contains("insertion_reachable"));
  // A robot run whose insertion pose was out of reach (not sent): the four robot metrics.
  n.needle->robot.checked = true;
  n.needle->robot.position_error_mm = 12.5;
  n.needle->robot.contacts = {"wrist_2_link/leg_skin"};
  const json unreachable = RunMetricsJson(n, &q);
  EXPECT_EQ(unreachable.size(), RunMetricList().size());
  EXPECT_FALSE(unreachable["insertion_reachable"].get<bool>());
  EXPECT_DOUBLE_EQ(unreachable["insertion_pose_error_mm"].get<double>(), 12.5);
  EXPECT_EQ(unreachable["insertion_robot_contacts"].get<int>(), 1);
  n.needle->robot = InsertionReachResult{};
  EXPECT_FALSE(unsent["needle_sent"].get<bool>());
  EXPECT_TRUE(unsent["cannulation_success"].is_null());
  EXPECT_TRUE(unsent["puncture_to_carina_mm"].is_null());
  n.needle->sent = n.needle->artery_punctured = n.needle->low_stick = n.needle->vein_crossed = true;
  n.needle->puncture_to_carina_m = -0.004;
  n.needle->over_femoral_head = false;
  const json sent = RunMetricsJson(n, &q);
  EXPECT_TRUE(sent["needle_sent"].get<bool>());
  EXPECT_FALSE(sent["cannulation_success"].get<bool>());
  EXPECT_TRUE(sent["low_stick"].get<bool>());
  EXPECT_TRUE(sent["vein_crossed"].get<bool>());
  EXPECT_FALSE(sent["high_stick"].get<bool>());
  EXPECT_DOUBLE_EQ(sent["puncture_to_carina_mm"].get<double>(), -4.0);
  EXPECT_FALSE(sent["puncture_over_femoral_head"].get<bool>());
}

TEST(Metrics, AggregatesEqualTheirHandComputedValues) {
  // Errors 1, 2, 6 mm (mean 3, sd sqrt(7), median 2, p90 at position 1.8: 2 + 0.8 * 4 = 5.2);
  // the fourth run is covered but not found, the fifth not covered; one empty range.
  const std::vector<json> runs = {RunOf(true, true, 1, 0, true, false, 0.9), RunOf(true, true, 2, 1, false, false, 0.8),
                                  RunOf(true, true, 6, 0, true, true, 0.7), RunOf(true, false, 0, 2, false, false, 0.6),
                                  RunOf(false, false, 0, 0, false, false, 0.5)};
  const json a = AggregateRunMetrics(runs);
  EXPECT_EQ(a["runs"].get<int>(), 5);
  EXPECT_DOUBLE_EQ(a["target_error_mean_mm"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(a["target_error_sd_mm"].get<double>(), std::sqrt(7.0));
  EXPECT_DOUBLE_EQ(a["target_error_median_mm"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(a["target_error_p90_mm"].get<double>(), 5.2);
  EXPECT_DOUBLE_EQ(a["target_found_rate"].get<double>(), 3.0 / 4);
  EXPECT_DOUBLE_EQ(a["success_rate"].get<double>(), 3.0 / 5);  // runs 1, 3 and 5
  EXPECT_DOUBLE_EQ(a["false_positives_per_scan"].get<double>(), 3.0 / 5);
  // Insertion: covered runs with a range are 1, 2 and 4; run 3's range is empty.
  EXPECT_EQ(a["runs_insertion_scored"].get<int>(), 3);
  EXPECT_DOUBLE_EQ(a["insertion_hit_rate"].get<double>(), 1.0 / 3);
  EXPECT_EQ(a["runs_insertion_range_empty"].get<int>(), 1);
  EXPECT_DOUBLE_EQ(a["mean_iou"].get<double>(), (0.9 + 0.8 + 0.7 + 0.6 + 0.5) / 5);
  // No run typed vessels or planned a needle: those aggregates are left out.
  const size_t needle_aggregates = 15;  // with the robot's 5 at the insertion pose
  EXPECT_EQ(a.size(), AggregateMetricList().size() - 1 - needle_aggregates);
  EXPECT_FALSE(a.contains("needle_runs_sent"));
  EXPECT_FALSE(a.contains("typing_accuracy_mean"));
  std::vector<json> typed = runs;
  typed[0]["typing_accuracy"] = 0.5;
  typed[2]["typing_accuracy"] = 1.0;
  EXPECT_DOUBLE_EQ(AggregateRunMetrics(typed)["typing_accuracy_mean"].get<double>(), 0.75);
  // Needles: run 5 sent none; of the four sent, two cannulated, one low stick that crossed the
  // vein, one miss. Rates over the four; the 95 % Wilson interval of 2 / 4 worked out here.
  std::vector<json> needled = runs;
  auto needle = [](json* m, bool sent, bool success, bool low, bool vein, bool miss) {
    (*m)["needle_sent"] = sent;
    (*m)["cannulation_success"] = sent ? json(success) : json(nullptr);
    (*m)["low_stick"] = sent ? json(low) : json(nullptr);
    (*m)["high_stick"] = sent ? json(false) : json(nullptr);
    (*m)["vein_crossed"] = sent ? json(vein) : json(nullptr);
    (*m)["back_wall_crossed"] = sent ? json(false) : json(nullptr);
    (*m)["needle_miss"] = sent ? json(miss) : json(nullptr);
  };
  needle(&needled[0], true, true, false, false, false);
  needle(&needled[1], true, true, false, false, false);
  needle(&needled[2], true, false, true, true, false);
  needle(&needled[3], true, false, false, false, true);
  needle(&needled[4], false, false, false, false, false);
  const json na = AggregateRunMetrics(needled);
  EXPECT_EQ(na["needle_runs_sent"].get<int>(), 4);
  EXPECT_EQ(na["needle_runs_not_sent"].get<int>(), 1);
  EXPECT_DOUBLE_EQ(na["cannulation_success_rate"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(na["low_stick_rate"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(na["vein_crossing_rate"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(na["needle_miss_rate"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(na["high_stick_rate"].get<double>(), 0.0);
  const double z = 1.959963984540054, nn = 4, p = 0.5;
  const double centre = (p + z * z / (2 * nn)) / (1 + z * z / nn);
  const double half = z * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn)) / (1 + z * z / nn);
  EXPECT_NEAR(na["cannulation_success_ci95_low"].get<double>(), centre - half, 1e-9);  // 0.150
  EXPECT_NEAR(na["cannulation_success_ci95_high"].get<double>(), centre + half, 1e-9);  // 0.850
  EXPECT_NEAR(centre - half, 0.1500, 5e-4);
  EXPECT_FALSE(na.contains("insertion_reachable_rate"));
  // Robot runs at the insertion pose: runs 1-4 checked it (run 3 out of reach, 40 mm off; run 4
  // touched the leg), run 5 is a straight sweep. Rate 3 / 4; errors of the reachable 0.01, 0.03,
  // 0.02 mm (median 0.02, max 0.03) and 0.002, 0.001, 0.004 deg.
  std::vector<json> robot = needled;
  auto reach = [](json* m, bool reachable, double mm, double deg, int contacts) {
    (*m)["insertion_reachable"] = reachable;
    (*m)["insertion_pose_error_mm"] = mm;
    (*m)["insertion_pose_error_deg"] = deg;
    (*m)["insertion_robot_contacts"] = contacts;
  };
  reach(&robot[0], true, 0.01, 0.002, 0);
  reach(&robot[1], true, 0.03, 0.001, 0);
  reach(&robot[2], false, 40.0, 30.0, 0);
  reach(&robot[3], true, 0.02, 0.004, 2);
  const json ra = AggregateRunMetrics(robot);
  EXPECT_DOUBLE_EQ(ra["insertion_reachable_rate"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(ra["insertion_pose_error_median_mm"].get<double>(), 0.02);
  EXPECT_DOUBLE_EQ(ra["insertion_pose_error_max_mm"].get<double>(), 0.03);
  EXPECT_DOUBLE_EQ(ra["insertion_pose_error_max_deg"].get<double>(), 0.004);
  EXPECT_EQ(ra["runs_insertion_contact"].get<int>(), 1);
  const json none = AggregateRunMetrics({});
  EXPECT_TRUE(none["success_rate"].is_null());
  EXPECT_TRUE(none["target_error_mean_mm"].is_null());
}

TEST(MetricsDoc, IsCurrent) {
  const char* kDoc = "docs/metrics.md";
  const std::string doc = MetricsMarkdown();
  if (std::getenv("BIFURC_UPDATE_DOCS")) {
    std::ofstream(kDoc) << doc;
    return;
  }
  std::ifstream in(kDoc);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), doc) << kDoc << " is stale: run tools/scripts/update-docs.sh";
}

}  // namespace
}  // namespace bifurc
