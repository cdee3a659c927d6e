#pragma once
/// @file
/// What erosion hands to detection: one segment of a frame's mask after erosion, the value that
/// both ErodeSegments on a mask (erosion.h) and on an erosion tree (erosion_tree.h) return.

#include <opencv2/core.hpp>

#include "pipeline/method/circle.h"

namespace bifurc {

/// One segment after erosion.
struct ErodedSegment {
  cv::Mat pixels;        ///< CV_8U, 255 on the segment, covering `roi` of the frame
  cv::Rect roi;          ///< where `pixels` sits in the frame
  Circle mec;            ///< MEC of the eroded segment (frame pixel coordinates)
  int iterations = 0;    ///< erosion steps applied to it
  bool converged = true; ///< false if stopped by the cap or a box_threshold fixed point
};

}  // namespace bifurc
