// Segmentation backends and their quality measures, on constructed frames.
#include "pipeline/segmentation.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "pipeline/check.h"

namespace bifurc {
namespace {

// A 16-bit label image with an artery (id 1) and a vein (id 4) disc.
cv::Mat Labels(int shift = 0) {
  cv::Mat l = cv::Mat::zeros(128, 128, CV_16UC1);
  cv::circle(l, cv::Point(40 + shift, 60), 12, cv::Scalar(1), cv::FILLED);
  cv::ellipse(l, cv::Point(85, 64), cv::Size(18, 10), 0, 0, 360, cv::Scalar(4), cv::FILLED);
  return l;
}

TEST(Segmentation, IouAndDiceFollowTheirDefinitions) {
  cv::Mat a = cv::Mat::zeros(10, 10, CV_8UC1), b = a.clone();
  a(cv::Rect(0, 0, 4, 5)).setTo(255);  // 20 px
  b(cv::Rect(2, 0, 4, 5)).setTo(255);  // 20 px, 10 overlapping
  const cv::Mat empty = cv::Mat::zeros(10, 10, CV_8UC1);
  const SegmentationQuality q = EvaluateSegmentation({a, empty, a}, {b, empty, empty});
  EXPECT_DOUBLE_EQ(q.iou[0], 10.0 / 30.0);
  EXPECT_DOUBLE_EQ(q.dice[0], 20.0 / 40.0);
  EXPECT_DOUBLE_EQ(q.iou[1], 1.0);  // empty in both
  EXPECT_DOUBLE_EQ(q.iou[2], 0.0);
  EXPECT_DOUBLE_EQ(q.mean_iou, (10.0 / 30.0 + 1.0) / 3.0);
}

TEST(Segmentation, OracleClassesSelectArteries) {
  const cv::Mat l = Labels();
  const cv::Mat all = ExactVesselMask(l, SegmentationClasses::kVessels, {1});
  const cv::Mat art = ExactVesselMask(l, SegmentationClasses::kArteries, {1});
  EXPECT_EQ(cv::countNonZero(all), cv::countNonZero(l));
  EXPECT_EQ(cv::countNonZero(art), cv::countNonZero(l == 1));
  SegmentationInput in;
  in.labels = {l};
  in.artery_ids = {1};
  SegmentationConfig c;
  c.classes = SegmentationClasses::kArteries;
  const SegmentationOutput out = Segment(c, in);
  EXPECT_EQ(cv::countNonZero(out.masks[0] != art), 0);
}

TEST(Segmentation, DegradedIsDeterministicAndWorsensWithStrength) {
  SegmentationInput in;
  for (int f = 0; f < 20; ++f) in.labels.push_back(Labels(f / 4));
  in.seed = 7;
  SegmentationConfig c;
  c.backend = SegmentationBackendKind::kDegraded;
  std::vector<cv::Mat> exact;
  for (const cv::Mat& l : in.labels) exact.push_back(ExactVesselMask(l, c.classes, {}));
  double last = 1.0;
  for (double s : {0.0, 0.5, 1.0, 2.0, 4.0}) {
    const double iou = EvaluateSegmentation(DegradeMasks(in, c, s), exact).mean_iou;
    if (s == 0) {
      EXPECT_DOUBLE_EQ(iou, 1.0) << "strength 0 is the exact mask";
    }
    EXPECT_LE(iou, last + 0.02) << "strength " << s;
    last = iou;
  }
  EXPECT_LT(last, 0.7);
  const auto a = DegradeMasks(in, c, 1.5), b = DegradeMasks(in, c, 1.5);
  for (size_t f = 0; f < a.size(); ++f) EXPECT_EQ(cv::countNonZero(a[f] != b[f]), 0);
  in.seed = 8;
  const auto other = DegradeMasks(in, c, 1.5);
  int differ = 0;
  for (size_t f = 0; f < a.size(); ++f) differ += cv::countNonZero(a[f] != other[f]);
  EXPECT_GT(differ, 0) << "another seed, other errors";
}

TEST(Segmentation, DegradedReachesItsTarget) {
  SegmentationInput in;
  for (int f = 0; f < 30; ++f) in.labels.push_back(Labels(f / 5));
  SegmentationConfig c;
  c.backend = SegmentationBackendKind::kDegraded;
  std::vector<cv::Mat> exact;
  for (const cv::Mat& l : in.labels) exact.push_back(ExactVesselMask(l, c.classes, {}));
  for (double target : {0.6, 0.75, 0.9}) {
    c.target_iou = target;
    const SegmentationOutput out = Segment(c, in);
    EXPECT_NEAR(EvaluateSegmentation(out.masks, exact).mean_iou, target, 0.03) << target;
  }
}

TEST(Segmentation, ClassicalFindsDarkDiscsInSpeckle) {
  // Rayleigh-like speckle (independent of the synthesizer): tissue around 150, two dark lumens.
  std::mt19937 rng(3);
  std::normal_distribution<float> n(0, 1);
  cv::Mat img(256, 256, CV_8UC1);
  const cv::Mat l = cv::Mat::zeros(256, 256, CV_16UC1);
  cv::circle(l, cv::Point(90, 120), 20, cv::Scalar(1), cv::FILLED);
  cv::ellipse(l, cv::Point(170, 130), cv::Size(30, 16), 0, 0, 360, cv::Scalar(2), cv::FILLED);
  for (int v = 0; v < 256; ++v)
    for (int u = 0; u < 256; ++u) {
      const float a = n(rng), b = n(rng);
      const float level = l.at<uint16_t>(v, u) ? 10.f : 150.f;
      img.at<uint8_t>(v, u) = cv::saturate_cast<uint8_t>(level * std::sqrt(a * a + b * b) / 1.25f);
    }
  const cv::Mat mask = ClassicalSegment(img, ClassicalConfig{}, 0.15e-3, 0.195e-3);
  const cv::Mat exact = ExactVesselMask(l, SegmentationClasses::kVessels, {});
  EXPECT_GT(EvaluateSegmentation({mask}, {exact}).mean_iou, 0.8);
}

TEST(Segmentation, BackendsSayWhatTheyNeed) {
  SegmentationInput images_only;
  images_only.bmode = {cv::Mat::zeros(8, 8, CV_8UC1)};
  SegmentationConfig c;
  EXPECT_THROW(Segment(c, images_only), InputError);
  SegmentationInput labels_only;
  labels_only.labels = {cv::Mat::zeros(8, 8, CV_16UC1)};
  c.backend = SegmentationBackendKind::kClassical;
  EXPECT_THROW(Segment(c, labels_only), InputError);
}

}  // namespace
}  // namespace bifurc
