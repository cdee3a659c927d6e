#pragma once
/// @file
/// Minimum enclosing circle (MEC) of pixel centres (paper section "Vessel Detection").

#include <opencv2/core.hpp>
#include <vector>

namespace bifurc {

/// A circle in pixel coordinates (u right, v down), radius in pixels.
struct Circle {
  double u_px = 0;
  double v_px = 0;
  double radius_px = 0;
};

/// Smallest circle containing every point (pixel centres). Empty input is a bug (checked).
/// Uses OpenCV's minEnclosingCircle and removes its small outward padding.
Circle MinEnclosingCircle(const std::vector<cv::Point>& points);

/// MEC of the non-zero pixels of a CV_8U image whose top-left pixel sits at `offset`.
/// Only the outer boundary is used: the MEC of a set equals the MEC of its boundary.
Circle MinEnclosingCircleOfMask(const cv::Mat& binary, cv::Point offset = {0, 0});

}  // namespace bifurc
