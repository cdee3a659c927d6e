#pragma once
/// @file
/// Segmentation backends: one interface from a scan's frames (B-mode images and, for a
/// simulated scan, exact labels) to the binary vessel masks BIFURC runs on, and the IoU/Dice
/// of masks against the exact ones. Backends (segmentation_config.h): `oracle`, `degraded`,
/// `classical`, `learned` (an ONNX network: learned_model.h). Model and measured
/// quality: docs/segmentation.md.

#include <cstdint>
#include <opencv2/core.hpp>
#include <functional>
#include <vector>

#include "pipeline/segmentation/segmentation_config.h"

namespace bifurc {

/// What a backend sees of a scan. `bmode` is needed by image-based backends (classical, learned),
/// `labels` by the label-based ones (oracle, degraded) and by IoU; either may be empty when
/// the backend does not need it.
struct SegmentationInput {
  std::vector<cv::Mat> bmode;   ///< CV_8UC1 per frame, on the segmentation grid
  std::vector<cv::Mat> labels;  ///< CV_16UC1 per frame: vessel ids, 0 background
  std::vector<int> artery_ids;  ///< label ids that are arteries (classes: arteries)
  double pixel_x_m = 0.15e-3;   ///< lateral spacing of the grid
  double pixel_y_m = 0.195e-3;  ///< axial spacing of the grid
  /// Mean distance between consecutive image planes (degraded: converts split_lag_mm to frames).
  double frame_spacing_m = 0.05 / 30;
  uint64_t seed = 1;            ///< randomness of the degraded backend
};

/// A backend's output.
struct SegmentationOutput {
  std::vector<cv::Mat> masks;  ///< CV_8UC1 per frame, 255 vessel, 0 background
  double degraded_strength = 0;  ///< degraded: the strength the calibration chose
};

/// Per-frame and mean quality of masks against the exact binary masks.
struct SegmentationQuality {
  std::vector<double> iou, dice;  ///< per frame; a frame empty in both counts as 1
  double mean_iou = 1, mean_dice = 1;
};

/// The exact binary vessel mask (CV_8UC1 0/255) of a label image for `classes`.
cv::Mat ExactVesselMask(const cv::Mat& labels, SegmentationClasses classes,
                        const std::vector<int>& artery_ids);

/// IoU and Dice of `masks` against `exact` (same sizes, non-zero = vessel).
SegmentationQuality EvaluateSegmentation(const std::vector<cv::Mat>& masks,
                                         const std::vector<cv::Mat>& exact);

/// Runs the configured backend on a scan (its entry in the backend table, backends.h). Throws
/// InputError when the input lacks what the backend needs (labels for oracle/degraded, images
/// for classical/learned) and, for learned, when the model does not load or has the wrong
/// input or output shape.
/// `on_frame(done, total)`, if given, is called after each frame of the per-frame backends
/// (classical, learned): progress lines (tools/runner/progress.h).
SegmentationOutput Segment(const SegmentationConfig& config, const SegmentationInput& input,
                           const std::function<void(size_t, size_t)>& on_frame = {});

/// The degraded backend at a fixed strength (no calibration): for tests and studies. Needs
/// `input.labels`; uses `input.bmode` (when given) to place spurious blobs in dark regions.
std::vector<cv::Mat> DegradeMasks(const SegmentationInput& input, const SegmentationConfig& config,
                                  double strength);

/// The degraded backend: the strength is found by bisection so that the scan's mean IoU is
/// within 0.002 of config.target_iou where the model can reach it (else the closest).
SegmentationOutput SegmentDegraded(const SegmentationInput& input, const SegmentationConfig& config);

/// The classical backend on one frame.
cv::Mat ClassicalSegment(const cv::Mat& bmode, const ClassicalConfig& config, double pixel_x_m,
                         double pixel_y_m);

}  // namespace bifurc
