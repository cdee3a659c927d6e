#pragma once
/// @file
/// Erosion of segmentation masks (paper section "Erosion"): iteratively shrinks segments until
/// their minimum enclosing circle (MEC) radius is below delta_s, which separates adjacent
/// vessels that the segmentation merged into one blob.
///
/// Two step rules (PipelineConfig::erosion_rule):
///  - erode: true 3x3 erosion — a pixel survives iff its whole 3x3 neighbourhood is set
///    (pixels outside the image count as background). k steps equal thresholding the
///    chessboard distance transform at k, which is how they are computed.
///  - box_threshold: the paper's formula — 3x3 box sum / 9 > 0.5 with zero padding, i.e. a
///    majority filter (>= 5 of 9). It smooths but barely shrinks, so it can reach a fixed point
///    above delta_s; such segments are reported as not converged.
/// Two stopping rules (erosion_stop): per_segment (each piece stops on its own; pieces it
/// splits into continue separately) and global (the whole frame is eroded until every segment
/// is below delta_s). Both stop at max_erosion_iterations.

#include <opencv2/core.hpp>
#include <vector>

#include "pipeline/method/circle.h"
#include "pipeline/method/pipeline_config.h"

namespace bifurc {

/// One segment after erosion.
struct ErodedSegment {
  cv::Mat pixels;        ///< CV_8U, 255 on the segment, covering `roi` of the frame
  cv::Rect roi;          ///< where `pixels` sits in the frame
  Circle mec;            ///< MEC of the eroded segment (frame pixel coordinates)
  int iterations = 0;    ///< erosion steps applied to it
  bool converged = true; ///< false if stopped by the cap or a box_threshold fixed point
};

/// One erosion step of a whole CV_8U binary image (0 / non-zero) with the given rule.
cv::Mat ErodeOnce(const cv::Mat& binary, ErosionRule rule);

/// Erodes every 8-connected segment of `mask` (CV_8U or CV_16U, non-zero = vessel) following the
/// config's rule, stop and cap; returns the final segments (segments that vanish are gone).
/// If `segments_before` is given, it receives the number of segments before erosion.
/// The default rule (erode, per_segment) runs a fast exact algorithm (distance levels, binary
/// search on the monotone MEC radius, union-find split levels); `reference = true` forces the
/// plain level-by-level recursion, which tests compare it with. For many delta_s values over
/// one mask, build its ErosionTree once and query that (pipeline/method/erosion_tree.h).
std::vector<ErodedSegment> ErodeSegments(const cv::Mat& mask, const PipelineConfig& config,
                                         int* segments_before = nullptr, bool reference = false);

}  // namespace bifurc
