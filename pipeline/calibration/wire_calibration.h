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
///   p_W = X_WP(t_k + offset) * X_PI * (u * lateral, v * axial, 0),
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

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "pipeline/calibration/wire_echoes.h"
#include "pipeline/calibration/wires_file.h"
#include "pipeline/core/recorded_sweep.h"
#include "pipeline/core/yaml_archive.h"

namespace bifurc {

/// The solver and its observability limits (scenario `calibration.estimator.solver`).
struct WireCalibrationSolverConfig {
  std::vector<double> association_gates_mm{3, 1.5, 1};  ///< one association + solve round each
  double shift_search_mm = 15;  ///< first round: largest common echo shift searched
  double outlier_factor = 4;    ///< drop residuals above this times the rms (then re-solve)
  double min_noise_mm = 0.02;   ///< floor of the residual rms used for the covariance
  double max_std_translation_mm = 0.25;  ///< above: unobservable, held at the prior
  double max_std_rotation_deg = 0.25;
  double max_std_offset_ms = 2;
  /// Weak priors at the prior calibration: they only keep directions the data cannot see
  /// bounded while solving (observability is judged without them).
  double prior_std_translation_mm = 50;
  double prior_std_rotation_deg = 30;
  double prior_std_offset_ms = 500;
  bool estimate_time_offset = true;  ///< false: hold pose_time_offset_s at the sweep's value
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

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("detection", &detection, "wire echo detection and Gaussian fitting");
    a->Visit("solver", &solver, "association, least squares and observability");
  }
};

/// Names, units and order of the 7 parameters: translation x, y, z (mm), rotation vector x, y, z
/// (deg), both in the prior image frame, and the time offset change (ms).
inline constexpr int kNumCalibrationParams = 7;
const std::array<const char*, kNumCalibrationParams>& CalibrationParamNames();
const std::array<const char*, kNumCalibrationParams>& CalibrationParamUnits();

/// X_PI_prior * X_err(delta[0..2] mm, delta[3..5] deg rotation vector).
Eigen::Isometry3d ApplyCalibrationDelta(const Eigen::Isometry3d& X_PI_prior,
                                        const Eigen::Matrix<double, 7, 1>& delta);

/// The 6 calibration parameters of X_err = X_PI_a^-1 X_PI_b (mm, deg), and 0 for the offset.
Eigen::Matrix<double, 7, 1> CalibrationDelta(const Eigen::Isometry3d& X_PI_a,
                                             const Eigen::Isometry3d& X_PI_b);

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
  std::vector<std::string> correlated_with;  ///< |correlation| >= 0.95 (full 7-parameter fit)
};

/// The result.
struct WireCalibrationResult {
  Eigen::Isometry3d X_PI = Eigen::Isometry3d::Identity();  ///< estimated
  double pose_time_offset_s = 0;                           ///< estimated
  Eigen::Isometry3d X_PI_prior = Eigen::Isometry3d::Identity();
  double pose_time_offset_prior_s = 0;
  Eigen::Matrix<double, 7, 1> delta = Eigen::Matrix<double, 7, 1>::Zero();  ///< mm, deg, ms
  /// Covariance of delta (mm, deg, ms); rows/columns of held parameters are those of the
  /// full fit (possibly huge or inf).
  Eigen::Matrix<double, 7, 7> covariance = Eigen::Matrix<double, 7, 7>::Zero();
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
  std::array<double, 2> pixel_spacing_mm{0, 0};
};

/// What the solver needs of a sweep: frame times, recorded probe poses, pixel size, the prior.
struct WireCalibrationInput {
  std::vector<double> times_s;
  std::vector<Eigen::Isometry3d> X_WP;
  std::array<double, 2> pixel_spacing_mm{0.15, 0.195};
  int image_width_px = 256, image_height_px = 256;
  Eigen::Isometry3d X_PI_prior = Eigen::Isometry3d::Identity();
  double pose_time_offset_prior_s = 0;

  static WireCalibrationInput FromSweep(const RecordedSweep& sweep);
};

/// Solves from echoes already found (per frame, in frame order). `where` names the sweep in
/// error messages.
/// @throws InputError when fewer than solver.min_observations echoes can be associated with
///   a wire ("no wire echoes" when none was detected at all).
WireCalibrationResult SolveWireCalibration(const WireCalibrationInput& input,
                                           const std::vector<Wire>& wires,
                                           const std::vector<std::vector<WireEcho>>& echoes,
                                           const WireCalibrationSolverConfig& config,
                                           const std::string& where);

/// Detects the echoes of every frame of a recorded sweep (its B-mode images) and solves.
/// @throws InputError for a frame without an image, an unreadable image, a size mismatch,
///   or too few echoes (as SolveWireCalibration).
WireCalibrationResult CalibrateFromSweep(const RecordedSweep& sweep, const std::vector<Wire>& wires,
                                         const WireCalibrationConfig& config);

/// The same on images already in memory (a sequence file, pipeline/formats/): images[i] is
/// frames[i]'s B-mode, 8 or 16 bit, one channel, of the header's size (checked); `where`
/// names the input in messages.
WireCalibrationResult CalibrateFromImages(const RecordedSweep& sweep, const std::vector<cv::Mat>& images,
                                          const std::vector<Wire>& wires, const WireCalibrationConfig& config,
                                          const std::string& where);

/// Where wire `w` crosses the image plane X_WI, in pixels; false when the wire is (nearly)
/// parallel to the plane or crosses it outside its end points.
bool WireCrossingPx(const Wire& w, const Eigen::Isometry3d& X_WI,
                    const std::array<double, 2>& pixel_spacing_mm, Eigen::Vector2d* uv_px);

}  // namespace bifurc
