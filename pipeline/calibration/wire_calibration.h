#pragma once
/// @file
/// Probe-to-image calibration X_PI and pose/image time offset from a recorded sweep over a wire
/// phantom (paper section "Data set": "computing a transformation matrix to align the
/// ultrasound coordinates with those of the robot and optimizing this matrix to reduce the
/// error between the projected and actual wire positions", together with "the time delay
/// between the robot's movements and the ultrasound measurements"). Model and measured accuracy:
/// docs/calibration.md.
///
/// Model. A wire echo at pixel (u, v) of the image taken at time t_k is the point
///   p_W = X_WP(t_k + offset) * X_PI * p_I(u, v),   p_I = u s_x e_x(k) + v s_y e_y(k)
/// (image_plane.h: the spacings s_x, s_y and the skew k; k = 0 is the orthogonal image
/// (u * lateral, v * axial, 0)),
/// with X_WP(t) a smooth interpolation of the recorded probe poses (pose_spline.h). It lies on
/// its wire. The unknowns are X_PI = X_PI_prior * X_err(t, r) (t a translation in the prior's
/// image frame, r a rotation vector there; the same parametrisation as the simulator's
/// scan.faults.calibration_*) and offset = offset_prior + o. The residual of an observation is
/// the 2-vector of its distance to the wire's line, in the plane normal to the wire (the "3D"
/// cost of PLUS's probe calibration; its "2D" alternative measures in the image plane, which
/// needs the wire-plane intersection per frame; with the wires given in W the 3D distance is
/// direct). The 7 parameters (mm, deg, ms) are solved by Eigen's Levenberg-Marquardt
/// (unsupported/Eigen/LevenbergMarquardt) with a central-difference Jacobian
/// (unsupported/Eigen/NumericalDiff).
///
/// Association. Echoes are not labelled: each round predicts where every wire crosses each
/// image plane under the current estimate, assigns echoes to wires per frame by minimum total
/// distance (pipeline/method/hungarian.h) within a gate, solves, and repeats with the next, tighter
/// gate. The first round first finds the common in-plane shift of all echoes against their
/// predictions (the dominant effect of a calibration error) by a vote over all frames.
///
/// Uncertainty. The covariance is s^2 (J^T J)^-1 at the solution, s^2 the residual variance
/// (at least min_noise_mm squared), of the data alone. A parameter whose standard deviation exceeds
/// its max_std_* limit is reported unobservable from this sweep and held at its prior (the pose
/// time offset first: a constant-speed straight sweep cannot tell a delay from an elevation
/// shift), and the rest is solved again; its correlations say what it is confounded with.
/// A held pixel spacing is checked the same way: the fit is repeated with it free, and the
/// report says how far the data would move it and which parameters it drags along (a tilt
/// about the beam follows the lateral spacing: holding a wrong spacing tilts the estimate).

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "pipeline/calibration/image_plane.h"
#include "pipeline/calibration/n_wire.h"
#include "pipeline/calibration/wire_echoes.h"
#include "pipeline/calibration/wires_file.h"
#include "pipeline/core/recorded_sweep.h"
#include "pipeline/core/yaml_archive.h"

namespace bifurc {

/// Whether a group of parameters is estimated.
enum class SolveChoice {
  kAuto,   ///< pixel spacing and skew: solved when the sweep does not state its spacing
  kSolve,  ///< estimated
  kHold,   ///< held at the sweep's value
};
BIFURC_ENUM_NAMES(SolveChoice, {SolveChoice::kAuto, "auto"}, {SolveChoice::kSolve, "solve"}, {SolveChoice::kHold, "hold"});

/// Where the solve starts.
enum class CalibrationStart {
  kAuto,   ///< the prior when the sweep has a calibration, else the N-wire closed form
  kPrior,  ///< the sweep's X_PI, offset and spacing
  kNWire,  ///< the N-wire closed form (n_wire.h), ignoring the sweep's X_PI
};
BIFURC_ENUM_NAMES(CalibrationStart, {CalibrationStart::kAuto, "auto"}, {CalibrationStart::kPrior, "prior"},
                  {CalibrationStart::kNWire, "n_wire"});

/// The solver and its observability limits (scenario `calibration.estimator.solver`).
struct WireCalibrationSolverConfig {
  std::vector<double> association_gates_mm{3, 1.5, 1};  ///< one association + solve round each
  double shift_search_mm = 15;  ///< first round: largest common echo shift searched
  double outlier_factor = 4;    ///< drop residuals above this times the rms (then re-solve)
  double min_noise_mm = 0.02;   ///< floor of the residual rms used for the covariance
  /// Noise of the recorded probe poses where they lift the echoes (mm, std per axis; a tracker's
  /// position and rotation noise at the image): the residuals are weighted by how much of it the
  /// interpolated pose keeps (PoseSpline::NoiseGain), so that it does not pull the time offset
  /// towards half-frame shifts. 0: none.
  double pose_noise_mm = 0;
  double max_std_translation_mm = 0.25;  ///< above: unobservable, held at the prior
  double max_std_rotation_deg = 0.25;
  double max_std_offset_ms = 2;
  /// Weak priors at the prior calibration: they only keep directions the data cannot see
  /// bounded while solving (observability is judged without them).
  double prior_std_translation_mm = 50;
  double prior_std_rotation_deg = 30;
  double prior_std_offset_ms = 500;
  bool estimate_time_offset = true;  ///< false: hold pose_time_offset_s at the sweep's value
  SolveChoice pixel_spacing = SolveChoice::kAuto;  ///< the lateral and axial spacing
  SolveChoice skew = SolveChoice::kAuto;           ///< the angle between the image axes
  CalibrationStart start = CalibrationStart::kAuto;
  double max_std_spacing_percent = 0.2;  ///< above: spacing unobservable, held
  double max_std_skew_deg = 0.25;        ///< above: skew unobservable, held
  double prior_std_spacing_percent = 20; ///< weak prior around the start's spacing
  double prior_std_skew_deg = 10;        ///< weak prior around zero skew
  int max_function_evaluations = 2000;
  int min_observations = 30;  ///< fewer after association is an error

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("association_gates_mm", &association_gates_mm, "echo-to-wire gates of the association rounds, one solve per round (mm)",
             Range::LeftOpen(0, 1000).Because("no wider than a tank"));
    a->Visit("shift_search_mm", &shift_search_mm, "largest common echo shift the first round searches (mm)",
             Range::LeftOpen(0, 1000).Because("no wider than a tank"));
    a->Visit("outlier_factor", &outlier_factor, "drop residuals above this times the rms",
             Range::LeftOpen(1, 100).Because("a multiple of the rms above 1"));
    a->Visit("min_noise_mm", &min_noise_mm, "floor of the residual rms in the covariance (mm)",
             Range::LeftOpen(0, 100).Because("residuals of mm"));
    a->Visit("pose_noise_mm", &pose_noise_mm,
             "noise of the recorded probe poses at the image (mm, std per axis): weights the residuals by how much of it "
             "the interpolated pose keeps; 0: none",
             Range::Closed(0, 10).Because("trackers and robots report poses within millimetres"));
    a->Visit("max_std_translation_mm", &max_std_translation_mm, "larger std: translation component unobservable, held at the prior (mm)",
             Range::LeftOpen(0, 1000).Because("no wider than a tank"));
    a->Visit("max_std_rotation_deg", &max_std_rotation_deg, "larger std: rotation component unobservable, held at the prior (deg)",
             Range::LeftOpen(0, 360).Because("one turn"));
    a->Visit("max_std_offset_ms", &max_std_offset_ms, "larger std: time offset unobservable, held at the prior (ms)",
             Range::LeftOpen(0, 100000).Because("100 s: longer than a calibration recording"));
    a->Visit("prior_std_translation_mm", &prior_std_translation_mm, "weak prior around the sweep's X_PI, translation (mm)",
             Range::LeftOpen(0, 10000).Because("a weak prior: wider than the robot's scene"));
    a->Visit("prior_std_rotation_deg", &prior_std_rotation_deg, "weak prior around the sweep's X_PI, rotation (deg)",
             Range::LeftOpen(0, 360).Because("one turn"));
    a->Visit("prior_std_offset_ms", &prior_std_offset_ms, "weak prior around the sweep's pose_time_offset_s (ms)",
             Range::LeftOpen(0, 100000).Because("100 s: longer than a calibration recording"));
    a->Visit("estimate_time_offset", &estimate_time_offset,
             "estimate pose_time_offset_s (false: keep the sweep's value)");
    a->Visit("pixel_spacing", &pixel_spacing,
             "auto | solve | hold: estimate the lateral and axial pixel spacing (auto: when the sweep does not state it)");
    a->Visit("skew", &skew, "auto | solve | hold: estimate the skew of the image axes (auto: as pixel_spacing)");
    a->Visit("start", &start,
             "auto | prior | n_wire: start from the sweep's calibration or the N-wire closed form (auto: the prior if any)");
    a->Visit("max_std_spacing_percent", &max_std_spacing_percent, "larger std: a pixel spacing unobservable, held (%)",
             Range::LeftOpen(0, 100).Because("a percentage"));
    a->Visit("max_std_skew_deg", &max_std_skew_deg, "larger std: the skew unobservable, held (deg)",
             Range::LeftOpen(0, 90).Because("axes between orthogonal and parallel"));
    a->Visit("prior_std_spacing_percent", &prior_std_spacing_percent, "weak prior around the start's pixel spacing (%)",
             Range::LeftOpen(0, 1000).Because("a weak prior: wider than any spacing error"));
    a->Visit("prior_std_skew_deg", &prior_std_skew_deg, "weak prior around zero skew (deg)",
             Range::LeftOpen(0, 90).Because("axes between orthogonal and parallel"));
    a->Visit("max_function_evaluations", &max_function_evaluations, "Levenberg-Marquardt evaluation budget per solve",
             Range::Closed(10, 1000000).Because("Levenberg-Marquardt converges in tens; a million is minutes"));
    a->Visit("min_observations", &min_observations, "fewer associated wire echoes is an error",
             Range::Closed(8, 1000000).Because("8 fix the 7 unknowns with one to spare; a million exceeds any recording"));
  }
  void Validate() const;
};

/// Everything the estimator is configured by (scenario `calibration.estimator`).
struct WireCalibrationConfig {
  WireDetectionConfig detection;
  WireCalibrationSolverConfig solver;
  NWireStartConfig n_wire_start;
  /// Pixel spacing (lateral, axial, mm) for a sweep that states none (a PLUS file with PLUS's
  /// ElementSpacing 1 and no calibration); 0 0: a device set's nominal spacing.
  std::array<double, 2> nominal_pixel_spacing_mm{0, 0};

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("detection", &detection, "wire echo detection and Gaussian fitting");
    a->Visit("solver", &solver, "association, least squares and observability");
    a->Visit("n_wire_start", &n_wire_start, "the N-wire closed form that starts a calibration without a prior");
    a->Visit("nominal_pixel_spacing_mm", &nominal_pixel_spacing_mm,
             "pixel spacing [lateral, axial] for a sweep that states none (0 0: the device set's nominal spacing)",
             Range::Closed(0, 100).Because("no ultrasound pixel is larger than 100 mm"));
  }
};

/// Names, units and order of the 10 parameters: translation x, y, z (mm), rotation vector x, y, z
/// (deg), both in the prior image frame, the time offset change (ms), the lateral and axial
/// pixel spacing change (% of the prior's) and the skew change (deg).
inline constexpr int kNumCalibrationParams = 10;
inline constexpr int kOffsetParam = 6, kSpacingXParam = 7, kSpacingYParam = 8, kSkewParam = 9;
using CalibrationVector = Eigen::Matrix<double, kNumCalibrationParams, 1>;
using CalibrationMatrix = Eigen::Matrix<double, kNumCalibrationParams, kNumCalibrationParams>;
const std::array<const char*, kNumCalibrationParams>& CalibrationParamNames();
const std::array<const char*, kNumCalibrationParams>& CalibrationParamUnits();

/// X_PI_prior * X_err(delta[0..2] mm, delta[3..5] deg rotation vector).
Eigen::Isometry3d ApplyCalibrationDelta(const Eigen::Isometry3d& X_PI_prior, const CalibrationVector& delta);

/// The image plane of `delta` from a prior plane: X_PI as ApplyCalibrationDelta, spacing
/// s (1 + delta / 100), skew + delta.
ImagePlane ApplyCalibrationDelta(const ImagePlane& prior, const CalibrationVector& delta);

/// The 6 calibration parameters of X_err = X_PI_a^-1 X_PI_b (mm, deg), and 0 for the others.
CalibrationVector CalibrationDelta(const Eigen::Isometry3d& X_PI_a, const Eigen::Isometry3d& X_PI_b);

/// The 9 image-plane parameters of b relative to a (pose, spacing %, skew), 0 for the offset.
CalibrationVector CalibrationDelta(const ImagePlane& a, const ImagePlane& b);

/// One associated echo.
struct WireObservation {
  int frame_index = 0;  ///< index into the sweep's frames
  int wire = 0;         ///< index into the wires
  double u_px = 0, v_px = 0;
  double residual_mm = 0;  ///< distance to the wire at the final estimate
  bool used = true;        ///< false: rejected as an outlier in the last round
};

/// One estimated parameter.
struct CalibrationParam {
  std::string name, unit;
  double value = 0;  ///< delta from the prior (unit)
  double std = 0;    ///< standard deviation (unit; inf when not determined)
  bool observable = true;
  bool held = false;                         ///< held at the prior because not observable
  std::vector<std::string> correlated_with;  ///< |correlation| >= 0.95 (full fit)
};

/// What held parameters cost (the two pixel spacings held at the sweep's values, or the skew,
/// by configuration or because they were unobservable): the fit repeated with them free.
struct HeldConfounding {
  std::vector<std::string> names, units;  ///< the held parameters, freed together
  std::vector<double> preferred;          ///< their values when freed (delta from the prior)
  std::vector<double> std;                ///< their standard deviations when freed
  /// The free parameters they drag: moved significantly when the held ones are freed, or
  /// correlated with one of them (|correlation| >= 0.5); largest move (in standard deviations)
  /// first.
  struct Moved {
    std::string name, unit;
    double shift = 0;        ///< its change when the held ones are freed and the fit repeated
    double std = 0;          ///< its standard deviation in that fit
    std::string against;     ///< the held parameter it correlates with most
    double per_unit = 0;     ///< its change per unit of `against` (cov / var, linearised)
    double correlation = 0;  ///< with `against`
    bool significant = false;  ///< |shift| > 3 std and > half its max_std_* limit
  };
  std::vector<Moved> moved;
  /// Freeing them matters: the data move one of them beyond 3 std and its observability limit,
  /// or a free parameter significantly.
  bool significant = false;
};

/// Where the solve started.
struct CalibrationStartInfo {
  std::string kind = "prior";  ///< "prior" | "n_wire"
  NWireStart n_wire;           ///< for "n_wire"
};

/// The result.
struct WireCalibrationResult {
  Eigen::Isometry3d X_PI = Eigen::Isometry3d::Identity();  ///< estimated
  double pose_time_offset_s = 0;                           ///< estimated
  Eigen::Isometry3d X_PI_prior = Eigen::Isometry3d::Identity();
  double pose_time_offset_prior_s = 0;
  CalibrationVector delta = CalibrationVector::Zero();  ///< mm, deg, ms, %, %, deg
  /// Covariance of delta; rows/columns of held parameters are those of the full fit (possibly
  /// huge or inf), zero for parameters not estimated by configuration.
  CalibrationMatrix covariance = CalibrationMatrix::Zero();
  std::array<CalibrationParam, kNumCalibrationParams> params;
  bool all_observable = true;
  double condition_number = 0;      ///< of the column-scaled 7-parameter Jacobian
  double rms_mm = 0, max_mm = 0;    ///< residuals of the used observations
  std::vector<double> wire_rms_mm;  ///< per wire (NaN when unobserved)
  std::vector<int> wire_observations;
  std::vector<WireObservation> observations;
  int echoes = 0;  ///< detected in all frames
  int frames_with_echoes = 0;
  int rounds = 0, iterations = 0;
  double solve_time_s = 0;                      ///< association and least squares (not detection)
  int image_width_px = 0, image_height_px = 0;  ///< of the input (for image-point errors)
  std::array<double, 2> pixel_spacing_mm{0, 0};  ///< estimated (or held)
  double skew_deg = 0;                           ///< estimated (or held)
  ImagePlane plane;                              ///< X_PI, spacing and skew together
  ImagePlane prior_plane;                        ///< the start
  bool spacing_solved = false, skew_solved = false;  ///< by configuration (before observability)
  CalibrationStartInfo start;
  std::vector<HeldConfounding> held_confounding;  ///< per held spacing or skew parameter
};

/// What the solver needs of a sweep: frame times, recorded probe poses, pixel size, the prior.
struct WireCalibrationInput {
  std::vector<double> times_s;
  std::vector<Eigen::Isometry3d> X_WP;
  std::array<double, 2> pixel_spacing_mm{0.15, 0.195};
  int image_width_px = 256, image_height_px = 256;
  Eigen::Isometry3d X_PI_prior = Eigen::Isometry3d::Identity();
  double pose_time_offset_prior_s = 0;
  double skew_prior_deg = 0;
  bool has_prior = true;       ///< X_PI_prior is a calibration (false: unknown, start from N-wires)
  bool spacing_stated = true;  ///< pixel_spacing_mm is the sweep's stated spacing (false: nominal)

  static WireCalibrationInput FromSweep(const RecordedSweep& sweep);
};

/// Solves from echoes already found (per frame, in frame order). `where` names the sweep in
/// error messages.
/// @throws InputError when fewer than solver.min_observations echoes can be associated with
///   a wire ("no wire echoes" when none was detected at all).
/// `n_wires` (NWiresOf) are needed to start without a prior.
WireCalibrationResult SolveWireCalibration(const WireCalibrationInput& input,
                                           const std::vector<Wire>& wires,
                                           const std::vector<std::vector<WireEcho>>& echoes,
                                           const WireCalibrationSolverConfig& config,
                                           const std::string& where,
                                           const std::vector<NWire>& n_wires = {},
                                           const NWireStartConfig& n_wire_config = {});

/// Detects the echoes of every frame of a recorded sweep (its B-mode images) and solves.
/// @throws InputError for a frame without an image, an unreadable image, a size mismatch,
///   or too few echoes (as SolveWireCalibration).
WireCalibrationResult CalibrateFromSweep(const RecordedSweep& sweep, const std::vector<Wire>& wires,
                                         const WireCalibrationConfig& config, const std::vector<NWire>& n_wires = {});

/// The same on images already in memory (a sequence file, pipeline/formats/): images[i] is
/// frames[i]'s B-mode, 8 or 16 bit, one channel, of the header's size (checked); `where`
/// names the input in messages.
/// `input` (optional) replaces WireCalibrationInput::FromSweep(sweep) (a sweep without a prior, a
/// nominal spacing).
WireCalibrationResult CalibrateFromImages(const RecordedSweep& sweep, const std::vector<cv::Mat>& images,
                                          const std::vector<Wire>& wires, const WireCalibrationConfig& config,
                                          const std::string& where, const std::vector<NWire>& n_wires = {},
                                          const WireCalibrationInput* input = nullptr);

/// The B-mode images of a recorded-sweep folder (8 or 16 bit; colour converted to grey).
/// @throws InputError for a frame without an image, an unreadable image, a size mismatch.
std::vector<cv::Mat> LoadCalibrationImages(const RecordedSweep& sweep);

/// The echoes of every image (DetectWireEchoes at the sweep's spacing), checked as
/// CalibrateFromImages checks them.
std::vector<std::vector<WireEcho>> DetectSweepEchoes(const RecordedSweep& sweep, const std::vector<cv::Mat>& images,
                                                     const WireDetectionConfig& config, const std::string& where);

/// Where wire `w` crosses the image plane X_WI, in pixels; false when the wire is (nearly)
/// parallel to the plane or crosses it outside its end points.
bool WireCrossingPx(const Wire& w, const Eigen::Isometry3d& X_WI,
                    const std::array<double, 2>& pixel_spacing_mm, Eigen::Vector2d* uv_px);

/// The same for an image plane with skew: X_WI is X_WP * plane.X_PI; the line's crossing even
/// beyond the wire's end points when `segment` is false.
bool WireCrossingPx(const Wire& w, const Eigen::Isometry3d& X_WI, const ImagePlane& plane, Eigen::Vector2d* uv_px,
                    bool segment = true);

}  // namespace bifurc
