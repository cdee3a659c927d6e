// Bifurcation pairs and their grouping: vessels that run close together must not
// swallow a real bifurcation, and no rule but single_linkage may make one bifurcation out of
// pairs farther apart than bifurcation_group_mm.
#include "pipeline/method/bifurcation.h"

#include <gtest/gtest.h>

#include <map>

#include "pipeline/method/pipeline.h"
#include "sim/analytic_tubes.h"

namespace bifurc {
namespace {

// A Y (parent r 3.5 mm at 20 mm depth, children r 2.6 mm at +-30 deg, junction at y = 60 mm)
// and a straight vein beside the parent, medial and deeper, 9.4 mm from the parent's
// centreline for the whole sweep: closer than delta_bd_mm (10), so every frame has a
// parent-vein pair, and close enough to the medial child's line to merge with it.
std::vector<Tube> YBesideAParallelVein() {
  std::vector<Tube> tubes = MakeY(YSpec{}, 1, 2);
  tubes.push_back(MakeStraightTube(-5, 28, 3, 3, -20, 200, 3));
  return tubes;
}

PipelineResult RunTubes(const std::vector<Tube>& tubes, const PipelineConfig& config) {
  AnalyticSweepSpec spec;
  spec.frames = 100;
  const AnalyticSweep s = MakeAnalyticSweep(tubes, spec);
  return RunPipeline(s.sweep, s.masks, config);
}

double NearestToCarinaMm(const PipelineResult& r) {
  const Eigen::Vector3d carina = YGroundTruth(YSpec{}).carina_W;
  double best = 1e9;
  for (const Bifurcation& b : r.bifurcations.bifurcations)
    best = std::min(best, (b.position_W - carina).norm() * 1e3);
  return best;
}

TEST(BifurcationGrouping, ParallelVesselsDoNotSwallowTheBranch) {
  const std::vector<Tube> tubes = YBesideAParallelVein();
  PipelineConfig config;  // pigs: source_pair_runs
  config.bifurcation_pairs = BifurcationPairs::kAny;  // the grouping rules under the paper's rule
  const PipelineResult r = RunTubes(tubes, config);
  // The situation of the bug: every track in one merged group, pairs in every frame.
  ASSERT_EQ(r.merging.merged.size(), 1u) << "the test needs the vein merged with the Y";
  EXPECT_EQ(r.merging.merged[0].source_tracks.size(), 3u);
  EXPECT_LT(NearestToCarinaMm(r), 3.0);

  // Complete linkage keeps groups small but mixes source pairs: the branch's pairs join a
  // parent-vein group that started just before the carina (5.5 mm off here). Closer than the
  // chain, not as good as the runs.
  config.bifurcation_grouping = BifurcationGrouping::kCompleteLinkage;
  EXPECT_LT(NearestToCarinaMm(RunTubes(tubes, config)), 10.0);

  // The old rule chains the parent-vein pairs from the first frame into the branch's pairs.
  config.bifurcation_grouping = BifurcationGrouping::kSingleLinkage;
  const PipelineResult chained = RunTubes(tubes, config);
  EXPECT_GT(NearestToCarinaMm(chained), 10.0);
}

// The pig situation (docs/results.md): a vein running within delta_bd of the artery from the
// sweep's first frame and merged with it. The paper's rule (any) reports the artery-vein run
// that starts at the first frame and the new branch's pairs with the vein beside its pair with
// the parent; branch_start keeps only the branch appearing, with its nearest partner: one
// bifurcation, at the carina.
TEST(BifurcationPairs, BranchStartKeepsOnlyTheBranchAppearing) {
  const std::vector<Tube> tubes = YBesideAParallelVein();
  PipelineConfig config;
  config.bifurcation_pairs = BifurcationPairs::kAny;
  const PipelineResult any = RunTubes(tubes, config);
  ASSERT_EQ(any.merging.merged.size(), 1u);
  ASSERT_GE(any.bifurcations.bifurcations.size(), 2u) << "the situation the rule is for";
  const auto& first = any.bifurcations.bifurcations.front();
  EXPECT_EQ(first.time_s, 0.0) << "the paper's rule reports the vessels together at the start";

  config.bifurcation_pairs = BifurcationPairs::kBranchStart;
  const PipelineResult starts = RunTubes(tubes, config);
  ASSERT_EQ(starts.bifurcations.bifurcations.size(), 1u);
  EXPECT_GT(starts.bifurcations.bifurcations[0].time_s, 0.0);
  EXPECT_LT(NearestToCarinaMm(starts), 3.0);
  EXPECT_TRUE(starts.bifurcations.bifurcations[0].insertion.has_value());
}

// Without a vessel beside it, a Y gives the same bifurcation under both rules.
TEST(BifurcationPairs, BranchStartLeavesALoneYAsItIs) {
  PipelineConfig config;
  const PipelineResult any = RunTubes(MakeY(YSpec{}, 1, 2), config);
  config.bifurcation_pairs = BifurcationPairs::kBranchStart;
  const PipelineResult starts = RunTubes(MakeY(YSpec{}, 1, 2), config);
  ASSERT_EQ(any.bifurcations.bifurcations.size(), 1u);
  ASSERT_EQ(starts.bifurcations.bifurcations.size(), 1u);
  EXPECT_EQ(any.bifurcations.bifurcations[0].position_W, starts.bifurcations.bifurcations[0].position_W);
}

TEST(BifurcationGrouping, NoGroupSpansMoreThanTheGroupDistance) {
  for (BifurcationGrouping rule :
       {BifurcationGrouping::kSourcePairRuns, BifurcationGrouping::kCompleteLinkage}) {
    for (double group_mm : {2.0, 10.0, 30.0}) {
      PipelineConfig config;
      config.bifurcation_grouping = rule;
      config.bifurcation_group_mm = group_mm;
      config.delta_t_s = 0.1;  // several pairs per frame, as pig4 makes them
      const PipelineResult r = RunTubes(YBesideAParallelVein(), config);
      std::map<int, std::vector<Eigen::Vector3d>> groups;
      for (const BifurcationPair& p : r.bifurcations.pairs)
        if (p.group >= 0) groups[p.group].push_back(p.midpoint_W);
      ASSERT_EQ(groups.size(), r.bifurcations.bifurcations.size());
      for (const auto& [g, mids] : groups) {
        EXPECT_EQ(static_cast<int>(mids.size()), r.bifurcations.bifurcations[g].pair_count);
        for (const auto& x : mids)
          for (const auto& y : mids) EXPECT_LT((x - y).norm() * 1e3, group_mm);
      }
    }
  }
}

// Constructed tracks: sources 0 and 1 run 5 mm apart for frames 0-19, part to 30 mm for
// frames 20-29, and come within 5 mm again for frames 30-39 (a second run of the same source
// pair); source 2 leaves source 0 at frame 50. Expected: runs at frames 0, 30 and 50.
TEST(BifurcationGrouping, SourcePairRunsGiveOneBifurcationPerRunAtItsEarliestPair) {
  MergedTrack m;
  m.id = 0;
  m.source_tracks = {0, 1, 2};
  for (int f = 0; f < 80; ++f) {
    const double t = f / 30.0, y = f * 1.667e-3;
    auto add = [&](int src, double x_mm) {
      TrackPoint p;
      p.frame_index = f;
      p.time_s = t;
      p.p_W = Eigen::Vector3d(x_mm * 1e-3, y, -0.02);
      p.source_track = src;
      p.detection_index = 0;
      m.points.push_back(p);
    };
    add(0, 0);
    add(1, f < 20 || (f >= 30 && f < 40) ? 5 : 30);
    if (f >= 50) add(2, 0.5 * (f - 50) + 1);  // 1 mm from source 0 at frame 50, then apart
  }
  PipelineConfig config;
  config.bifurcation_pairs = BifurcationPairs::kAny;  // every run, not only branch starts
  const BifurcationResult r = FindBifurcations({m}, config);
  ASSERT_EQ(r.bifurcations.size(), 3u);
  const int frames[3] = {0, 30, 50};
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(r.bifurcations[k].time_s, frames[k] / 30.0, 1e-9) << "bifurcation " << k;
  EXPECT_EQ(r.bifurcations[2].source_track_a + r.bifurcations[2].source_track_b, 2);
  // The 20-frame run spans 33 mm: only its first 10 mm (6 frames at 1.667 mm) form the
  // bifurcation; the rest of the run is in no group.
  EXPECT_EQ(r.bifurcations[0].pair_count, 6);
  int ungrouped = 0;
  for (const BifurcationPair& p : r.pairs) ungrouped += p.group < 0;
  EXPECT_GT(ungrouped, 0);

  // Single linkage makes the whole first run, 32 mm long, one bifurcation of 20 pairs.
  config.bifurcation_grouping = BifurcationGrouping::kSingleLinkage;
  EXPECT_EQ(FindBifurcations({m}, config).bifurcations[0].pair_count, 20);
}

}  // namespace
}  // namespace bifurc
