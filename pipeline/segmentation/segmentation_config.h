#pragma once
/// @file
/// Scenario section `segmentation`: which backend turns each frame into the binary vessel mask
/// BIFURC runs on (paper: a U-Net; here an oracle, a calibrated degradation of the exact mask,
/// a classical image-processing chain, and a learned network run through OpenCV DNN), and the
/// parameters of each. Data only; the backends are in segmentation.h. Model and sources: docs/segmentation.md.

#include <string>

#include "pipeline/core/yaml_archive.h"

namespace bifurc {

/// The segmentation backend. Each value has its entry (YAML name, what it reads, its function)
/// in the backend table, pipeline/segmentation/backends.h, which also gives the YAML names.
enum class SegmentationBackendKind {
  kOracle,     ///< the exact labels as a binary mask
  kDegraded,   ///< the exact mask with the paper's kinds of error, calibrated to target_iou
  kClassical,  ///< from the B-mode image alone: speckle reduction, dark regions, morphology, filters
  kLearned,    ///< from the B-mode image alone: an ONNX network (a U-Net) run by OpenCV DNN
};
/// The YAML names, from the backend table (backends.cc).
template <>
struct EnumNames<SegmentationBackendKind> {
  static const std::vector<std::pair<SegmentationBackendKind, const char*>>& Get();
};

/// Which vessels count as foreground (for the oracle and degraded masks and for IoU).
enum class SegmentationClasses {
  kVessels,   ///< every vessel, one class (the paper's RESUS)
  kArteries,  ///< arteries only
};
BIFURC_ENUM_NAMES(SegmentationClasses, {SegmentationClasses::kVessels, "vessels"},
                  {SegmentationClasses::kArteries, "arteries"});

/// Which errors the IoU calibration scales (segmentation.degraded.scaling).
enum class DegradedScaling {
  kAll,       ///< every error grows with the strength s (the errors' mix is fixed, their sizes are not)
  kBoundary,  ///< only the boundary noise and bias: events happen at their configured rates
};
BIFURC_ENUM_NAMES(DegradedScaling, {DegradedScaling::kAll, "all"}, {DegradedScaling::kBoundary, "boundary"});

/// Named starting values of the degradation model (segmentation.degraded.profile). Reading the
/// `degraded` section starts from the named profile, then its other keys apply (as phantom.preset).
enum class DegradedProfile {
  kIouOnly,       ///< every error scaled together to reach the target IoU, default mix
  kPaperPigs,     ///< fitted to the paper's Table I on paper-like pigs (docs/results.md)
  kPaperPhantom,  ///< fitted to the paper's phantom row on phantom anatomies (docs/results.md)
};
BIFURC_ENUM_NAMES(DegradedProfile, {DegradedProfile::kIouOnly, "iou_only"},
                  {DegradedProfile::kPaperPigs, "paper_pigs"}, {DegradedProfile::kPaperPhantom, "paper_phantom"});

struct DegradedConfig;
/// The full degradation model of a profile (every field set).
DegradedConfig DegradedProfileConfig(DegradedProfile profile);

/// The degradation model. A strength s >= 0 scales the errors (all of them, or only the
/// boundary's: `scaling`); s is found by bisection so that the scan's mean IoU against the exact
/// mask equals target_iou. The fields give each error's size at s = 1, or its rate when it is
/// not scaled (docs/segmentation.md).
struct DegradedConfig {
  DegradedProfile profile = DegradedProfile::kIouOnly;  ///< the values below start from this profile
  DegradedScaling scaling = DegradedScaling::kAll;
  double boundary_noise_px = 2.0;       ///< amplitude of the smooth boundary displacement
  double boundary_noise_scale_px = 6;   ///< spatial correlation length of that displacement
  double bias_px = -1.0;                ///< uniform erosion (< 0: under-segmentation) or dilation
  double temporal_correlation = 0.8;    ///< AR(1) coefficient of the noise and events frame to frame
  double merge_gap_px = 6;              ///< adjacent vessels closer than this are bridged ...
  double merge_probability = 0.3;       ///< ... in this fraction of frames (runs of frames)
  double spurious_rate = 0.3;           ///< spurious blobs in dark regions per frame
  double spurious_radius_px = 7;        ///< their mean radius
  int spurious_lifetime_frames = 8;     ///< frames a spurious blob persists
  double miss_vessel_probability = 0.05;  ///< a vessel is missing in this fraction of frames
  double miss_frame_probability = 0.02;   ///< a whole frame is empty in this fraction
  double max_strength = 6;              ///< bisection bracket [0, max_strength]
  /// Where a lumen splits in two (a bifurcation, or two vessels that separate), the two stay one
  /// blob without a waist (their convex hull) for this distance along the sweep: a segmentation
  /// that resolves the septum late. Drawn per split from a gamma distribution; never scaled.
  double split_lag_mm = 0;
  double split_lag_sd_mm = 0;           ///< its spread (0: every split lags split_lag_mm)

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("profile", &profile,
             "iou_only | paper_pigs | paper_phantom: starting values of every other degraded key "
             "(paper_*: fitted to the paper's Table I, docs/results.md)");
    // Reading the section starts from the named profile (as phantom.preset does).
    if constexpr (std::is_same_v<Archive, YamlReader>) *this = DegradedProfileConfig(profile);
    a->Visit("scaling", &scaling,
             "all (every error grows with the strength the IoU calibration finds) | boundary (only "
             "boundary noise and bias do; merges, blobs and misses keep their rates)");
    a->Visit("boundary_noise_px", &boundary_noise_px, "smooth boundary displacement amplitude at strength 1 (px)",
             Range::Closed(0, 4096).Because("at most the 4096 px image side"));
    a->Visit("boundary_noise_scale_px", &boundary_noise_scale_px, "spatial correlation length of the boundary displacement (px)",
             Range::LeftOpen(0, 4096).Because("at most the 4096 px image side"));
    a->Visit("bias_px", &bias_px, "uniform dilation (> 0) or erosion (< 0) at strength 1 (px)",
             Range::Closed(-4096, 4096).Because("at most the 4096 px image side"));
    a->Visit("temporal_correlation", &temporal_correlation, "frame-to-frame AR(1) correlation of noise and events",
             Range::Closed(0, 0.999).Because("an AR(1) coefficient below 1 stays stationary"));
    a->Visit("merge_gap_px", &merge_gap_px, "vessels closer than this are bridged when merging (px)",
             Range::Closed(0, 4096).Because("at most the 4096 px image side"));
    a->Visit("merge_probability", &merge_probability, "fraction of frames with adjacent vessels merged at strength 1",
             Range::Closed(0, 1).Because("a probability"));
    a->Visit("spurious_rate", &spurious_rate, "spurious blobs born per frame in dark regions at strength 1",
             Range::Closed(0, 100).Because("100 blobs a frame hides every vessel"));
    a->Visit("spurious_radius_px", &spurious_radius_px, "mean radius of a spurious blob (px)",
             Range::LeftOpen(0, 4096).Because("at most the 4096 px image side"));
    a->Visit("spurious_lifetime_frames", &spurious_lifetime_frames, "frames a spurious blob persists",
             Range::Closed(1, 1000).Because("longer than a sweep is a vessel"));
    a->Visit("miss_vessel_probability", &miss_vessel_probability, "fraction of frames in which a vessel is missed, at strength 1",
             Range::Closed(0, 1).Because("a probability"));
    a->Visit("miss_frame_probability", &miss_frame_probability, "fraction of empty frames at strength 1",
             Range::Closed(0, 1).Because("a probability"));
    a->Visit("max_strength", &max_strength, "upper end of the strength search",
             Range::LeftOpen(0, 100).Because("strength multiplies the rates; 100 saturates every probability"));
    a->Visit("split_lag_mm", &split_lag_mm, "mean distance along the sweep a splitting lumen stays one blob after it splits (mm)",
             Range::Closed(0, 100).Because("a lumen stays one blob at most a few cm past its split"));
    a->Visit("split_lag_sd_mm", &split_lag_sd_mm, "spread of that distance (mm; gamma distribution)",
             Range::Closed(0, 100).Because("a lumen stays one blob at most a few cm past its split"));
  }
};

/// The classical chain (OpenCV): median + Gaussian speckle reduction, dark-region threshold
/// relative to the local tissue brightness, morphology, then per-region filters.
struct ClassicalConfig {
  int median_px = 5;                 ///< median filter aperture (odd)
  double smooth_sigma_px = 2.0;      ///< Gaussian smoothing after the median
  double background_sigma_px = 25;   ///< scale of the local tissue brightness estimate
  double dark_ratio = 0.45;          ///< a pixel is dark below this fraction of the local brightness
  double min_tissue_level = 12;      ///< ... and where the local brightness is above this (8-bit)
  int open_px = 3;                   ///< opening (removes speckle holes' bridges)
  int close_px = 5;                  ///< closing (fills speckle inside lumens)
  double min_area_mm2 = 3;           ///< region area bounds
  double max_area_mm2 = 250;
  double min_depth_mm = 3;           ///< region centroid depth bounds
  double max_depth_mm = 45;
  double max_aspect_ratio = 3.5;     ///< fitted ellipse major / minor
  double min_solidity = 0.75;        ///< area / convex hull area
  double min_contrast = 0.35;        ///< 1 - region mean / surrounding ring mean
  bool reject_bottom = true;         ///< drop regions touching the image's bottom (shadows)
  double grow_px = 3;                ///< kept regions are dilated by this: the threshold lies inside the PSF-blurred edge

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("median_px", &median_px, "median filter aperture (odd, px)",
             Range::Closed(1, 31).Because("OpenCV's 8-bit median takes apertures up to 255; beyond 31 it blurs out a vessel"));
    a->Visit("smooth_sigma_px", &smooth_sigma_px, "Gaussian smoothing after the median (px)",
             Range::Closed(0, 100).Because("a blur wider than a vessel"));
    a->Visit("background_sigma_px", &background_sigma_px, "scale of the local tissue brightness estimate (px)",
             Range::LeftOpen(0, 4096).Because("at most the 4096 px image side"));
    a->Visit("dark_ratio", &dark_ratio, "dark below this fraction of the local brightness",
             Range::Open(0, 1).Because("a fraction of the local brightness"));
    a->Visit("min_tissue_level", &min_tissue_level, "local brightness below this (8-bit) is not tissue (shadow, gel)",
             Range::Closed(0, 255).Because("an 8-bit grey level"));
    a->Visit("open_px", &open_px, "opening kernel size (px, 0 = none)",
             Range::Closed(0, 31).Because("a kernel wider than a vessel"));
    a->Visit("close_px", &close_px, "closing kernel size (px, 0 = none)",
             Range::Closed(0, 31).Because("a kernel wider than a vessel"));
    a->Visit("min_area_mm2", &min_area_mm2, "smallest kept region (mm^2)",
             Range::Closed(0, 90000).Because("the 300 x 300 mm largest image"));
    a->Visit("max_area_mm2", &max_area_mm2, "largest kept region (mm^2)",
             Range::LeftOpen(0, 90000).Because("the 300 x 300 mm largest image"));
    a->Visit("min_depth_mm", &min_depth_mm, "shallowest kept region centroid (mm)",
             Range::Closed(0, 300).Because("the 300 mm imaging depth limit"));
    a->Visit("max_depth_mm", &max_depth_mm, "deepest kept region centroid (mm)",
             Range::LeftOpen(0, 300).Because("the 300 mm imaging depth limit"));
    a->Visit("max_aspect_ratio", &max_aspect_ratio, "largest fitted-ellipse axis ratio",
             Range::Closed(1, 100).Because("an axis ratio; 100 is a line"));
    a->Visit("min_solidity", &min_solidity, "smallest area / convex hull area",
             Range::Closed(0, 1).Because("a fraction"));
    a->Visit("min_contrast", &min_contrast, "smallest 1 - mean(region) / mean(surrounding ring)",
             Range::Closed(0, 1).Because("a fraction"));
    a->Visit("reject_bottom", &reject_bottom, "drop regions touching the image bottom (shadows)");
    a->Visit("grow_px", &grow_px, "dilate kept regions by this radius (px)",
             Range::Closed(0, 20).Because("growth wider than a vessel"));
  }
};

/// Scenario section `segmentation`.
struct SegmentationConfig {
  SegmentationBackendKind backend = SegmentationBackendKind::kOracle;
  SegmentationClasses classes = SegmentationClasses::kVessels;
  double target_iou = 0.66;  ///< degraded: the scan's mean IoU to reach (paper: 0.66 on pigs)
  DegradedConfig degraded;
  ClassicalConfig classical;
  /// learned: the ONNX model; empty = the shipped model (pipeline/segmentation/models/, docs/segmentation.md).
  /// A relative path is taken from the current directory.
  std::string model;
  double threshold = 0.5;  ///< learned: a pixel is vessel where the network's probability exceeds this

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("backend", &backend, "the backend (pipeline/segmentation/backends.h, docs/segmentation.md)");
    a->Visit("classes", &classes, "vessels (one class, as the paper) | arteries");
    a->Visit("target_iou", &target_iou, "degraded: mean IoU of the scan to reach",
             Range::LeftOpen(0, 1).Because("an IoU"));
    a->Visit("degraded", &degraded, "the degradation model (docs/segmentation.md)");
    a->Visit("classical", &classical, "the classical B-mode chain (docs/segmentation.md)");
    a->Visit("model", &model, "learned: ONNX model file (empty: the shipped model)");
    a->Visit("threshold", &threshold, "learned: probability above which a pixel is vessel",
             Range::Open(0, 1).Because("a probability strictly inside: 0 or 1 keeps all or nothing"));
  }
  void Validate() const;
};

}  // namespace bifurc
