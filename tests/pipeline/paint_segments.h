#pragma once
/// @file
/// Shared by the erosion tests: the union of eroded segments, painted into a frame.

#include <opencv2/core.hpp>
#include <vector>

#include "pipeline/method/erosion.h"

namespace bifurc::testing_paint {

inline cv::Mat Paint(const std::vector<ErodedSegment>& segs, cv::Size size) {
  cv::Mat out = cv::Mat::zeros(size, CV_8U);
  for (const auto& s : segs)
    for (int y = 0; y < s.roi.height; ++y)
      for (int x = 0; x < s.roi.width; ++x) {
        const int fx = s.roi.x + x, fy = s.roi.y + y;
        if (s.pixels.at<uint8_t>(y, x) && fx >= 0 && fy >= 0 && fx < size.width && fy < size.height)
          out.at<uint8_t>(fy, fx) = 255;
      }
  return out;
}

}  // namespace bifurc::testing_paint
