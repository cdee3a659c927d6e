#pragma once
/// @file
/// The N-wire closed-form calibration (the N-fiducial phantom of Comeau et al. 2000 and
/// Pagoulatos et al. 2001, as PLUS's vtkPlusProbeCalibrationAlgo solves it), the start of
/// `bifurc calibrate` when the sweep has no prior calibration (docs/calibration.md).
///
/// An N-wire is two parallel side wires a, b and a middle wire between them in their plane. An
/// image plane cuts the three at points A, D, B on one line; D divides AB in the ratio
/// alpha = |AD| / |AB| (ratios along a line survive any affine image geometry, so the ratio needs
/// no spacing), and by the intercept theorem the middle wire's 3D crossing is
/// M_a + alpha (M_b - M_a), M_a and M_b the points where the middle wire's line meets the side
/// wires' lines. With the tracked probe pose each such point is known in the probe frame; the
/// affine image-to-probe map (two columns of mm per pixel and an origin, 9 numbers) is then the
/// linear least-squares fit of the points against their pixels (one probe coordinate at a time,
/// each dropping its 3-sigma outliers, as PLUS does), and its spacing x skew x rigid
/// decomposition (image_plane.h) starts the project's refinement (wire_calibration.h).
///
/// Finding the N-wires in an image without a prior: triples of echoes on a line (the middle one
/// within `collinear_tolerance_mm` of the outer ones' line, between them, the outer ones at least
/// the narrowest pattern's width apart), one per pattern, the lines parallel within
/// `max_line_angle_deg` (the patterns' planes are parallel) and sharing no echo; the set with the
/// smallest collinearity error. The lines are ordered by depth, the patterns by their planes'
/// offset; which pattern a line is (shallow pattern first or last) and which end of a line is
/// side a are not known without a prior, so every such labelling is fitted and the one with the
/// smallest rms kept (2 x 2^patterns small least-squares problems; a wrong labelling moves the
/// middle points by millimetres).

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "pipeline/calibration/image_plane.h"
#include "pipeline/calibration/wire_echoes.h"
#include "pipeline/calibration/wires_file.h"
#include "pipeline/core/yaml_archive.h"

namespace bifurc {

/// An N-wire in W.
struct NWire {
  int side_a = 0, diagonal = 0, side_b = 0;  ///< indices into the wires
  Eigen::Vector3d meet_a_W = Eigen::Vector3d::Zero();  ///< where the middle wire's line meets side a's (m)
  Eigen::Vector3d meet_b_W = Eigen::Vector3d::Zero();  ///< ... side b's (m)
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ(); ///< unit normal of the pattern's plane
  double width_m = 0;                                  ///< distance between the side wires' lines
  /// The middle wire's crossing for the image ratio alpha = |AD| / |AB|.
  Eigen::Vector3d MiddlePoint(double alpha) const { return meet_a_W + alpha * (meet_b_W - meet_a_W); }
};

/// The N-wires of a wires file in W (`wires` = WiresInBase(file)). `where` names the file.
/// @throws InputError naming the pattern: side wires not parallel within 1 deg, a middle wire
///   more than 0.5 mm out of their plane or within 1 deg of parallel to them, side wires closer
///   than 1 mm, patterns whose planes are not parallel within 1 deg.
std::vector<NWire> NWiresOf(const WiresFile& file, const std::vector<Wire>& wires, const std::string& where);

/// How the N-wires are found and the closed form solved (scenario
/// `calibration.estimator.n_wire_start`).
struct NWireStartConfig {
  double collinear_tolerance_mm = 0.6;  ///< PLUS's CollinearPointsMaxDistanceFromLineMm
  double max_line_angle_deg = 10;       ///< PLUS's MaxAngleDifferenceDegrees
  double outlier_factor = 3;            ///< per coordinate, residuals this many std from their mean are dropped (PLUS's rule)
  int min_frames = 8;                   ///< fewer frames with every N-wire found is an error
  int max_candidates = 24;              ///< strongest echoes of an image searched for lines

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("collinear_tolerance_mm", &collinear_tolerance_mm, "middle echo's largest distance from its N-wire's line (mm)",
             Range::LeftOpen(0, 20).Because("a wire echo is within a millimetre of its line"));
    a->Visit("max_line_angle_deg", &max_line_angle_deg, "largest angle between the N-wires' lines in one image (deg)",
             Range::LeftOpen(0, 90).Because("lines of parallel planes"));
    a->Visit("outlier_factor", &outlier_factor,
             "per probe-frame coordinate, drop middle points whose residual is this many std from the mean (PLUS: 3)",
             Range::LeftOpen(1, 100).Because("a multiple of the std above 1"));
    a->Visit("min_frames", &min_frames, "fewer images with every N-wire found is an error",
             Range::Closed(3, 100000).Because("3 images of 3 N-wires fix the 9 unknowns"));
    a->Visit("max_candidates", &max_candidates, "strongest echoes of an image searched for N-wire lines",
             Range::Closed(3, 64).Because("the triples grow with the cube"));
  }
};

/// The three echoes of one N-wire in an image, ordered along the line (by u, then v).
struct NWireLine {
  std::array<Eigen::Vector2d, 3> uv_px;
  double collinearity_mm = 0;  ///< the middle echo's distance from the outer echoes' line
  /// alpha = |middle - first| / |last - first|.
  double Ratio() const { return (uv_px[1] - uv_px[0]).norm() / (uv_px[2] - uv_px[0]).norm(); }
  double MeanV() const { return (uv_px[0].y() + uv_px[1].y() + uv_px[2].y()) / 3; }
};

/// The lines of every pattern in one image, ordered by depth (mean v); empty when not all were
/// found. `spacing_mm` is the (approximate) pixel spacing, for the tolerances in mm.
std::vector<NWireLine> FindNWireLines(const std::vector<WireEcho>& echoes, const std::vector<NWire>& n_wires,
                                      const std::array<double, 2>& spacing_mm, const NWireStartConfig& config);

/// The closed-form result.
struct NWireStart {
  ImagePlane plane;                                  ///< decomposition of the affine fit
  Eigen::Matrix4d image_to_probe_mm = Eigen::Matrix4d::Identity();  ///< the affine fit, PLUS's form
  double rms_mm = 0;                                 ///< of the kept middle points
  int frames = 0;                                    ///< images with every N-wire found
  int points = 0, outliers = 0;                      ///< middle points kept / dropped
  bool shallow_pattern_last = false;                 ///< which depth order fitted
  double next_best_rms_mm = 0;                     ///< the best rejected labelling's rms
};

/// The closed form from every image's echoes: lines, middle points in the probe frame from the
/// poses X_WP[k] (at the images' pose times), least squares with iterative outlier removal, and
/// the better of the two depth orders. `where` names the sweep in errors.
/// @throws InputError when fewer than config.min_frames images show every N-wire, or the fit is
///   degenerate (the images do not span two directions).
NWireStart SolveNWireStart(const std::vector<Eigen::Isometry3d>& X_WP, const std::vector<std::vector<WireEcho>>& echoes,
                           const std::vector<NWire>& n_wires, const std::array<double, 2>& spacing_mm,
                           const NWireStartConfig& config, const std::string& where);

}  // namespace bifurc
