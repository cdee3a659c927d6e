// End-to-end tests of the pipeline on analytic tube sweeps with closed-form ground truth.
#include "pipeline/method/pipeline.h"

#include <gtest/gtest.h>

#include "sim/analytic_tubes.h"

namespace bifurc {
namespace {

PipelineResult RunSweep(const std::vector<Tube>& tubes, const AnalyticSweepSpec& spec,
                   const PipelineConfig& cfg = PipelineConfig{}) {
  const AnalyticSweep s = MakeAnalyticSweep(tubes, spec);
  return RunPipeline(s.sweep, s.masks, cfg);
}

// Distance from p to the segment [a, b].
double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double s = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + s * ab)).norm();
}

TEST(PipelineEndToEnd, YBifurcationIsFoundAtTheCarinaWithInsertionPointInTheParent) {
  YSpec y;
  AnalyticSweepSpec spec;
  spec.frames = 90;
  spec.tilt_deg = 5;
  spec.pose_time_offset_s = 0.05;
  const std::vector<Tube> tubes = MakeY(y);
  const PipelineResult r = RunSweep(tubes, spec);
  const YGeometry truth = YGroundTruth(y);
  ASSERT_EQ(r.bifurcations.bifurcations.size(), 1u);
  const Bifurcation& b = r.bifurcations.bifurcations[0];
  RecordProperty("carina_error_mm", std::to_string((b.position_W - truth.carina_W).norm() * 1e3));
  EXPECT_LT((b.position_W - truth.carina_W).norm() * 1e3, 3.0)
      << "found at " << (b.position_W * 1e3).transpose() << ", carina "
      << (truth.carina_W * 1e3).transpose();
  ASSERT_TRUE(b.insertion.has_value());
  const Eigen::Vector3d q = b.insertion->point.p_W;
  EXPECT_NEAR(b.insertion->distance_to_bifurcation_mm, 20.0, 1.0);
  EXPECT_LT(q.y(), b.position_W.y()) << "insertion point must be cranial (earlier in the scan)";
  // Inside the parent lumen: within the parent radius of the parent centreline.
  EXPECT_LT(DistanceToSegment(q, tubes[0].a_W, tubes[0].b_W), y.parent_radius_mm * 1e-3);
}

TEST(PipelineEndToEnd, TwoParallelVesselsGiveNoBifurcation) {
  AnalyticSweepSpec spec;
  spec.frames = 90;
  const PipelineResult r = RunSweep({MakeStraightTube(-6, 20, 3, 3, -20, 200, 1),
                                MakeStraightTube(6, 22, 3, 3, -20, 200, 2)},
                               spec);
  EXPECT_EQ(r.tracks.size(), 2u);
  EXPECT_EQ(r.merging.merged.size(), 2u);
  EXPECT_TRUE(r.bifurcations.bifurcations.empty());
}

TEST(PipelineEndToEnd, VesselInterruptedBySixFramesGivesNoBifurcation) {
  AnalyticSweepSpec spec;
  spec.frames = 90;
  spec.empty_frames = {40, 41, 42, 43, 44, 45};
  const PipelineResult r = RunSweep({MakeStraightTube(0, 20, 3, 3, -20, 200, 1)}, spec);
  EXPECT_EQ(r.tracks.size(), 2u) << "the track must terminate after 5 missed frames";
  EXPECT_TRUE(r.bifurcations.bifurcations.empty());

  // Four missing frames: one track, gap filled by interpolation.
  spec.empty_frames = {40, 41, 42, 43};
  const PipelineResult r4 = RunSweep({MakeStraightTube(0, 20, 3, 3, -20, 200, 1)}, spec);
  ASSERT_EQ(r4.tracks.size(), 1u);
  int interpolated = 0;
  for (const auto& p : r4.tracks[0].points) interpolated += p.interpolated;
  EXPECT_EQ(interpolated, 4);
  EXPECT_TRUE(r4.bifurcations.bifurcations.empty());
}

TEST(PipelineEndToEnd, YNextToAParallelVeinGivesExactlyOneBifurcation) {
  YSpec y;
  std::vector<Tube> tubes = MakeY(y, 1, 2);
  tubes.push_back(MakeStraightTube(-14, 31, 5, 3.5, -20, 200, 3));  // elliptical vein, medial
  AnalyticSweepSpec spec;
  spec.frames = 90;
  const PipelineResult r = RunSweep(tubes, spec);
  ASSERT_EQ(r.bifurcations.bifurcations.size(), 1u);
  EXPECT_LT((r.bifurcations.bifurcations[0].position_W - YGroundTruth(y).carina_W).norm() * 1e3, 3.0);
}

TEST(PipelineEndToEnd, TimingsAreReportedPerStage) {
  AnalyticSweepSpec spec;
  spec.frames = 30;
  const PipelineResult r = RunSweep(MakeY(YSpec{}), spec);
  EXPECT_GT(r.timings.total_ms, 0);
  EXPECT_GE(r.timings.total_ms, r.timings.detection_ms);
}

}  // namespace
}  // namespace bifurc
