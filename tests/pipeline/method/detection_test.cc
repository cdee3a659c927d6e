#include "pipeline/method/detection.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace bifurc {
namespace {

TEST(Detection, DropsSegmentsBelowDeltaNAndKeepsLabels) {
  cv::Mat m = cv::Mat::zeros(100, 100, CV_16U);
  cv::circle(m, {30, 50}, 15, 7, -1);   // vessel id 7
  cv::circle(m, {80, 20}, 1, 9, -1);    // speck: MEC radius 1 < delta_n = 3
  PipelineConfig cfg;
  const FrameDetections d = DetectVessels(m, cfg);
  EXPECT_EQ(d.segments_before_erosion, 2);
  EXPECT_EQ(d.dropped_as_noise, 1);
  ASSERT_EQ(d.detections.size(), 1u);
  EXPECT_EQ(d.detections[0].label, 7);
  EXPECT_NEAR(d.detections[0].u_px, 30, 0.5);
  EXPECT_NEAR(d.detections[0].v_px, 50, 0.5);
  EXPECT_LT(d.detections[0].radius_px, cfg.delta_s_px);
  EXPECT_GE(d.detections[0].radius_px, cfg.delta_n_px);
}

TEST(Detection, AcceptsEightBitMasks) {
  cv::Mat m = cv::Mat::zeros(50, 50, CV_8U);
  cv::circle(m, {25, 25}, 10, 255, -1);
  EXPECT_EQ(DetectVessels(m, PipelineConfig{}).detections.size(), 1u);
}

}  // namespace
}  // namespace bifurc
