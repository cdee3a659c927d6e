// The scenario runner as a library (issue 8): the default scenario end to end, the backends'
// quality, stage reuse through the cache, and job-count independence.
#include "tools/runner.h"

#include <gtest/gtest.h>

#include "pipeline/check.h"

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
  EXPECT_EQ(r.timing.size(), StageNames().size());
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
  for (const char* file : {"scenarios/default.yaml", "scenarios/pig.yaml", "scenarios/phantom.yaml"}) {
    for (double target : {0.6, 0.75, 0.9}) {
      const RunResult r = RunScenario(
          Load(file, {"segmentation.backend=degraded", "segmentation.target_iou=" + std::to_string(target)}), o);
      EXPECT_NEAR(r.segmentation->quality.mean_iou, target, 0.03) << file << " at " << target;
    }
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
  for (const StageTime& t : b.timing)
    EXPECT_EQ(t.cached, t.stage != "pipeline" && t.stage != "scoring") << t.stage;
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
  for (const StageTime& t : c.timing)
    if (t.stage == "segmentation") EXPECT_TRUE(t.cached);
    else if (t.stage == "detection") EXPECT_FALSE(t.cached);
  // A segmentation key: frames are reused, segmentation is redone.
  std::vector<std::string> seg = shorter;
  seg.push_back("segmentation.backend=classical");
  const RunResult d = RunScenario(Load("scenarios/default.yaml", seg), o);
  EXPECT_TRUE(d.timing[2].cached);   // frames
  EXPECT_FALSE(d.timing[3].cached);  // segmentation
  EXPECT_EQ(KeysOf(Load("scenarios/default.yaml", shorter)).frames, KeysOf(Load("scenarios/default.yaml", seg)).frames);
  EXPECT_NE(KeysOf(Load("scenarios/default.yaml", shorter)).anatomy,
            KeysOf(Load("scenarios/default.yaml", {"scan.length_mm=70", "seed=2"})).anatomy);
}

TEST(Runner, RealismKeysEnterTheFramesKeyOnly) {
  // Issue 13: a realism key changes the frames (and later) stages, not the anatomy or poses.
  const StageKeys a = KeysOf(Load("scenarios/default.yaml", {}));
  for (const std::string set : {"ultrasound.realism.pulsation.heart_rate_bpm=90",
                                "ultrasound.realism.compression.straight_sweep_force_n=4",
                                "ultrasound.realism.lookalikes.lymph_nodes=0", "ultrasound.realism.enabled=false"}) {
    const StageKeys b = KeysOf(Load("scenarios/default.yaml", {set}));
    EXPECT_EQ(a.anatomy, b.anatomy) << set;
    EXPECT_EQ(a.poses, b.poses) << set;
    EXPECT_NE(a.frames, b.frames) << set;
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
