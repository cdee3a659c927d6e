#include "sim/calibration/freehand_calibration.h"

#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "pipeline/calibration/wire_calibration.h"
#include "pipeline/core/check.h"
#include "pipeline/core/random.h"
#include "pipeline/core/small_helpers.h"
#include "sim/calibration/face_path.h"
#include "sim/calibration/wire_phantom.h"
#include "sim/ultrasound/bmode_simulator.h"

namespace bifurc {

namespace {

using internal::kDeg;
using internal::kPi;

// Random streams of the freehand recordings: tremor, tracking noise, occlusions; a validation
// recording draws from streams of its own.
constexpr uint64_t kTremorStream = 31, kNoiseStream = 32, kOcclusionStream = 33, kValidationStreams = 100;

Eigen::Matrix4d Mm(const Eigen::Isometry3d& X) {
  Eigen::Matrix4d m = X.matrix();
  m.block<3, 1>(0, 3) *= 1e3;
  m.row(3) << 0, 0, 0, 1;
  return m;
}

// Hand tremor: per axis of position and rotation, three sines of 3-9 Hz with random phases.
struct Tremor {
  std::array<std::array<double, 3>, 6> hz{}, phase{};
  double amplitude_m = 0, amplitude_rad = 0;

  Tremor(uint64_t seed, double mm, double deg) : amplitude_m(mm * 1e-3), amplitude_rad(deg * kDeg) {
    SplitMix64Stream rng{seed};
    for (auto& axis : hz)
      for (double& x : axis) x = 3 + 6 * rng.Uniform();
    for (auto& axis : phase)
      for (double& x : axis) x = 2 * kPi * rng.Uniform();
  }
  // The tremor at t: a translation (m) and a rotation vector (rad) in the face frame.
  Eigen::Isometry3d At(double t) const {
    Eigen::Matrix<double, 6, 1> v;
    for (int a = 0; a < 6; ++a) {
      double s = 0;
      for (int k = 0; k < 3; ++k) s += std::sin(2 * kPi * hz[a][k] * t + phase[a][k]);
      v[a] = s * (a < 3 ? amplitude_m : amplitude_rad);
    }
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = v.head<3>();
    const double angle = v.tail<3>().norm();
    if (angle > 0) X.linear() = Eigen::AngleAxisd(angle, v.tail<3>() / angle).toRotationMatrix();
    return X;
  }
};

// A pose perturbed by tracking noise (each axis: `mm` and a rotation vector of `deg`).
Eigen::Isometry3d Noisy(const Eigen::Isometry3d& X, double mm, double deg, SplitMix64Stream* rng) {
  if (mm == 0 && deg == 0) return X;
  const double t0 = rng->Normal(), t1 = rng->Normal(), t2 = rng->Normal();
  const double w0 = rng->Normal(), w1 = rng->Normal(), w2 = rng->Normal();
  Eigen::Vector3d t(t0, t1, t2), w(w0, w1, w2);
  Eigen::Isometry3d E = Eigen::Isometry3d::Identity();
  E.translation() = t * mm * 1e-3;
  w *= deg * kDeg;
  if (w.norm() > 0) E.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  return X * E;
}

// The image frame I in the face frame S (x lateral, y beam, z elevation, as I): the face centre
// is at x_I = width / 2 - half a pixel, y_I = -half a pixel (pixel centres at integers).
Eigen::Isometry3d ImageInFace(const ProbeGeometry& g) {
  Eigen::Isometry3d X_SI = Eigen::Isometry3d::Identity();
  X_SI.translation() = Eigen::Vector3d(-(0.5 * g.out_width * g.pixel_x_m - 0.5 * g.pixel_x_m), 0.5 * g.pixel_y_m, 0);
  return X_SI;
}

// The image with skew: output pixel (u, v) shows the point plane.PointMm(u, v) of the
// orthogonal render at the true spacing.
cv::Mat Skewed(const cv::Mat& orthogonal, const ImagePlane& plane) {
  if (plane.skew_deg == 0) return orthogonal;
  const Eigen::Matrix2d M = plane.PixelToPlaneMm();
  cv::Mat map_x(orthogonal.size(), CV_32FC1), map_y(orthogonal.size(), CV_32FC1);
  for (int v = 0; v < orthogonal.rows; ++v)
    for (int u = 0; u < orthogonal.cols; ++u) {
      const Eigen::Vector2d q = M * Eigen::Vector2d(u, v);
      map_x.at<float>(v, u) = static_cast<float>(q.x() / plane.pixel_spacing_mm[0]);
      map_y.at<float>(v, u) = static_cast<float>(q.y() / plane.pixel_spacing_mm[1]);
    }
  cv::Mat out;
  cv::remap(orthogonal, out, map_x, map_y, cv::INTER_CUBIC, cv::BORDER_REPLICATE);
  return out;
}

struct Setup {
  Eigen::Isometry3d X_T_tracker, X_T_reference;
  ImagePlane truth;
  double delay_s = 0;
  Eigen::Isometry3d X_SI;
  std::vector<Wire> wires_T;
};

FreehandRecording Record(const Setup& s, const ScanConfig& scan, const CalibrationSectionConfig& cal,
                         const BModeSimulator& sim, const std::vector<TrajectorySegmentConfig>& segments,
                         uint64_t seed, uint64_t streams, double* render_s) {
  const FreehandConfig& fh = cal.freehand;
  const FacePath path(cal.trajectory, Eigen::Isometry3d::Identity(), 0, &segments);
  const Tremor tremor(Mix64(seed ^ (streams + kTremorStream)), fh.tremor_mm, fh.tremor_deg);
  // Counter-based streams (pipeline/core/random.h): tremor, noise and occlusions drawn apart.
  SplitMix64Stream noise{Mix64(seed ^ (streams + kNoiseStream))}, occlusion{Mix64(seed ^ (streams + kOcclusionStream))};
  // The true image pose at t: the face path, the hand's tremor, the image in the face.
  Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d w(fh.hand_turn_deg[0] * kDeg, fh.hand_turn_deg[1] * kDeg, fh.hand_turn_deg[2] * kDeg);
  if (w.norm() > 0) turn.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  auto X_TI = [&](double t) {
    const FacePose f = path.At(t);
    Eigen::Isometry3d X_TS = Eigen::Isometry3d::Identity();
    X_TS.linear() = f.R;
    X_TS.translation() = f.p;
    return Eigen::Isometry3d(X_TS * turn * tremor.At(t) * s.X_SI);
  };
  const Eigen::Isometry3d X_tracker_T = s.X_T_tracker.inverse();
  FreehandRecording r;
  BModeWorkspace ws;
  BModeFrame frame;
  RenderOptions render;
  render.mask = false;
  const double dt = 1.0 / scan.frame_rate_hz;
  for (long k = 0;; ++k) {
    const double t = k * dt;
    if (t > path.end_s() + 1e-9) break;
    const FacePose f = path.At(t);
    const int seg = f.segment >= 0 ? f.segment : path.segments() - 1;
    if (!path.Records(seg)) continue;
    const auto t0 = std::chrono::steady_clock::now();
    const Eigen::Isometry3d X_TI_now = X_TI(t);
    const AnalyticScene scene = WireSceneForPlane(s.wires_T, X_TI_now, cal.phantom, sim.geometry());
    sim.Render(scene, X_TI_now, static_cast<uint64_t>(streams * 100000 + k), render, &ws, &frame);
    r.images.push_back(Skewed(frame.bmode, s.truth));
    *render_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.times_s.push_back(t);
    r.X_TI_true.push_back(X_TI_now);
    // The tracker's report at the image's time: the probe pose of t + delay, each marker noisy.
    const Eigen::Isometry3d X_TP = X_TI(t + s.delay_s) * s.truth.X_PI.inverse();
    r.probe_to_tracker_mm.push_back(Mm(Noisy(X_tracker_T * X_TP, fh.tracking_noise_mm, fh.tracking_noise_deg, &noise)));
    const bool ok = occlusion.Uniform() > fh.invalid_tracking_fraction;
    r.reference_ok.push_back(ok);
    r.reference_to_tracker_mm.push_back(
        ok ? Mm(Noisy(X_tracker_T * s.X_T_reference, fh.tracking_noise_mm, fh.tracking_noise_deg, &noise))
           : Eigen::Matrix4d::Identity());
  }
  return r;
}

}  // namespace

FreehandCalibrationSim SimulateFreehandCalibration(const ScanConfig& scan, const ProbeConfig& probe,
                                                   const UltrasoundConfig& ultrasound,
                                                   const CalibrationSectionConfig& cal, uint64_t seed) {
  const FreehandConfig& fh = cal.freehand;
  if (!cal.phantom.parallel_wires.empty())
    throw InputError("calibration.phantom.parallel_wires: a PLUS phantom definition holds N-wires only (set "
                     "parallel_wires: [] for calibration.acquisition: freehand)");
  if (cal.phantom.n_wires.empty())
    throw InputError("calibration.phantom.n_wires: a freehand N-wire calibration needs N-wires (got none)");
  FreehandCalibrationSim out;
  Setup s;
  s.X_T_tracker = fh.tracker_in_phantom.ToPose();
  s.X_T_reference = fh.reference_in_phantom.ToPose();
  s.delay_s = scan.faults.pose_delay_ms * 1e-3;
  // The true calibration: the nominal image-in-marker with the faults, the true spacing and skew.
  const auto& f = scan.faults;
  CalibrationVector err = CalibrationVector::Zero();
  err.head<6>() << f.calibration_translation_mm[0], f.calibration_translation_mm[1], f.calibration_translation_mm[2],
      f.calibration_rotation_deg[0], f.calibration_rotation_deg[1], f.calibration_rotation_deg[2];
  const ProbeGeometry nominal = MakeProbeGeometry(probe);
  out.nominal_spacing_mm = {nominal.pixel_x_m * 1e3, nominal.pixel_y_m * 1e3};
  ProbeConfig true_probe = probe;
  true_probe.aperture_width_mm *= 1 + fh.pixel_spacing_error_percent[0] * 1e-2;
  true_probe.depth_mm *= 1 + fh.pixel_spacing_error_percent[1] * 1e-2;
  UltrasoundConfig tank = ultrasound;
  tank.tgc_db_per_cm = cal.phantom.tgc_db_per_cm;
  const BModeSimulator sim(true_probe, tank, seed);
  s.truth.X_PI = ApplyCalibrationDelta(fh.image_in_marker.ToPose(), err);
  s.truth.pixel_spacing_mm = {sim.geometry().pixel_x_m * 1e3, sim.geometry().pixel_y_m * 1e3};
  s.truth.skew_deg = fh.skew_deg;
  s.X_SI = ImageInFace(sim.geometry());
  // The phantom: wires in T, registered in the reference frame (X_Ref_T).
  out.phantom = MakeWiresFile(cal.phantom);
  out.phantom.X_WT = CalibrationConfig::FromPose(s.X_T_reference.inverse());
  s.wires_T = WiresInTank(out.phantom);
  // The recordings.
  out.calibration = Record(s, scan, cal, sim, cal.trajectory.segments, seed, 0, &out.render_s);
  if (fh.validation_recording) {
    // Another motion over the same wires: the segments' targets visited in reverse order.
    const std::vector<TrajectorySegmentConfig> reversed(cal.trajectory.segments.rbegin(), cal.trajectory.segments.rend());
    out.validation = Record(s, scan, cal, sim, reversed, seed, kValidationStreams, &out.render_s);
  }
  out.true_plane = s.truth;
  out.truth.X_PI_assumed = fh.image_in_marker.ToPose();
  out.truth.X_PI = s.truth.X_PI;
  out.truth.pose_time_offset_s = -s.delay_s;
  out.truth.pixel_spacing_mm = s.truth.pixel_spacing_mm;
  out.truth.skew_deg = s.truth.skew_deg;
  out.truth.source =
      "scenario calibration.freehand (image_in_marker, pixel_spacing_error_percent, skew_deg) and scan.faults "
      "(calibration_translation_mm, calibration_rotation_deg, pose_delay_ms: offset = -delay)";
  return out;
}

}  // namespace bifurc
