#include "pipeline/method/tracking.h"

#include <gtest/gtest.h>

namespace bifurc {
namespace {

// Frames of lifted points from explicit coordinates (mm).
std::vector<std::vector<LiftedPoint>> Frames(const std::vector<std::vector<Eigen::Vector3d>>& mm) {
  std::vector<std::vector<LiftedPoint>> out(mm.size());
  for (size_t f = 0; f < mm.size(); ++f)
    for (size_t k = 0; k < mm[f].size(); ++k) {
      LiftedPoint p;
      p.frame_index = f;
      p.time_s = f / 30.0;
      p.p_W = mm[f][k] * 1e-3;
      p.detection_index = k;
      out[f].push_back(p);
    }
  return out;
}

TEST(Tracking, TwoVesselsKeepTheirIdentitiesWhateverTheDetectionOrder) {
  std::vector<std::vector<Eigen::Vector3d>> mm;
  for (int f = 0; f < 20; ++f) {
    const Eigen::Vector3d a(0, 1.7 * f, -20), b(10, 1.7 * f, -20);
    mm.push_back(f % 2 ? std::vector<Eigen::Vector3d>{b, a} : std::vector<Eigen::Vector3d>{a, b});
  }
  TrackingStats stats;
  const auto tracks = TrackVessels(Frames(mm), PipelineConfig{}, &stats);
  ASSERT_EQ(tracks.size(), 2u);
  for (const auto& t : tracks) {
    ASSERT_EQ(t.points.size(), 20u);
    for (const auto& p : t.points) EXPECT_NEAR(p.p_W.x(), t.points[0].p_W.x(), 1e-12);
  }
}

TEST(Tracking, GateStartsNewTrackAndMissesTerminate) {
  PipelineConfig cfg;
  cfg.delta_td_mm = 5;
  std::vector<std::vector<Eigen::Vector3d>> mm;
  for (int f = 0; f < 10; ++f) mm.push_back({{0, 1.7 * f, -20}});
  mm.push_back({{30, 17, -20}});  // a jump beyond the gate: new track, old one misses
  TrackingStats stats;
  auto tracks = TrackVessels(Frames(mm), cfg, &stats);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(stats.gated_assignments, 1);
  EXPECT_EQ(tracks[1].points.size(), 1u);

  // Gap of max_missed_frames - 1 empty frames continues the track; max_missed_frames ends it.
  for (int gap : {4, 5}) {
    std::vector<std::vector<Eigen::Vector3d>> g;
    for (int f = 0; f < 30; ++f) {
      if (f >= 10 && f < 10 + gap) g.push_back({});
      else g.push_back({{0, 1.7 * f, -20}});
    }
    TrackingStats s;
    const auto t = TrackVessels(Frames(g), PipelineConfig{}, &s);
    EXPECT_EQ(t.size(), gap == 4 ? 1u : 2u) << "gap " << gap;
  }
}

TEST(Tracking, ForbidInCostDiffersFromRejectAfter) {
  // Tracks end at A=(0,0) and B=(0.1,2.9); new points p=(0.1,0) and q=(2.66,1.155); gate 3 mm.
  // Distances: A-p 0.1, B-q 3.098 (beyond the gate), A-q 2.9, B-p 2.9.
  // Plain optimum {A-p, B-q} = 3.198 < {A-q, B-p} = 5.8, so reject_after assigns A-p, refuses
  // B-q and q starts a third track; forbid_in_cost picks the admissible {A-q, B-p}.
  PipelineConfig cfg;
  cfg.delta_td_mm = 3.0;
  const std::vector<std::vector<Eigen::Vector3d>> mm = {{{0, 0, 0}, {0.1, 2.9, 0}},
                                                        {{0.1, 0, 0}, {2.66, 1.155, 0}}};
  cfg.gating = TrackGating::kRejectAfter;
  TrackingStats s1;
  const auto r1 = TrackVessels(Frames(mm), cfg, &s1);
  EXPECT_EQ(r1.size(), 3u);
  EXPECT_EQ(s1.gated_assignments, 1);
  cfg.gating = TrackGating::kForbidInCost;
  TrackingStats s2;
  const auto r2 = TrackVessels(Frames(mm), cfg, &s2);
  ASSERT_EQ(r2.size(), 2u);
  EXPECT_NEAR(r2[0].points.back().p_W.x() * 1e3, 2.66, 1e-9);
  EXPECT_NEAR(r2[1].points.back().p_W.x() * 1e3, 0.1, 1e-9);
  EXPECT_EQ(s2.gated_assignments, 0);
}

TEST(Tracking, DenoiseDiscardsShortTracksAndRemovesOutliers) {
  std::vector<std::vector<Eigen::Vector3d>> mm;
  for (int f = 0; f < 20; ++f) mm.push_back({{0, 1.7 * f, -20}});
  mm[10][0] = {0, 17 + 0.0, -20 + 12};  // one spurious jump within the gate
  mm.push_back({});
  TrackingStats stats;
  PipelineConfig cfg;
  auto tracks = TrackVessels(Frames(mm), cfg, &stats);
  ASSERT_EQ(tracks.size(), 1u);
  auto kept = DenoiseTracks(tracks, cfg, &stats);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].points.size(), 19u);
  EXPECT_EQ(stats.outliers_removed, 1);
  // A 4-point track is discarded.
  std::vector<std::vector<Eigen::Vector3d>> short_mm;
  for (int f = 0; f < 4; ++f) short_mm.push_back({{0, 1.7 * f, -20}});
  TrackingStats s2;
  EXPECT_TRUE(DenoiseTracks(TrackVessels(Frames(short_mm), cfg, &s2), cfg, &s2).empty());
  EXPECT_EQ(s2.tracks_discarded_short, 1);
}

}  // namespace
}  // namespace bifurc
