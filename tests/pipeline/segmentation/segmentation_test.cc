// Segmentation backends and their quality measures, on constructed frames.
#include "pipeline/segmentation/segmentation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "pipeline/core/check.h"
#include "tests/test_size.h"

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

// Rates of the degraded backend's events measured on its masks, against the configured ones:
// `frames` static 64 x 64 frames with two discs, no boundary error, events uncorrelated in time.
struct MeasuredRates {
  double empty_frames = 0;     // fraction of frames with nothing in the mask
  double missed_vessels = 0;   // of the (vessel, frame) pairs
  double blobs_per_frame = 0;  // components touching no vessel, per non-empty frame
};
MeasuredRates MeasureEvents(const DegradedConfig& degraded, int frames) {
  SegmentationInput in;
  cv::Mat l = cv::Mat::zeros(64, 64, CV_16UC1);
  cv::circle(l, cv::Point(18, 34), 8, cv::Scalar(1), cv::FILLED);
  cv::circle(l, cv::Point(46, 34), 8, cv::Scalar(2), cv::FILLED);
  in.labels.assign(frames, l);
  in.seed = 7;
  SegmentationConfig c;
  c.backend = SegmentationBackendKind::kDegraded;
  c.degraded = degraded;
  const std::vector<cv::Mat> out = DegradeMasks(in, c, 1.0);
  MeasuredRates r;
  int nonempty = 0, present = 0, missed = 0, blobs = 0;
  for (const cv::Mat& m : out) {
    for (int id : {1, 2}) {
      ++present;
      cv::Mat both;
      cv::bitwise_and(m, l == id, both);
      if (cv::countNonZero(both) == 0) ++missed;
    }
    if (cv::countNonZero(m) == 0) {
      r.empty_frames += 1;
      continue;
    }
    ++nonempty;
    cv::Mat comp;
    const int n = cv::connectedComponents(m, comp, 8, CV_32S);
    for (int k = 1; k < n; ++k) {
      cv::Mat on_vessel;
      cv::bitwise_and(comp == k, l > 0, on_vessel);
      if (cv::countNonZero(on_vessel) == 0) ++blobs;
    }
  }
  r.empty_frames /= frames;
  r.missed_vessels = present ? double(missed) / present : 0;
  r.blobs_per_frame = nonempty ? double(blobs) / nonempty : 0;
  return r;
}

TEST(Segmentation, DegradedEventRatesOnTheMasksAreTheConfiguredOnes) {
  // Each event alone (two missed vessels with no blob would also empty a frame).
  DegradedConfig base;
  base.scaling = DegradedScaling::kBoundary;  // events at their rates whatever the strength
  base.boundary_noise_px = 0;
  base.bias_px = 0;
  base.merge_probability = 0;
  base.temporal_correlation = 0;
  base.spurious_rate = 0;
  base.spurious_radius_px = 3;
  base.spurious_lifetime_frames = 1;
  base.miss_vessel_probability = 0;
  base.miss_frame_probability = 0;
  // 4000 frames; 2000 under the sanitizers (tests/test_size.h), with the bounds widened by
  // sqrt(2) so that they stay 4 standard errors.
  const int n = testing_size::Size(4000, 2000);
  const double widen = std::sqrt(4000.0 / n);
  DegradedConfig d = base;
  d.miss_frame_probability = 0.05;
  const double empty = MeasureEvents(d, n).empty_frames;
  d = base;
  d.miss_vessel_probability = 0.1;
  const double missed = MeasureEvents(d, n).missed_vessels;
  d = base;
  d.spurious_rate = 0.2;
  const double blobs = MeasureEvents(d, n).blobs_per_frame;
  RecordProperty("empty_frames", std::to_string(empty));
  RecordProperty("missed_vessels", std::to_string(missed));
  RecordProperty("blobs_per_frame", std::to_string(blobs));
  // Binomial and Poisson standard errors over 4000 frames: 3.4e-3, 3.4e-3 and 7e-3; 4 of each.
  EXPECT_NEAR(empty, 0.05, 0.014 * widen);
  EXPECT_NEAR(missed, 0.1, 0.014 * widen);
  EXPECT_NEAR(blobs, 0.2, 0.028 * widen);
  // A blob lives its lifetime: with 4 frames, 4 times as many are present per frame.
  d.spurious_lifetime_frames = 4;
  d.spurious_rate = 0.1;
  EXPECT_NEAR(MeasureEvents(d, n).blobs_per_frame, 0.4, 0.06 * widen);
}

TEST(Segmentation, PaperProfilesEventRatesOnTheMasksAreTheirConfiguredRates) {
  // The shipped profiles as they are (boundary noise included), measured on many frames: their
  // rates are per frame and do not depend on the strength the IoU calibration picks.
  // The bounds below are in standard errors of n frames (the profiles empty no frame on purpose).
  const int n = testing_size::Size(20000, 4000);
  for (DegradedProfile p : {DegradedProfile::kPaperPigs, DegradedProfile::kPaperPhantom}) {
    DegradedConfig d = DegradedProfileConfig(p);
    ASSERT_EQ(d.scaling, DegradedScaling::kBoundary);
    // Small blobs, so that none touches a vessel of the 64 x 64 frames and each is counted (the
    // radius does not change how many are born).
    d.spurious_radius_px = 3;
    const MeasuredRates r = MeasureEvents(d, n);
    // Missed vessels come in runs (AR(1) with the profile's correlation): allow 3x the binomial
    // standard error, times 4.
    const double se_miss = 3 * std::sqrt(d.miss_vessel_probability * (1 - d.miss_vessel_probability) / (2.0 * n));
    EXPECT_NEAR(r.missed_vessels, d.miss_vessel_probability, 4 * se_miss + 1e-4) << EnumName(p);
    // Births are independent per frame (Poisson); each blob is present for its lifetime.
    const double births_se = std::sqrt(d.spurious_rate * n) / n;
    EXPECT_NEAR(r.blobs_per_frame, d.spurious_rate * d.spurious_lifetime_frames,
                4 * births_se * d.spurious_lifetime_frames)
        << EnumName(p);
    EXPECT_NEAR(r.empty_frames, d.miss_frame_probability, 0.002) << EnumName(p);
    RecordProperty(std::string(EnumName(p)) + "_blobs_per_frame", std::to_string(r.blobs_per_frame));
    RecordProperty(std::string(EnumName(p)) + "_missed_vessels", std::to_string(r.missed_vessels));
  }
}

TEST(Segmentation, DegradedBoundaryScalingLeavesEventRatesAlone) {
  // The same events at strength 3: boundary scaling keeps them, scaling all triples them.
  SegmentationInput in;
  cv::Mat l = cv::Mat::zeros(64, 64, CV_16UC1);
  cv::circle(l, cv::Point(32, 34), 10, cv::Scalar(1), cv::FILLED);
  in.labels.assign(2000, l);
  SegmentationConfig c;
  c.backend = SegmentationBackendKind::kDegraded;
  c.degraded.boundary_noise_px = 0;
  c.degraded.bias_px = 0;
  c.degraded.merge_probability = 0;
  c.degraded.spurious_rate = 0;
  c.degraded.miss_vessel_probability = 0;
  c.degraded.temporal_correlation = 0;
  c.degraded.miss_frame_probability = 0.05;
  auto empty_fraction = [&](double strength) {
    int empty = 0;
    for (const cv::Mat& m : DegradeMasks(in, c, strength)) empty += cv::countNonZero(m) == 0;
    return empty / 2000.0;
  };
  c.degraded.scaling = DegradedScaling::kBoundary;
  EXPECT_NEAR(empty_fraction(3), 0.05, 0.02);
  c.degraded.scaling = DegradedScaling::kAll;
  EXPECT_NEAR(empty_fraction(3), 0.15, 0.03);
}

TEST(Segmentation, SplitLagKeepsSplittingLumensOneBlob) {
  // A lumen splits into two at frame 10 (two discs moving apart); frames are 1 mm apart. With
  // a fixed 5 mm lag the two stay one component (their hull) for 5 frames, then part.
  SegmentationInput in;
  for (int f = 0; f < 30; ++f) {
    cv::Mat l = cv::Mat::zeros(64, 96, CV_16UC1);
    const int half = f < 10 ? 0 : 2 + 2 * (f - 10);  // centres apart, in pixels
    cv::circle(l, cv::Point(48 - half, 32), 8, cv::Scalar(1), cv::FILLED);
    cv::circle(l, cv::Point(48 + half, 32), 8, cv::Scalar(f < 10 ? 1 : 2), cv::FILLED);
    in.labels.push_back(l);
  }
  in.frame_spacing_m = 1e-3;
  SegmentationConfig c;
  c.backend = SegmentationBackendKind::kDegraded;
  c.degraded.scaling = DegradedScaling::kBoundary;
  c.degraded.boundary_noise_px = c.degraded.bias_px = c.degraded.merge_probability = 0;
  c.degraded.spurious_rate = c.degraded.miss_vessel_probability = c.degraded.miss_frame_probability = 0;
  c.degraded.split_lag_mm = 5;
  const std::vector<cv::Mat> out = DegradeMasks(in, c, 0.0);
  auto components = [](const cv::Mat& m) {
    cv::Mat comp;
    return cv::connectedComponents(m, comp, 8, CV_32S) - 1;
  };
  // The exact masks split where the discs part (centre distance > 16 px from frame 14 on).
  int first_split_exact = -1, first_split_degraded = -1;
  for (int f = 0; f < 30; ++f) {
    cv::Mat exact = in.labels[f] > 0;
    if (first_split_exact < 0 && components(exact) == 2) first_split_exact = f;
    if (first_split_degraded < 0 && components(out[f]) == 2) first_split_degraded = f;
  }
  ASSERT_GT(first_split_exact, 0);
  EXPECT_EQ(first_split_degraded, first_split_exact + 5);
  // While merged the blob is convex: its area equals its hull's.
  cv::Mat comp_pts;
  std::vector<cv::Point> pts, hull;
  cv::findNonZero(out[first_split_exact + 2], pts);
  cv::convexHull(pts, hull);
  EXPECT_NEAR(cv::contourArea(hull), double(pts.size()), 0.1 * pts.size());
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
