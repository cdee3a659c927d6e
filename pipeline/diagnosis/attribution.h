#pragma once
/// @file
/// What each output of the method's first stages truly is, from the exact labels of a frame
/// (docs/diagnosis.md, "Attribution"): every connected region of the segmentation mask, every
/// piece erosion stops at (detected, dropped as noise below delta_n, or, with
/// erosion_vanishing drop, eroded away) gets the true vessels under its pixels, the majority
/// first with its share (label 0, "none", counts as a label: a spurious region is mostly none).
/// Per vessel of the frame: its true pixels, how many the mask covers, the mask region holding
/// most of them and that region's IoU with the vessel, and the exact component (the
/// 8-connected component of the exact vessel mask) holding most of them, so that a merge of two
/// vessels by the segmentation is told from two lumens the exact mask already joins.
///
/// Values in, values out: the labels (CV_16UC1 vessel ids), the mask (CV_8UC1, non-zero =
/// vessel), the frame's erosion tree when it has one, and its detections. Nothing here reads
/// a simulator: a recorded sweep with exact label masks is attributed the same way.

#include <opencv2/core.hpp>
#include <vector>

#include "pipeline/method/circle.h"
#include "pipeline/method/detection.h"
#include "pipeline/method/erosion_tree.h"
#include "pipeline/method/pipeline_config.h"

namespace bifurc {

/// One true vessel's part of a set of pixels.
struct VesselShare {
  int vessel = 0;   ///< label id; 0: none (no vessel)
  int pixels = 0;
  double share = 0; ///< of the set's pixels
};

/// The true vessels under a set of pixels, most pixels first (at most three kept).
struct Attribution {
  int pixels = 0;
  std::vector<VesselShare> vessels;
  int vessel() const { return vessels.empty() ? 0 : vessels.front().vessel; }  ///< majority (0: none)
  double share() const { return vessels.empty() ? 0.0 : vessels.front().share; }
  /// The share of `vessel` (0 when it is not among the three kept).
  double ShareOf(int vessel) const;
};

/// One 8-connected region of the segmentation mask.
struct RegionAttribution {
  Attribution of;
  cv::Rect box;  ///< bounding box (frame pixels)
};

/// What became of an erosion piece.
enum class PieceFate {
  kDetected,    ///< a detection (MEC radius >= delta_n)
  kBelowNoise,  ///< dropped as noise (MEC radius < delta_n)
  kVanished,    ///< eroded away before its MEC radius fell below delta_s (erosion_vanishing drop)
};

/// One piece erosion stopped at (or, kVanished, the last level of one it lost).
struct PieceAttribution {
  PieceFate fate = PieceFate::kDetected;
  Attribution of;
  Circle mec;
  int iterations = 0;
  bool converged = true;
  int region = -1;     ///< the mask region it lies in
  int detection = -1;  ///< index in the frame's detections (kDetected)
};

/// One true vessel in a frame.
struct VesselInFrame {
  int vessel = 0;
  int true_pixels = 0;    ///< pixels with its label
  int covered = 0;        ///< of which inside the mask
  int region = -1;        ///< the mask region holding most of its covered pixels (-1: none)
  double region_iou = 0;  ///< IoU of that region with the vessel's true pixels
  int exact_component = -1;  ///< the exact vessel mask's component holding most of its pixels
  double Coverage() const { return true_pixels > 0 ? double(covered) / true_pixels : 0.0; }
};

/// Everything attributed in one frame.
struct FrameAttribution {
  std::vector<RegionAttribution> regions;
  std::vector<PieceAttribution> pieces;  ///< in erosion order; vanished pieces after the others
  std::vector<int> detection_piece;      ///< per detection: its piece
  std::vector<VesselInFrame> vessels;    ///< every vessel with true or covered pixels, by label id
  cv::Rect box;                          ///< of every non-zero pixel of the labels or the mask
  /// The vessel's entry, or null when it is not in the frame.
  const VesselInFrame* Vessel(int vessel) const;
  /// Attribution of detection `i`.
  const Attribution& OfDetection(int i) const { return pieces[detection_piece[i]].of; }
};

/// Attributes one frame. `tree` may be null (the mask is eroded again); with it, the pieces
/// are its stops for the config (the detections' own), and with erosion_vanishing drop and an
/// exact tree the pieces it loses are added as kVanished. `pieces` false leaves erosion out
/// (bifurcations from an outside method: no erosion ran). The detections must be the config's
/// detections of this mask (checked by count).
FrameAttribution AttributeFrame(const cv::Mat& labels, const cv::Mat& mask, const ErosionTree* tree,
                                const FrameDetections& detections, const PipelineConfig& config, bool pieces = true);

/// The box of every non-zero pixel of `labels` (CV_16UC1) or `mask` (CV_8UC1); empty when none.
cv::Rect NonZeroBox(const cv::Mat& labels, const cv::Mat& mask);

/// The 8-connected regions of `mask` inside `box` (CV_32S labels over the box, 1-based; region
/// i of FrameAttribution::regions is label i + 1) and their count; `stats` as
/// cv::connectedComponentsWithStats gives them (box coordinates), may be null.
int MaskRegions(const cv::Mat& mask, const cv::Rect& box, cv::Mat* regions, cv::Mat* stats);

/// The true vessels under a piece's pixels (CV_8U, non-zero on the piece, covering `roi` of the frame).
Attribution AttributePixels(const cv::Mat& labels, const cv::Mat& pixels, const cv::Rect& roi);

}  // namespace bifurc
