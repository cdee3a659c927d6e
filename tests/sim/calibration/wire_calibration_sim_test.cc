// The simulated calibration end to end (robot trajectory over the wire tank,
// B-mode images, Gaussian-fitted echoes, solve) recovers injected calibration and delay errors,
// and a constant-speed pass reports the delay unobservable. Truth: the scenario's injected
// faults (independent of the estimator).
#include "pipeline/core/small_helpers.h"
#include "sim/calibration/wire_calibration_sim.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/core/pose.h"

namespace bifurc {
namespace {

using internal::kDeg;

struct Errors {
  double translation_mm, rotation_deg, offset_ms;
};

Errors RunCalibration(const ScanFaultsConfig& faults, const CalibrationSectionConfig& cal,
                      WireCalibrationResult* out) {
  ScanConfig scan;
  scan.faults = faults;
  const RobotConfig robot;
  const ProbeConfig probe;
  const WireCalibrationSim sim =
      SimulateWireCalibration(robot, scan, probe, UltrasoundConfig{}, cal, 1, "test");
  const TrueCalibration truth = TrueCalibrationOf(robot, scan, probe);
  *out = sim.result;
  return {(sim.result.X_PI.translation() - truth.X_PI.translation()).norm() * 1e3,
          RotationDistance(sim.result.X_PI, truth.X_PI) / kDeg,
          (sim.result.pose_time_offset_s - truth.pose_time_offset_s) * 1e3};
}

// Injected 5 mm, 5 deg and 50 ms (all axes mixed; and, with pose jitter and encoder noise, a
// negative delay along single axes) are recovered within the brief's 0.5 mm, 0.5 deg and 2 ms;
// measured (docs/calibration.md) about ten times better, which the tighter bounds pin.
TEST(SimulateWireCalibration, RecoversFiveMillimetresFiveDegreesFiftyMilliseconds) {
  ScanFaultsConfig mixed;
  mixed.calibration_translation_mm = {3, -3, 2.236};
  mixed.calibration_rotation_deg = {2.5, -3, 2.9};
  mixed.pose_delay_ms = 50;
  ScanFaultsConfig noisy;
  noisy.calibration_translation_mm = {0, 0, 5};
  noisy.calibration_rotation_deg = {5, 0, 0};
  noisy.pose_delay_ms = -50;
  noisy.pose_jitter_ms = 1;
  noisy.encoder_noise_deg = 0.005;
  for (const ScanFaultsConfig& f : {mixed, noisy}) {
    WireCalibrationResult r;
    const Errors e = RunCalibration(f, CalibrationSectionConfig{}, &r);
    EXPECT_TRUE(r.all_observable);
    EXPECT_LT(e.translation_mm, 0.5);
    EXPECT_LT(e.rotation_deg, 0.5);
    EXPECT_LT(std::abs(e.offset_ms), 2.0);
    EXPECT_LT(e.translation_mm, 0.1);
    EXPECT_LT(e.rotation_deg, 0.15);
    EXPECT_LT(std::abs(e.offset_ms), 0.5);
    EXPECT_GT(r.wire_observations.size(), 0u);
    for (size_t w = 0; w < r.wire_observations.size(); ++w)
      EXPECT_GT(r.wire_observations[w], 50) << "wire " << w;
  }
}

// Done-means: one straight pass at constant speed (the ramps not recorded) cannot separate the
// delay from an elevation shift of X_PI: the delay is reported unobservable, not estimated.
TEST(SimulateWireCalibration, ConstantSpeedPassReportsTheDelayUnobservable) {
  ScanFaultsConfig f;
  f.calibration_translation_mm = {1, 1, 1};
  f.pose_delay_ms = 50;
  CalibrationSectionConfig cal;
  cal.trajectory.segments = {{{0, 0, 0}, {0, 0, 0}, 0.3, SegmentProfile::kLinear, false},
                             {{0, 2.4, 0}, {0, 0, 0}, 0.3, SegmentProfile::kLinear, false},
                             {{0, 24, 0}, {0, 0, 0}, 2.7, SegmentProfile::kLinear, true}};
  WireCalibrationResult r;
  RunCalibration(f, cal, &r);
  EXPECT_FALSE(r.all_observable);
  EXPECT_FALSE(r.params[6].observable);
  EXPECT_TRUE(r.params[6].held);
  EXPECT_GT(r.params[6].std, WireCalibrationSolverConfig{}.max_std_offset_ms);
  EXPECT_DOUBLE_EQ(r.pose_time_offset_s, 0.0);
}

}  // namespace
}  // namespace bifurc
