#include "pipeline/method/erosion.h"
#include "pipeline/method/detection.h"
#include "tests/pipeline/paint_segments.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

namespace bifurc {
namespace {

// Direct pixel computation of one step: count set pixels in the 3x3 neighbourhood, with
// pixels outside the image counting as background.
cv::Mat DirectStep(const cv::Mat& bin, int keep_from) {
  cv::Mat out = cv::Mat::zeros(bin.size(), CV_8U);
  for (int y = 0; y < bin.rows; ++y)
    for (int x = 0; x < bin.cols; ++x) {
      int n = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int yy = y + dy, xx = x + dx;
          if (yy >= 0 && yy < bin.rows && xx >= 0 && xx < bin.cols && bin.at<uint8_t>(yy, xx)) ++n;
        }
      out.at<uint8_t>(y, x) = n >= keep_from ? 255 : 0;
    }
  return out;
}

cv::Mat RandomBlobs(std::mt19937_64& rng, int w, int h) {
  cv::Mat m = cv::Mat::zeros(h, w, CV_8U);
  std::uniform_int_distribution<int> x(0, w - 1), y(0, h - 1), r(1, 12);
  for (int k = 0; k < 6; ++k) cv::circle(m, {x(rng), y(rng)}, r(rng), 255, -1);
  return m;
}

int Differences(const cv::Mat& a, const cv::Mat& b) { return cv::countNonZero(a != b); }

TEST(Erosion, StepsMatchDirectPixelComputation) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const cv::Mat m = RandomBlobs(rng, 64, 48);
    EXPECT_EQ(Differences(ErodeOnce(m, ErosionRule::kErode), DirectStep(m, 9)), 0);
    EXPECT_EQ(Differences(ErodeOnce(m, ErosionRule::kBoxThreshold), DirectStep(m, 5)), 0);
  }
}

using testing_paint::Paint;

TEST(Erosion, DistanceTransformLevelsEqualRepeatedSteps) {
  // A single disc: per-segment erosion must equal k direct steps where k is the reported count.
  cv::Mat m = cv::Mat::zeros(80, 80, CV_8U);
  cv::circle(m, {40, 40}, 20, 255, -1);
  PipelineConfig cfg;
  cfg.delta_s_px = 6;
  const auto segs = ErodeSegments(m, cfg);
  ASSERT_EQ(segs.size(), 1u);
  cv::Mat ref = m.clone();
  for (int k = 0; k < segs[0].iterations; ++k) ref = DirectStep(ref, 9);
  EXPECT_EQ(Differences(Paint(segs, m.size()), ref), 0);
  EXPECT_LT(segs[0].mec.radius_px, 6);
  EXPECT_TRUE(segs[0].converged);
  // One step fewer would still have been at or above delta_s.
  cv::Mat before = m.clone();
  for (int k = 0; k + 1 < segs[0].iterations; ++k) before = DirectStep(before, 9);
  std::vector<cv::Point> pts;
  cv::findNonZero(before, pts);
  EXPECT_GE(MinEnclosingCircle(pts).radius_px, 6);
}

TEST(Erosion, SeparatesTouchingDiscs) {
  cv::Mat m = cv::Mat::zeros(60, 100, CV_8U);
  cv::circle(m, {35, 30}, 14, 255, -1);
  cv::circle(m, {60, 30}, 14, 255, -1);  // overlapping: one segment
  PipelineConfig cfg;
  cfg.delta_s_px = 6;
  const auto segs = ErodeSegments(m, cfg);
  ASSERT_EQ(segs.size(), 2u);
  EXPECT_NEAR(std::min(segs[0].mec.u_px, segs[1].mec.u_px), 35, 1.5);
  EXPECT_NEAR(std::max(segs[0].mec.u_px, segs[1].mec.u_px), 60, 1.5);
}

TEST(Erosion, GlobalStopErasesTheSmallBranchPerSegmentKeepsIt) {
  // facts/bifurc-method.md: a radius-12 profunda vanishes while a radius-20 artery shrinks
  // below delta_s = 6 under the global rule; per-segment stopping keeps both.
  cv::Mat m = cv::Mat::zeros(100, 160, CV_8U);
  cv::circle(m, {40, 50}, 20, 255, -1);
  cv::circle(m, {120, 50}, 12, 255, -1);
  PipelineConfig cfg;
  cfg.delta_s_px = 6;
  cfg.erosion_stop = ErosionStop::kPerSegment;
  EXPECT_EQ(ErodeSegments(m, cfg).size(), 2u);
  cfg.erosion_stop = ErosionStop::kGlobal;
  const auto g = ErodeSegments(m, cfg);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_NEAR(g[0].mec.u_px, 40, 1);
}

TEST(Erosion, AThinSectionErodesAwayUnlessItsLastLevelIsKept) {
  // A 44 x 4 px band (a flattened vein, an oblique branch) beside a disc: one erosion step
  // leaves a 42 x 2 px sliver whose MEC radius (21 px) is still above delta_s = 6, and the
  // second removes it. drop loses the vessel; keep_last detects it at its centre, not
  // converged. (An ellipse does not vanish: it shrinks to a stub about its centre.)
  cv::Mat m = cv::Mat::zeros(80, 160, CV_8U);
  cv::rectangle(m, cv::Rect(28, 38, 44, 4), 255, -1);
  cv::circle(m, {130, 40}, 10, 255, -1);
  for (ErosionStop stop : {ErosionStop::kPerSegment, ErosionStop::kGlobal})
    for (bool reference : {false, true}) {
      const std::string what = std::string(EnumName(stop)) + (reference ? " reference" : " fast");
      PipelineConfig cfg;
      cfg.delta_s_px = 6;
      cfg.erosion_stop = stop;
      const auto dropped = ErodeSegments(m, cfg, nullptr, reference);
      ASSERT_EQ(dropped.size(), 1u) << what;
      EXPECT_NEAR(dropped[0].mec.u_px, 130, 1) << what;
      cfg.erosion_vanishing = ErosionVanishing::kKeepLast;
      auto kept = ErodeSegments(m, cfg, nullptr, reference);
      ASSERT_EQ(kept.size(), 2u) << what;
      std::sort(kept.begin(), kept.end(), [](auto& a, auto& b) { return a.mec.u_px < b.mec.u_px; });
      EXPECT_NEAR(kept[0].mec.u_px, 49.5, 0.6) << what;
      EXPECT_NEAR(kept[0].mec.v_px, 39.5, 0.6) << what;
      EXPECT_NEAR(kept[0].mec.radius_px, 21, 0.6) << what;
      EXPECT_FALSE(kept[0].converged) << what;
      EXPECT_EQ(kept[0].iterations, 1) << what;
      EXPECT_TRUE(kept[1].converged) << what;
      EXPECT_EQ(DetectVessels(m, cfg).detections.size(), 2u) << what;
    }
}

TEST(Erosion, BoxThresholdReachesAFixedPointAboveDeltaS) {
  // The paper's formula is a majority filter: a radius-16 disc stops changing after one pass.
  cv::Mat m = cv::Mat::zeros(60, 60, CV_8U);
  cv::circle(m, {30, 30}, 16, 255, -1);
  PipelineConfig cfg;
  cfg.erosion_rule = ErosionRule::kBoxThreshold;
  cfg.delta_s_px = 6;
  const auto segs = ErodeSegments(m, cfg);
  ASSERT_EQ(segs.size(), 1u);
  EXPECT_FALSE(segs[0].converged);
  EXPECT_LE(segs[0].iterations, 2);
  EXPECT_GT(segs[0].mec.radius_px, 15);
}

TEST(Erosion, IterationCapTerminates) {
  cv::Mat m = cv::Mat::zeros(80, 80, CV_8U);
  cv::circle(m, {40, 40}, 30, 255, -1);
  PipelineConfig cfg;
  cfg.delta_s_px = 2;
  cfg.max_erosion_iterations = 3;
  for (auto stop : {ErosionStop::kPerSegment, ErosionStop::kGlobal}) {
    cfg.erosion_stop = stop;
    const auto segs = ErodeSegments(m, cfg);
    ASSERT_EQ(segs.size(), 1u);
    EXPECT_EQ(segs[0].iterations, 3);
    EXPECT_FALSE(segs[0].converged);
  }
}

// The fast per-segment algorithm must give exactly what the level-by-level recursion gives.
TEST(Erosion, FastPerSegmentEqualsReferenceRecursion) {
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<int> x(0, 127), y(0, 95), r(1, 22), ax(2, 25);
  for (int trial = 0; trial < 60; ++trial) {
    cv::Mat m = cv::Mat::zeros(96, 128, CV_8U);
    for (int k = 0; k < 4; ++k) {
      if (k % 2) cv::circle(m, {x(rng), y(rng)}, r(rng), 255, -1);
      else cv::ellipse(m, {x(rng), y(rng)}, {ax(rng), ax(rng)}, 17.0 * k, 0, 360, 255, -1);
    }
    // Some segments with holes (rings, a punched ellipse) take the union-find path.
    if (trial % 3 == 0) cv::circle(m, {x(rng), y(rng)}, 6 + r(rng), 0, 4);
    if (trial % 4 == 1) cv::circle(m, {x(rng), y(rng)}, 3, 0, -1);
    PipelineConfig cfg;
    cfg.delta_s_px = 3 + trial % 7;
    cfg.max_erosion_iterations = trial % 5 == 0 ? 4 : 64;
    if (trial % 2) cfg.erosion_vanishing = ErosionVanishing::kKeepLast;
    int n_fast = 0, n_ref = 0;
    auto fast = ErodeSegments(m, cfg, &n_fast, false);
    auto ref = ErodeSegments(m, cfg, &n_ref, true);
    EXPECT_EQ(n_fast, n_ref);
    ASSERT_EQ(fast.size(), ref.size()) << "trial " << trial;
    auto key = [](const ErodedSegment& s) { return std::make_pair(s.mec.u_px, s.mec.v_px); };
    std::sort(fast.begin(), fast.end(), [&](auto& a, auto& b) { return key(a) < key(b); });
    std::sort(ref.begin(), ref.end(), [&](auto& a, auto& b) { return key(a) < key(b); });
    EXPECT_EQ(Differences(Paint(fast, m.size()), Paint(ref, m.size())), 0) << "trial " << trial;
    for (size_t i = 0; i < fast.size(); ++i) {
      EXPECT_EQ(fast[i].iterations, ref[i].iterations) << "trial " << trial;
      EXPECT_EQ(fast[i].converged, ref[i].converged);
      EXPECT_NEAR(fast[i].mec.radius_px, ref[i].mec.radius_px, 1e-6);
    }
  }
}

// Segments with holes break the Euler shortcut (C = E + H): the fast path must notice and still
// agree with the recursion, e.g. on an annulus that erodes into a ring and a punched ellipse.
TEST(Erosion, FastPathHandlesSegmentsWithHoles) {
  cv::Mat m = cv::Mat::zeros(120, 160, CV_8U);
  cv::circle(m, {50, 60}, 30, 255, -1);
  cv::circle(m, {50, 60}, 12, 0, -1);  // annulus
  cv::ellipse(m, {125, 60}, {25, 14}, 0, 0, 360, 255, -1);
  cv::circle(m, {118, 60}, 3, 0, -1);  // punched ellipse
  // A dumbbell whose left bell has a hole: when the neck erodes away there are two pieces and
  // one hole, so the Euler number still reads 1.
  cv::circle(m, {30, 20}, 14, 255, -1);
  cv::circle(m, {30, 20}, 3, 0, -1);
  cv::circle(m, {75, 20}, 14, 255, -1);
  cv::rectangle(m, cv::Point(40, 18), cv::Point(65, 22), 255, -1);
  for (double delta_s : {4.0, 8.0, 20.0}) {
    PipelineConfig cfg;
    cfg.delta_s_px = delta_s;
    auto fast = ErodeSegments(m, cfg, nullptr, false);
    auto ref = ErodeSegments(m, cfg, nullptr, true);
    ASSERT_EQ(fast.size(), ref.size()) << delta_s;
    EXPECT_EQ(Differences(Paint(fast, m.size()), Paint(ref, m.size())), 0) << delta_s;
  }
}

TEST(Erosion, ImageBorderCountsAsBackground) {
  cv::Mat m = cv::Mat::zeros(20, 20, CV_8U);
  m(cv::Rect(0, 0, 10, 10)).setTo(255);  // a square in the corner
  const cv::Mat e = ErodeOnce(m, ErosionRule::kErode);
  EXPECT_EQ(e.at<uint8_t>(0, 0), 0);
  EXPECT_EQ(e.at<uint8_t>(1, 1), 255);
  EXPECT_EQ(cv::countNonZero(e), 8 * 8);
}

}  // namespace
}  // namespace bifurc
