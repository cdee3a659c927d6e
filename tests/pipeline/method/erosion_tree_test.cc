// The erosion tree must answer every delta_s exactly as erosion does on the mask: the same
// segments in the same order with the same bits (fast path), the same result as the
// level-by-level recursion (reference path), and the same detections; other rules fall back.
#include "pipeline/method/erosion_tree.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "pipeline/method/detection.h"
#include "tests/pipeline/paint_segments.h"

namespace bifurc {
namespace {

// Random labelled masks (CV_16U): discs and ellipses with vessel ids 1..3 painted over each
// other (segments of several labels, ties included), some with holes (the union-find path),
// thin necks that split at low levels, and shapes touching the image border.
cv::Mat RandomMask(std::mt19937_64& rng, int trial) {
  const int w = 128, h = 96;
  cv::Mat m = cv::Mat::zeros(h, w, CV_16U);
  std::uniform_int_distribution<int> x(-5, w + 4), y(-5, h + 4), r(1, 24), ax(2, 28), id(1, 3);
  const int shapes = 2 + trial % 5;
  for (int k = 0; k < shapes; ++k) {
    if (k % 2) cv::circle(m, {x(rng), y(rng)}, r(rng), id(rng), -1);
    else cv::ellipse(m, {x(rng), y(rng)}, {ax(rng), ax(rng)}, 23.0 * k, 0, 360, id(rng), -1);
  }
  if (trial % 3 == 0) cv::circle(m, {x(rng), y(rng)}, 6 + r(rng), 0, 3);  // ring cuts
  if (trial % 4 == 1) cv::circle(m, {x(rng), y(rng)}, 3, 0, -1);          // a hole
  if (trial % 5 == 2) cv::line(m, {x(rng), y(rng)}, {x(rng), y(rng)}, id(rng), 2);  // necks
  return m;
}

std::vector<double> DeltaS() {
  std::vector<double> v;
  for (double d = 0.5; d < 30; d += 0.53) v.push_back(d);
  for (double d : {1.0, 2.0, 3.0, 5.0, 6.0, 8.0, 12.0, 23.0, 1e9}) v.push_back(d);
  return v;
}

void ExpectSameSegments(const std::vector<ErodedSegment>& a, const std::vector<ErodedSegment>& b,
                        const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].roi, b[i].roi) << what << " segment " << i;
    ASSERT_EQ(a[i].pixels.size(), b[i].pixels.size()) << what << " segment " << i;
    EXPECT_EQ(cv::countNonZero(a[i].pixels != b[i].pixels), 0) << what << " segment " << i;
    // Bit-identical circles: the tree's MECs are computed from the same points.
    EXPECT_EQ(a[i].mec.u_px, b[i].mec.u_px) << what << " segment " << i;
    EXPECT_EQ(a[i].mec.v_px, b[i].mec.v_px) << what << " segment " << i;
    EXPECT_EQ(a[i].mec.radius_px, b[i].mec.radius_px) << what << " segment " << i;
    EXPECT_EQ(a[i].iterations, b[i].iterations) << what << " segment " << i;
    EXPECT_EQ(a[i].converged, b[i].converged) << what << " segment " << i;
  }
}

using testing_paint::Paint;

void ExpectSameDetections(const FrameDetections& a, const FrameDetections& b, const std::string& what) {
  EXPECT_EQ(a.segments_before_erosion, b.segments_before_erosion) << what;
  EXPECT_EQ(a.dropped_as_noise, b.dropped_as_noise) << what;
  ASSERT_EQ(a.detections.size(), b.detections.size()) << what;
  for (size_t i = 0; i < a.detections.size(); ++i) {
    const Detection &p = a.detections[i], &q = b.detections[i];
    EXPECT_EQ(p.u_px, q.u_px) << what << " detection " << i;
    EXPECT_EQ(p.v_px, q.v_px) << what << " detection " << i;
    EXPECT_EQ(p.radius_px, q.radius_px) << what << " detection " << i;
    EXPECT_EQ(p.label, q.label) << what << " detection " << i;
    EXPECT_EQ(p.erosion_iterations, q.erosion_iterations) << what << " detection " << i;
    EXPECT_EQ(p.converged, q.converged) << what << " detection " << i;
  }
}

TEST(ErosionTree, EqualsFastErosionForEveryDeltaS) {
  std::mt19937_64 rng(21);
  int nontrivial = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const cv::Mat m = RandomMask(rng, trial);
    for (int cap : {0, 1, 3, 64}) {
      PipelineConfig cfg;
      cfg.max_erosion_iterations = cap;
      const ErosionTree tree = ErosionTree::Build(m, cfg);
      ASSERT_TRUE(tree.exact());
      nontrivial += tree.nodes().size() > static_cast<size_t>(tree.segments_before());
      for (double ds : DeltaS()) {
        cfg.delta_s_px = ds;
        const std::string what = "trial " + std::to_string(trial) + " cap " + std::to_string(cap) +
                                 " delta_s " + std::to_string(ds);
        int n_tree = -1, n_mask = -2;
        const auto from_tree = ErodeSegments(tree, cfg, &n_tree);
        const auto from_mask = ErodeSegments(m, cfg, &n_mask);
        EXPECT_EQ(n_tree, n_mask) << what;
        ExpectSameSegments(from_tree, from_mask, what);
      }
    }
  }
  EXPECT_GT(nontrivial, 20);  // the masks do split (caps 0 and 1 rarely reach a split)
}

// Against the independent level-by-level recursion (ErodeSegments' reference path).
TEST(ErosionTree, EqualsReferenceRecursion) {
  std::mt19937_64 rng(33);
  for (int trial = 0; trial < 25; ++trial) {
    const cv::Mat m = RandomMask(rng, trial);
    PipelineConfig cfg;
    cfg.max_erosion_iterations = trial % 4 == 0 ? 4 : 64;
    const ErosionTree tree = ErosionTree::Build(m, cfg);
    for (double ds : {1.5, 3.0, 4.2, 6.0, 7.7, 11.0, 17.3, 26.0})
    for (ErosionVanishing vanishing : {ErosionVanishing::kDrop, ErosionVanishing::kKeepLast}) {
      cfg.delta_s_px = ds;
      cfg.erosion_vanishing = vanishing;  // the tree serves both (the walk applies it)
      const std::string what = "trial " + std::to_string(trial) + " delta_s " + std::to_string(ds) + " " +
                               EnumName(vanishing);
      auto from_tree = ErodeSegments(tree, cfg);
      auto ref = ErodeSegments(m, cfg, nullptr, true);
      ASSERT_EQ(from_tree.size(), ref.size()) << what;
      auto key = [](const ErodedSegment& s) { return std::make_pair(s.mec.u_px, s.mec.v_px); };
      std::sort(from_tree.begin(), from_tree.end(), [&](auto& a, auto& b) { return key(a) < key(b); });
      std::sort(ref.begin(), ref.end(), [&](auto& a, auto& b) { return key(a) < key(b); });
      EXPECT_EQ(cv::countNonZero(Paint(from_tree, m.size()) != Paint(ref, m.size())), 0) << what;
      for (size_t i = 0; i < ref.size(); ++i) {
        EXPECT_EQ(from_tree[i].iterations, ref[i].iterations) << what;
        EXPECT_EQ(from_tree[i].converged, ref[i].converged) << what;
        EXPECT_NEAR(from_tree[i].mec.radius_px, ref[i].mec.radius_px, 1e-6) << what;
      }
    }
  }
}

TEST(ErosionTree, DetectionsEqualDetectionOnTheMask) {
  std::mt19937_64 rng(45);
  for (int trial = 0; trial < 30; ++trial) {
    cv::Mat m = RandomMask(rng, trial);
    if (trial % 2) m.convertTo(m, CV_8U, 80);  // 8-bit masks too (values 80, 160, 240)
    PipelineConfig cfg;
    if (trial % 3 == 1) cfg.erosion_vanishing = ErosionVanishing::kKeepLast;
    const ErosionTree tree = ErosionTree::Build(m, cfg);
    for (double ds : DeltaS())
      for (double dn : {0.5, 1.0, 2.0, 3.0, 5.5}) {
        cfg.delta_s_px = ds;
        cfg.delta_n_px = dn;
        ExpectSameDetections(DetectVessels(tree, cfg), DetectVessels(m, cfg),
                             "trial " + std::to_string(trial) + " delta_s " + std::to_string(ds) +
                                 " delta_n " + std::to_string(dn));
      }
  }
}

// Labels: a segment made of two vessel ids takes the most frequent one under the eroded
// piece, the smaller id on a tie, at whichever level it stops.
TEST(ErosionTree, LabelsFollowTheErodedPiece) {
  cv::Mat m = cv::Mat::zeros(60, 120, CV_16U);
  cv::rectangle(m, cv::Rect(10, 10, 40, 40), 5, -1);
  cv::rectangle(m, cv::Rect(50, 10, 40, 40), 2, -1);  // a 80x40 block, half 5, half 2
  cv::rectangle(m, cv::Rect(10, 10, 6, 40), 9, -1);   // a strip of 9 on its left edge
  PipelineConfig cfg;
  const ErosionTree tree = ErosionTree::Build(m, cfg);
  for (double ds = 1; ds < 45; ds += 0.5) {
    cfg.delta_s_px = ds;
    cfg.delta_n_px = 0.1;
    ExpectSameDetections(DetectVessels(tree, cfg), DetectVessels(m, cfg), std::to_string(ds));
  }
}

TEST(ErosionTree, OtherRulesFallBackToErosionOfTheMask) {
  std::mt19937_64 rng(57);
  for (int trial = 0; trial < 12; ++trial) {
    const cv::Mat m = RandomMask(rng, trial);
    for (ErosionRule rule : {ErosionRule::kErode, ErosionRule::kBoxThreshold})
      for (ErosionStop stop : {ErosionStop::kPerSegment, ErosionStop::kGlobal}) {
        if (rule == ErosionRule::kErode && stop == ErosionStop::kPerSegment) continue;
        PipelineConfig cfg;
        cfg.erosion_rule = rule;
        cfg.erosion_stop = stop;
        cfg.max_erosion_iterations = trial % 3 == 0 ? 3 : 64;
        if (trial % 2) cfg.erosion_vanishing = ErosionVanishing::kKeepLast;
        const ErosionTree tree = ErosionTree::Build(m, cfg);
        EXPECT_FALSE(tree.exact());
        for (double ds : {2.0, 6.0, 9.5, 23.0}) {
          cfg.delta_s_px = ds;
          const std::string what = std::string(EnumName(rule)) + " " + EnumName(stop) + " trial " +
                                   std::to_string(trial) + " delta_s " + std::to_string(ds);
          int n_tree = -1, n_mask = -2;
          ExpectSameSegments(ErodeSegments(tree, cfg, &n_tree), ErodeSegments(m, cfg, &n_mask), what);
          EXPECT_EQ(n_tree, n_mask) << what;
          EXPECT_EQ(tree.segments_before(), n_mask) << what;
          ExpectSameDetections(DetectVessels(tree, cfg), DetectVessels(m, cfg), what);
        }
      }
  }
}

TEST(ErosionTree, QueriesCheckTheErosionKeys) {
  cv::Mat m = cv::Mat::zeros(40, 40, CV_8U);
  cv::circle(m, {20, 20}, 12, 255, -1);
  PipelineConfig cfg;
  const ErosionTree tree = ErosionTree::Build(m, cfg);
  EXPECT_TRUE(tree.BuiltFor(cfg));
  PipelineConfig other = cfg;
  other.max_erosion_iterations = 5;
  EXPECT_FALSE(tree.BuiltFor(other));
  EXPECT_THROW(ErodeSegments(tree, other), std::logic_error);
  other = cfg;
  other.erosion_stop = ErosionStop::kGlobal;
  EXPECT_THROW(DetectVessels(tree, other), std::logic_error);
  // delta_s_px and delta_n_px are the query's own.
  other = cfg;
  other.delta_s_px = 2;
  other.delta_n_px = 1;
  EXPECT_TRUE(tree.BuiltFor(other));
}

TEST(ErosionTree, EmptyMaskHasNoSegments) {
  const cv::Mat m = cv::Mat::zeros(30, 30, CV_16U);
  const ErosionTree tree = ErosionTree::Build(m, PipelineConfig{});
  EXPECT_EQ(tree.segments_before(), 0);
  const FrameDetections d = DetectVessels(tree, PipelineConfig{});
  EXPECT_EQ(d.segments_before_erosion, 0);
  EXPECT_TRUE(d.detections.empty());
}

}  // namespace
}  // namespace bifurc
