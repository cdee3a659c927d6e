#pragma once
/// @file
/// Vessel detection in one mask (paper sections "Erosion" and "Vessel Detection"): erode, then
/// take each remaining segment's minimum-enclosing-circle centre as a vessel position and drop
/// segments whose MEC radius is below delta_n.

#include <opencv2/core.hpp>
#include <vector>

#include "pipeline/method/pipeline_config.h"

namespace bifurc {

/// One detected vessel centre in a frame.
struct Detection {
  double u_px = 0;          ///< MEC centre, lateral pixel coordinate
  double v_px = 0;          ///< MEC centre, depth pixel coordinate
  double radius_px = 0;     ///< MEC radius of the eroded segment
  int label = 0;            ///< most frequent mask value under the eroded segment (vessel id)
  int erosion_iterations = 0;
  bool converged = true;    ///< erosion reached delta_s (false: cap or fixed point)
};

/// Detections of one frame and what was filtered.
struct FrameDetections {
  std::vector<Detection> detections;
  int segments_before_erosion = 0;
  int dropped_as_noise = 0;  ///< eroded segments with MEC radius < delta_n
};

/// Detects vessels in a label mask (CV_16UC1 or CV_8UC1; non-zero = vessel; values are kept
/// only to label detections).
FrameDetections DetectVessels(const cv::Mat& mask, const PipelineConfig& config);

class ErosionTree;

/// The same over the mask's erosion tree (pipeline/method/erosion_tree.h): equal to DetectVessels on
/// the mask the tree was built from, for any delta_s_px and delta_n_px (the config's other
/// erosion keys must be the tree's: checked). For the default erosion rules it only walks the
/// tree, which is what makes a delta_s_px sweep cheap.
FrameDetections DetectVessels(const ErosionTree& tree, const PipelineConfig& config);

}  // namespace bifurc
