// The simulated freehand tracked recording: its transforms are what the tracker would report of
// the true image poses, its images show the wires where the true (skewed, mis-scaled) image
// plane cuts them, its occlusions are as frequent as configured. Truth: the configuration and
// the wires' geometry (independent of the estimator).
#include "sim/calibration/freehand_calibration.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/calibration/wire_calibration.h"
#include "pipeline/calibration/wire_echoes.h"
#include "sim/calibration/wire_phantom.h"

namespace bifurc {
namespace freehand_calibration_test {

// An fCal-like phantom: three stacked N-wires, 30 mm wide, diagonals 5 mm inside.
CalibrationSectionConfig FcalLike() {
  CalibrationSectionConfig c;
  c.acquisition = CalibrationAcquisition::kFreehand;
  c.phantom.wire_length_mm = 40;
  c.phantom.n_wires = {{0, 15, 30, NWireDiagonal::kFalling, 5}, {0, 25, 30, NWireDiagonal::kRising, 5},
                       {0, 35, 30, NWireDiagonal::kFalling, 5}};
  c.phantom.parallel_wires = {};
  c.trajectory.start_in_T_mm = {0, -10, -3};
  c.freehand.pixel_spacing_error_percent = {1, -1};
  c.freehand.skew_deg = 0.3;
  c.freehand.validation_recording = false;
  return c;
}

// Without noise and delay, inverse(ReferenceToTracker) * ProbeToTracker is the probe in the
// reference frame: with the registration (Phantom to Reference) and the true calibration it
// gives the true image pose of every frame.
TEST(SimulateFreehandCalibration, TrackerTransformsComposeToTheTrueImagePoses) {
  ScanConfig scan;
  scan.faults.calibration_translation_mm = {1, -2, 0.5};
  scan.faults.calibration_rotation_deg = {2, 0, -1};
  const CalibrationSectionConfig cal = FcalLike();
  const FreehandCalibrationSim sim = SimulateFreehandCalibration(scan, ProbeConfig{}, UltrasoundConfig{}, cal, 3);
  ASSERT_GT(sim.calibration.images.size(), 100u);
  const Eigen::Isometry3d X_ref_T = sim.phantom.X_WT.ToPose();  // Phantom to Reference
  for (size_t k = 0; k < sim.calibration.images.size(); ++k) {
    Eigen::Matrix4d probe_in_ref = sim.calibration.reference_to_tracker_mm[k].inverse() * sim.calibration.probe_to_tracker_mm[k];
    probe_in_ref.block<3, 1>(0, 3) *= 1e-3;
    const Eigen::Isometry3d X_TI = X_ref_T.inverse() * Eigen::Isometry3d(probe_in_ref) * sim.truth.X_PI;
    EXPECT_LT((X_TI.matrix() - sim.calibration.X_TI_true[k].matrix()).cwiseAbs().maxCoeff(), 1e-9) << k;
    EXPECT_TRUE(sim.calibration.reference_ok[k]);
  }
  // The truth: the nominal calibration with the faults, the spacing off as configured.
  CalibrationVector err = CalibrationVector::Zero();
  err.head<6>() << 1, -2, 0.5, 2, 0, -1;
  EXPECT_LT((sim.truth.X_PI.matrix() - ApplyCalibrationDelta(cal.freehand.image_in_marker.ToPose(), err).matrix()).norm(), 1e-12);
  EXPECT_NEAR(sim.truth.pixel_spacing_mm[0], sim.nominal_spacing_mm[0] * 1.01, 1e-12);
  EXPECT_NEAR(sim.truth.pixel_spacing_mm[1], sim.nominal_spacing_mm[1] * 0.99, 1e-12);
  EXPECT_EQ(sim.truth.skew_deg, 0.3);
}

// Every wire's echo is where the true image plane (1 % wider, 1 % shorter pixels, 0.3 deg of
// skew) cuts it: the Gaussian-fitted echoes' rms distance to the true crossings is that of the
// synthesizer's deposition (up to half a pixel, docs/calibration.md), and well below their
// distance to the crossings of the nominal plane (nominal spacing, no skew), which the errors
// move by up to 1.3 px at the image's edges.
TEST(SimulateFreehandCalibration, EchoesSitWhereTheSkewedMisScaledPlaneCutsTheWires) {
  const CalibrationSectionConfig cal = FcalLike();
  const FreehandCalibrationSim sim = SimulateFreehandCalibration(ScanConfig{}, ProbeConfig{}, UltrasoundConfig{}, cal, 1);
  const std::vector<Wire> wires_T = WiresInTank(sim.phantom);
  ImagePlane nominal = sim.true_plane;
  nominal.pixel_spacing_mm = sim.nominal_spacing_mm;
  nominal.skew_deg = 0;
  // The nominal plane's image frame: the face centre where the true plane's is.
  const double shift_mm = 0.5 * 256 * (sim.true_plane.pixel_spacing_mm[0] - sim.nominal_spacing_mm[0]);
  double sq_true = 0, sq_nominal = 0;
  int n = 0;
  for (size_t k = 0; k < sim.calibration.images.size(); k += 5) {
    const std::vector<WireEcho> echoes = DetectWireEchoes(sim.calibration.images[k], sim.true_plane.pixel_spacing_mm, {});
    Eigen::Isometry3d X_TI_nominal = sim.calibration.X_TI_true[k];
    X_TI_nominal.translation() += X_TI_nominal.linear() * Eigen::Vector3d(shift_mm * 1e-3, 0, 0);
    for (const Wire& w : wires_T) {
      Eigen::Vector2d uv, uv_nominal;
      if (!WireCrossingPx(w, sim.calibration.X_TI_true[k], sim.true_plane, &uv)) continue;
      if (uv.x() < 5 || uv.y() < 5 || uv.x() > 250 || uv.y() > 250) continue;
      ASSERT_TRUE(WireCrossingPx(w, X_TI_nominal, nominal, &uv_nominal));
      const WireEcho* best = nullptr;
      for (const WireEcho& e : echoes)
        if (!best || std::hypot(e.u_px - uv.x(), e.v_px - uv.y()) < std::hypot(best->u_px - uv.x(), best->v_px - uv.y()))
          best = &e;
      ASSERT_NE(best, nullptr);
      sq_true += std::pow(best->u_px - uv.x(), 2) + std::pow(best->v_px - uv.y(), 2);
      sq_nominal += std::pow(best->u_px - uv_nominal.x(), 2) + std::pow(best->v_px - uv_nominal.y(), 2);
      ++n;
    }
  }
  ASSERT_GT(n, 200);
  const double rms_true = std::sqrt(sq_true / n), rms_nominal = std::sqrt(sq_nominal / n);
  EXPECT_LT(rms_true, 0.3) << "px";
  EXPECT_GT(rms_nominal, 2 * rms_true) << rms_nominal << " px";
}

TEST(SimulateFreehandCalibration, OcclusionsAndItsRefusals) {
  CalibrationSectionConfig cal = FcalLike();
  cal.freehand.invalid_tracking_fraction = 0.3;
  cal.freehand.validation_recording = true;
  const FreehandCalibrationSim sim = SimulateFreehandCalibration(ScanConfig{}, ProbeConfig{}, UltrasoundConfig{}, cal, 2);
  int invalid = 0;
  for (bool ok : sim.calibration.reference_ok) invalid += !ok;
  const double n = static_cast<double>(sim.calibration.reference_ok.size());
  EXPECT_NEAR(invalid / n, 0.3, 3 * std::sqrt(0.3 * 0.7 / n));
  EXPECT_FALSE(sim.validation.images.empty());
  cal.phantom.parallel_wires = {{14, 44}};
  try {
    SimulateFreehandCalibration(ScanConfig{}, ProbeConfig{}, UltrasoundConfig{}, cal, 2);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "calibration.phantom.parallel_wires: a PLUS phantom definition holds N-wires only (set "
                                     "parallel_wires: [] for calibration.acquisition: freehand)");
  }
}

}  // namespace freehand_calibration_test
}  // namespace bifurc
