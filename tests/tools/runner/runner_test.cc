// The scenario runner as a library: the default scenario end to end, the backends'
// quality, stage reuse through the cache, and job-count independence.
#include "pipeline/scoring/score_json.h"
#include "tools/runner/runner.h"
#include "tools/report/run_report.h"

#include <gtest/gtest.h>

#include "pipeline/core/check.h"
#include "tests/test_size.h"

namespace bifurc {
namespace {

Scenario Load(const std::string& file, const std::vector<std::string>& sets = {}) {
  return LoadScenario(file, sets);
}

TEST(Runner, DefaultScenarioWithTheOracleFindsTheTarget) {
  const RunResult r = RunScenario(Load("scenarios/default.yaml"));
  const Score& s = r.score;
  ASSERT_TRUE(s.target_found);
  RecordProperty("target_error_mm", std::to_string(s.target_error_mm));
  EXPECT_LT(s.target_error_mm, 3.0);
  EXPECT_EQ(s.false_positives, 0);
  ASSERT_TRUE(s.insertion.has_value());
  EXPECT_TRUE(s.insertion->hit) << s.insertion->distance_to_range_mm << " mm from the range";
  EXPECT_DOUBLE_EQ(r.segmentation->quality.mean_iou, 1.0);
  EXPECT_EQ(r.timing.size(), StageNamesOf(r.scenario).size());  // BIFURC: no method stage
}

TEST(Runner, ClassicalSegmentationIouOnTheDefaultScenario) {
  const RunResult r = RunScenario(Load("scenarios/default.yaml", {"segmentation.backend=classical"}));
  RecordProperty("classical_mean_iou", std::to_string(r.segmentation->quality.mean_iou));
  EXPECT_GT(r.segmentation->quality.mean_iou, 0.7);
}

TEST(Runner, DegradedReachesItsTargetIouOnThreeAnatomies) {
  StageCache cache;
  RunOptions o;
  o.cache = &cache;
  // Under the sanitizers (tests/test_size.h) the middle target only, on the three anatomies'
  // first 60 mm.
  const std::vector<double> targets =
      testing_size::Reduced() ? std::vector<double>{0.75} : std::vector<double>{0.6, 0.75, 0.9};
  for (const char* file : {"scenarios/default.yaml", "scenarios/pig.yaml", "scenarios/phantom.yaml"}) {
    for (double target : targets) {
      std::vector<std::string> set = {"segmentation.backend=degraded", "segmentation.target_iou=" + std::to_string(target)};
      if (testing_size::Reduced()) set.push_back("scan.length_mm=60");
      const RunResult r = RunScenario(Load(file, set), o);
      EXPECT_NEAR(r.segmentation->quality.mean_iou, target, 0.03) << file << " at " << target;
    }
  }
}

TEST(Runner, PaperProfilesReachTheirIouOnThreeAnatomies) {
  StageCache cache;
  RunOptions o;
  o.cache = &cache;
  for (const char* profile : {"paper_pigs", "paper_phantom"})
    for (const char* file : {"scenarios/default.yaml", "scenarios/pig_paper.yaml", "scenarios/phantom.yaml"}) {
      const RunResult r = RunScenario(Load(file, {"segmentation.backend=degraded", "segmentation.target_iou=0.66",
                                                  std::string("segmentation.degraded.profile=") + profile}),
                                      o);
      EXPECT_NEAR(r.segmentation->quality.mean_iou, 0.66, 0.03) << file << " " << profile;
      if (testing_size::Reduced()) break;  // one anatomy per profile under the sanitizers
    }
}

TEST(Runner, DownstreamKeysReuseUpstreamStages) {
  StageCache cache;
  RunOptions o;
  o.cache = &cache;
  const std::vector<std::string> shorter = {"scan.length_mm=70"};
  const RunResult a = RunScenario(Load("scenarios/default.yaml", shorter), o);
  // A post-detection key: everything up to detection comes from the cache.
  std::vector<std::string> bd = shorter;
  bd.push_back("pipeline.delta_bd_mm=6");
  const RunResult b = RunScenario(Load("scenarios/default.yaml", bd), o);
  // (The needle acts on BIFURC's result: it is sent again.)
  for (const StageTime& t : b.timing)
    EXPECT_EQ(t.cached, t.stage != "pipeline" && t.stage != "needle" && t.stage != "scoring" && t.stage != "diagnosis")
        << t.stage;  // the pipeline, scoring and diagnosis always run; the needle acts on the pipeline's result
  // ... and gives what a cold run gives.
  const RunResult cold = RunScenario(Load("scenarios/default.yaml", bd));
  ASSERT_EQ(b.pipeline.bifurcations.bifurcations.size(), cold.pipeline.bifurcations.bifurcations.size());
  for (size_t i = 0; i < cold.pipeline.bifurcations.bifurcations.size(); ++i)
    EXPECT_EQ(b.pipeline.bifurcations.bifurcations[i].position_W, cold.pipeline.bifurcations.bifurcations[i].position_W);
  EXPECT_EQ(ScoreMetricsJson(b.score).dump(), ScoreMetricsJson(cold.score).dump());
  // An erosion key: detection is redone, segmentation is not.
  std::vector<std::string> ds = shorter;
  ds.push_back("pipeline.delta_s_px=8");
  const RunResult c = RunScenario(Load("scenarios/default.yaml", ds), o);
  for (const StageTime& t : c.timing) {
    if (t.stage == "segmentation") {
      EXPECT_TRUE(t.cached);
    } else if (t.stage == "detection") {
      EXPECT_FALSE(t.cached);
    }
  }
  // A segmentation key: frames are reused, segmentation is redone.
  std::vector<std::string> seg = shorter;
  seg.push_back("segmentation.backend=classical");
  const RunResult d = RunScenario(Load("scenarios/default.yaml", seg), o);
  EXPECT_TRUE(d.timing[2].cached);   // frames
  EXPECT_FALSE(d.timing[3].cached);  // segmentation
  EXPECT_EQ(KeysOf(Load("scenarios/default.yaml", shorter))[Stage::kFrames], KeysOf(Load("scenarios/default.yaml", seg))[Stage::kFrames]);
  EXPECT_NE(KeysOf(Load("scenarios/default.yaml", shorter))[Stage::kAnatomy],
            KeysOf(Load("scenarios/default.yaml", {"scan.length_mm=70", "seed=2"}))[Stage::kAnatomy]);
}

// Robot sweeps check the UR3e at the needle's insertion pose (issue 41): the default robot
// scenario reaches it without an arm or guide contact, the executed needle lies on the planned
// line (the pose reached is the pose commanded), and result.json carries `needle.robot`; a
// straight sweep checks nothing.
TEST(Runner, ANeedleWhoseEntryLiesBeyondTheModelledLegIsNotSent) {
  // A shallow antegrade needle from the site of the default scenario's bifurcation enters the skin
  // about 50 mm cranial of it: beyond a leg that starts 30 mm above the ligament. The run is
  // scored; the needle is not sent and says why (the site is BIFURC's, so this is an outcome of
  // the run, not a bad key).
  const RunResult r = RunScenario(Load("scenarios/default.yaml", {"needle.guide_angle_deg=20", "needle.direction=antegrade",
                                                                  "phantom.geometry.cranial_extent_mm=30"}));
  ASSERT_TRUE(r.needle);
  EXPECT_FALSE(r.needle->plan.sent);
  EXPECT_NE(r.needle->plan.not_sent.find("beyond the modelled leg (-30 to 110 mm)"), std::string::npos)
      << r.needle->plan.not_sent;
  const nlohmann::json j = RunResultJson(r, "scenarios/default.yaml");
  EXPECT_FALSE(j["metrics"]["needle_sent"].get<bool>());
  EXPECT_TRUE(j["metrics"]["target_found"].get<bool>());
}

TEST(Runner, RobotRunChecksTheInsertionPose) {
  const RunResult r = RunScenario(Load("scenarios/robot.yaml"));
  ASSERT_TRUE(r.needle);
  ASSERT_TRUE(r.needle->plan.sent) << r.needle->plan.not_sent;
  const InsertionReachResult& reach = r.needle->robot;
  EXPECT_TRUE(reach.checked);
  EXPECT_TRUE(reach.reachable);
  EXPECT_LT(reach.position_error_mm, 0.1);
  EXPECT_LT(reach.orientation_error_deg, 0.1);
  EXPECT_TRUE(reach.contacts.empty()) << reach.contacts.front();
  EXPECT_TRUE(reach.joints_at_limit.empty());
  EXPECT_TRUE(reach.probe_on_skin);
  // The executed line is the planned one moved by at most the pose error.
  EXPECT_LT(std::acos(std::min(1.0, r.needle->direction_W.dot(r.needle->plan.direction_W))) * 180 / M_PI, 0.1);
  const Eigen::Vector3d off = r.needle->entry_W - r.needle->plan.entry_W;
  EXPECT_LT((off - off.dot(r.needle->plan.direction_W) * r.needle->plan.direction_W).norm(), 0.1e-3);
  const nlohmann::json j = RunResultJson(r, "scenarios/robot.yaml");
  EXPECT_TRUE(j["needle"]["robot"]["checked"].get<bool>());
  EXPECT_TRUE(j["needle"]["robot"]["reachable"].get<bool>());
  EXPECT_TRUE(j["metrics"]["insertion_reachable"].get<bool>());
  EXPECT_EQ(j["metrics"]["insertion_robot_contacts"].get<int>(), 0);
  const RunResult straight = RunScenario(Load("scenarios/default.yaml", {"scan.length_mm=30"}));
  ASSERT_TRUE(straight.needle);
  EXPECT_FALSE(straight.needle->robot.checked);
  const nlohmann::json js = RunResultJson(straight, "scenarios/default.yaml");
  EXPECT_FALSE(js["metrics"].contains("insertion_reachable"));
  EXPECT_FALSE(js.contains("needle") && js["needle"].contains("robot"));
}

TEST(Runner, ErosionKeyCoversTheErosionRulesButNotTheThresholds) {
  const std::vector<std::string> base = {"scan.length_mm=30"};
  const StageKeys k = KeysOf(Load("scenarios/default.yaml", base));
  auto with = [&](const std::string& set) {
    std::vector<std::string> sets = base;
    sets.push_back(set);
    return KeysOf(Load("scenarios/default.yaml", sets));
  };
  // delta_s_px and delta_n_px change the detection, not the erosion trees.
  for (const char* set : {"pipeline.delta_s_px=9", "pipeline.delta_n_px=2", "pipeline.delta_bd_mm=6"}) {
    EXPECT_EQ(with(set)[Stage::kErosion], k[Stage::kErosion]) << set;
    EXPECT_EQ(with(set)[Stage::kSegmentation], k[Stage::kSegmentation]) << set;
  }
  EXPECT_NE(with("pipeline.delta_s_px=9")[Stage::kDetection], k[Stage::kDetection]);
  // What erosion reads changes both keys; so does the segmentation.
  for (const char* set : {"pipeline.max_erosion_iterations=5", "pipeline.erosion_stop=global",
                          "pipeline.erosion_rule=box_threshold", "segmentation.backend=classical"}) {
    EXPECT_NE(with(set)[Stage::kErosion], k[Stage::kErosion]) << set;
    EXPECT_NE(with(set)[Stage::kDetection], k[Stage::kDetection]) << set;
  }
  EXPECT_EQ(KeysFrom(Load("scenarios/default.yaml", base), RunOptions{}, k, Stage::kErosion), k);
}

// Rows that differ only in delta_s_px / delta_n_px walk the cached erosion trees: each must give
// what erosion and detection straight from the masks give (no trees), and an erosion key that
// changes must not be served another's trees.
TEST(Runner, DeltaSRowsOnSharedErosionTreesEqualColdRuns) {
  StageCache cache;
  RunOptions o;
  o.cache = &cache;
  const std::vector<std::vector<std::string>> rows = {
      {"pipeline.delta_s_px=6"},
      {"pipeline.delta_s_px=8.5"},
      {"pipeline.delta_s_px=4.25", "pipeline.delta_n_px=2"},
      {"pipeline.delta_s_px=8.5", "pipeline.max_erosion_iterations=2"},
      {"pipeline.delta_s_px=5", "pipeline.erosion_stop=global"}, {"pipeline.delta_s_px=11"}};
  for (const auto& row : rows) {
    std::vector<std::string> sets = {"scan.length_mm=40"};
    sets.insert(sets.end(), row.begin(), row.end());
    const Scenario s = Load("scenarios/default.yaml", sets);
    const RunResult warm = RunScenario(s, o);
    const std::vector<FrameDetections> direct =
        DetectAllFrames(warm.poses->sweep, warm.segmentation->output.masks, s.pipeline);
    const std::string what = row.back();
    ASSERT_EQ(warm.pipeline.detections.size(), direct.size()) << what;
    size_t found = 0;
    for (size_t f = 0; f < direct.size(); ++f) {
      const auto &a = warm.pipeline.detections[f], &b = direct[f];
      found += b.detections.size();
      EXPECT_EQ(a.segments_before_erosion, b.segments_before_erosion) << what << " frame " << f;
      EXPECT_EQ(a.dropped_as_noise, b.dropped_as_noise) << what << " frame " << f;
      ASSERT_EQ(a.detections.size(), b.detections.size()) << what << " frame " << f;
      for (size_t i = 0; i < a.detections.size(); ++i) {
        EXPECT_EQ(a.detections[i].u_px, b.detections[i].u_px) << what << " frame " << f;
        EXPECT_EQ(a.detections[i].v_px, b.detections[i].v_px) << what << " frame " << f;
        EXPECT_EQ(a.detections[i].radius_px, b.detections[i].radius_px) << what << " frame " << f;
        EXPECT_EQ(a.detections[i].erosion_iterations, b.detections[i].erosion_iterations) << what;
        EXPECT_EQ(a.detections[i].converged, b.detections[i].converged) << what;
        EXPECT_EQ(a.detections[i].label, b.detections[i].label) << what;
      }
    }
    EXPECT_GT(found, 0u) << what;  // vessels were detected
  }
}

TEST(Runner, RealismKeysEnterTheFramesKeyOnly) {
  // Issue 13: a realism key changes the frames (and later) stages, not the anatomy or poses.
  const StageKeys a = KeysOf(Load("scenarios/default.yaml", {}));
  for (const std::string set : {"ultrasound.realism.pulsation.heart_rate_bpm=90",
                                "ultrasound.realism.compression.straight_sweep_force_n=4",
                                "ultrasound.realism.lookalikes.lymph_nodes=0", "ultrasound.realism.enabled=false"}) {
    const StageKeys b = KeysOf(Load("scenarios/default.yaml", {set}));
    EXPECT_EQ(a[Stage::kAnatomy], b[Stage::kAnatomy]) << set;
    EXPECT_EQ(a[Stage::kPoses], b[Stage::kPoses]) << set;
    EXPECT_NE(a[Stage::kFrames], b[Stage::kFrames]) << set;
  }
}

TEST(Runner, FrameBytesDoNotDependOnTheJobCount) {
  const Scenario s = Load("scenarios/default.yaml", {"scan.length_mm=15"});
  RunOptions one, two;
  one.jobs = 1;
  two.jobs = 2;
  one.until = two.until = RunUntil::kFrames;
  const RunResult a = RunScenario(s, one), b = RunScenario(s, two);
  ASSERT_EQ(a.frames->bmode.size(), b.frames->bmode.size());
  for (size_t k = 0; k < a.frames->bmode.size(); ++k) {
    EXPECT_EQ(cv::countNonZero(a.frames->bmode[k] != b.frames->bmode[k]), 0) << k;
    EXPECT_EQ(cv::countNonZero(a.frames->labels[k] != b.frames->labels[k]), 0) << k;
  }
}

TEST(Runner, HumanInsertionRangeEndsAtTheInguinalLigament) {
  // A 26 mm CFA: the range 20-50 mm cranial of the carina reaches the ligament plane y_L = 0
  // (W = L for a straight sweep) and ends there.
  const RunResult r = RunScenario(Load("scenarios/short_cfa.yaml"));
  const InsertionRange& range = r.score.insertion_range;
  EXPECT_EQ(range.clip, InsertionClip::kLigament);
  ASSERT_TRUE(range.available);
  EXPECT_TRUE(range.clipped);
  EXPECT_EQ(range.clipped_by, "ligament");
  EXPECT_NEAR(range.samples.back().p_W.y(), 0.0, 1e-6);
  for (size_t k = 0; k + 1 < range.samples.size(); ++k) EXPECT_GT(range.samples[k].p_W.y(), 0.0);
  EXPECT_LT(range.far_m, 0.05);
  // The whole range (vessel end only) goes on past the ligament.
  const RunResult v = RunScenario(Load("scenarios/short_cfa.yaml", {"scoring.insertion_clip=vessel_end"}));
  EXPECT_FALSE(v.score.insertion_range.clipped);
  EXPECT_LT(v.score.insertion_range.samples.back().p_W.y(), -0.005);
}

TEST(Runner, PigInsertionRangeRunsAlongTheScannedParentAndCanBeEmpty) {
  StageCache cache;
  RunOptions o;
  o.cache = &cache;
  // A sweep that starts 45 mm cranial of the ligament: the pig's range is its parent artery 20
  // to 50 mm above the carina wherever the sweep imaged it, across the ligament plane.
  const RunResult r = RunScenario(Load("scenarios/pig.yaml", {"scan.start_in_L_mm=[0,-45,0]", "scan.length_mm=160"}), o);
  const InsertionRange& range = r.score.insertion_range;
  EXPECT_EQ(range.clip, InsertionClip::kScanned);
  ASSERT_TRUE(range.available);
  const double carina_y = r.truth.bifurcations[0].carina_W.y();
  const double far_y = range.samples.back().p_W.y();
  EXPECT_LT(far_y, 0.0) << "the range crosses the ligament plane";
  // It ends where the sweep begins or at 50 mm, whichever comes first.
  if (range.clipped) {
    EXPECT_EQ(range.clipped_by, "sweep");
    EXPECT_NEAR(far_y, -0.045, 2e-3);
  } else {
    EXPECT_NEAR(range.far_m, 0.05, 1e-9);
  }
  EXPECT_GT(carina_y - far_y, 0.02);
  EXPECT_FALSE(ScoreMetricsJson(r.score)["insertion_range_empty"].get<bool>());
  // A sweep that starts 15 mm cranial of the carina images nothing 20 mm above it: empty.
  const double start_mm = (carina_y - 0.015) * 1e3;
  const RunResult e = RunScenario(
      Load("scenarios/pig.yaml", {"scan.start_in_L_mm=[0," + std::to_string(start_mm) + ",0]", "scan.length_mm=100"}), o);
  EXPECT_FALSE(e.score.insertion_range_available);
  EXPECT_TRUE(ScoreMetricsJson(e.score)["insertion_range_empty"].get<bool>());
  EXPECT_FALSE(ScoreMetricsJson(e.score)["insertion_hit"].get<bool>());
  EXPECT_NE(RunSummary(e, "pig.yaml").find("the insertion range is empty (insertion_range_empty)"), std::string::npos);
}

TEST(Runner, FaultsNeedRobotPoses) {
  try {
    RunScenario(Load("scenarios/default.yaml", {"scan.faults.pose_delay_ms=10"}));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "scan.faults: faults act on the robot's recording; set scan.poses: robot (got scan.poses: "
              "straight with a fault set)");
  }
}

}  // namespace
}  // namespace bifurc
