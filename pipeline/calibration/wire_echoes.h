#pragma once
/// @file
/// Wire echoes in a B-mode image (paper section "Data set": "track these wires with Gaussian
/// fitting to accurately determine their positions in ultrasound images"). A thin wire crossing
/// the image plane is a point target: its echo is the system's point-spread function, a compact
/// bright blob on the dark background of water. Candidates are local maxima of the smoothed
/// image; each is refined by a least-squares fit of a 2D Gaussian with a full covariance (an
/// oblique wire's echo is elongated and tilted) plus a planar background (a neighbouring echo's
/// tail, a floor), solved with Eigen's
/// Levenberg-Marquardt (unsupported/Eigen/LevenbergMarquardt).
///
/// Pixel convention (docs/recorded-sweep-format.md): pixel (u, v) is column u, row v; its centre
/// is at integer (u, v).

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "pipeline/core/yaml_archive.h"

namespace bifurc {

/// How wire echoes are found (scenario `calibration.estimator.detection`).
struct WireDetectionConfig {
  double min_peak_grey = 60;       ///< smoothed grey level a candidate must reach (8-bit scale)
  double min_contrast_grey = 30;   ///< fitted amplitude above the fitted background
  double min_separation_mm = 1.5;  ///< non-maximum suppression distance between candidates
  double window_half_mm = 1.2;     ///< half size of the fit window (mm, both axes)
  double smoothing_px = 1.0;       ///< Gaussian sigma of the smoothing before peak search (px)
  double max_sigma_mm = 1.5;       ///< fits wider than this (a floor, a wall) are not wires
  int max_echoes = 64;             ///< strongest candidates kept per image
  /// Region searched: x, y, width, height (px); width 0: the whole image (a PLUS device set's
  /// Segmentation ClipRectangle applies when this is not set).
  std::array<double, 4> roi_px{0, 0, 0, 0};

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("min_peak_grey", &min_peak_grey, "smoothed grey level a wire echo must reach (0-255)",
             Range::Closed(0, 255).Because("an 8-bit grey level"));
    a->Visit("min_contrast_grey", &min_contrast_grey, "fitted Gaussian amplitude above the background (grey levels)",
             Range::Closed(0, 255).Because("an 8-bit grey level"));
    a->Visit("min_separation_mm", &min_separation_mm, "minimum distance between two echoes (mm)",
             Range::LeftOpen(0, 300).Because("the 300 mm imaging depth limit"));
    a->Visit("window_half_mm", &window_half_mm, "half size of the Gaussian fit window (mm)",
             Range::LeftOpen(0, 100).Because("a window about a thin wire"));
    a->Visit("smoothing_px", &smoothing_px, "smoothing sigma before the peak search (px)",
             Range::Closed(0, 100).Because("a blur wider than a wire echo"));
    a->Visit("max_sigma_mm", &max_sigma_mm, "largest Gaussian sigma accepted as a wire (mm)",
             Range::LeftOpen(0, 100).Because("a window about a thin wire"));
    a->Visit("max_echoes", &max_echoes, "strongest candidates kept per image",
             Range::Closed(1, 10000).Because("more candidates than wires by far"));
    a->Visit("roi_px", &roi_px, "region searched: x, y, width, height (px); width 0: whole image (or a device set's clip rectangle)",
             Range::Closed(0, 16384).Because("the largest image of a recorded sweep"));
  }
};

/// A 2D Gaussian on a planar background fitted to image values: I(u, v) = b + b_u (u - u_c) +
/// b_v (v - v_c) + amplitude * exp(-d^T Sigma^-1 d / 2), d = (u - u_px, v - v_px), (u_c, v_c)
/// the window centre.
struct GaussianFit2d {
  bool ok = false;            ///< converged, centre inside the window, finite positive shape
  double u_px = 0, v_px = 0;  ///< centre (sub-pixel)
  double amplitude = 0;       ///< peak above the background (image units)
  double background = 0;      ///< the background plane at the centre
  Eigen::Matrix2d sigma_px2 = Eigen::Matrix2d::Identity();  ///< covariance Sigma (px^2)
  double rms = 0;                                           ///< fit residual rms (image units)
  int iterations = 0;
};

/// Fits a 2D Gaussian to `image` (CV_8UC1, CV_16UC1 or CV_32FC1) in the window of half size
/// (half_u, half_v) px around the rounded (u0, v0), starting from that centre. The window is
/// clipped to the image; fewer than 12 pixels give ok = false.
GaussianFit2d FitGaussian2d(const cv::Mat& image, double u0, double v0, int half_u, int half_v);

/// One wire echo found in an image.
struct WireEcho {
  double u_px = 0, v_px = 0;  ///< sub-pixel centre
  double amplitude = 0;       ///< fitted peak above background (grey levels)
  double sigma_major_px = 0;  ///< square roots of the eigenvalues of the fitted covariance
  double sigma_minor_px = 0;
  double fit_rms = 0;
};

/// Every wire echo of an image, strongest first: local maxima of the smoothed image above
/// min_peak_grey, at least min_separation_mm apart, each refined by FitGaussian2d and kept
/// when the fit is ok, its amplitude reaches min_contrast_grey, its centre stays within
/// window_half_mm of the candidate and its largest sigma is at most max_sigma_mm.
/// `spacing_mm` is (lateral, axial) pixel size.
std::vector<WireEcho> DetectWireEchoes(const cv::Mat& image,
                                       const std::array<double, 2>& spacing_mm,
                                       const WireDetectionConfig& config);

}  // namespace bifurc
