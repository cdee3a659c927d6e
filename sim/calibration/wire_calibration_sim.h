#pragma once
/// @file
/// The whole simulated calibration of a scenario (what `bifurc calibrate SCENARIO` runs): the
/// robot's calibration scan over the wire tank (calibration_scan.h), a B-mode image of every
/// kept frame at its true image pose (sim/ultrasound with wire_phantom.h's scene), the wire
/// echoes of each image (pipeline/calibration/wire_echoes.h) and the solve
/// (pipeline/calibration/wire_calibration.h) from the reported poses and the assumed X_PI, as a
/// real calibration would run.

#include <functional>
#include <vector>

#include "pipeline/calibration/wire_calibration.h"
#include "pipeline/core/recorded_sweep.h"
#include "sim/calibration/calibration_config.h"
#include "sim/calibration/wire_phantom.h"
#include "sim/robot/scan_simulator.h"
#include "sim/ultrasound/ultrasound_config.h"

namespace bifurc {

/// Everything a simulated calibration produced.
struct WireCalibrationSim {
  ScanResult scan;      ///< the calibration scan (true and reported poses)
  WiresFile wires;      ///< the phantom as a wires file (X_WT = the tank)
  RecordedSweep sweep;  ///< sweep.yaml + kept frames; image and mask names set
  std::vector<std::vector<WireCrossing>> truth;       ///< true crossings per kept frame
  std::vector<std::vector<WireEcho>> echoes;          ///< detected echoes per kept frame
  WireCalibrationResult result;                       ///< the estimate
  double simulate_s = 0, render_s = 0, detect_s = 0;  ///< wall time of each stage
};

/// Called once per kept frame with its frames.csv row, B-mode image (CV_8UC1) and label mask
/// (CV_16UC1): for writing the sweep.
using WireFrameSink = std::function<void(size_t index, const SweepFrame& row, const cv::Mat& bmode,
                                         const cv::Mat& mask)>;

/// Runs the simulated calibration. The tank is imaged with the scenario's probe and ultrasound
/// settings except TGC (calibration.phantom.tgc_db_per_cm). `where` names the run in errors.
/// @throws InputError as SimulateCalibrationScan and SolveWireCalibration.
WireCalibrationSim SimulateWireCalibration(const RobotConfig& robot, const ScanConfig& scan,
                                           const ProbeConfig& probe,
                                           const UltrasoundConfig& ultrasound,
                                           const CalibrationSectionConfig& calibration,
                                           uint64_t seed, const std::string& where,
                                           const WireFrameSink& sink = {});

/// The true calibration of a scenario's scans: X_PI_true = X_PI_assumed * X_err(faults) and
/// the true pose time offset -pose_delay_ms (the mean; jitter is zero-mean).
struct TrueCalibration {
  Eigen::Isometry3d X_PI_assumed = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_PI = Eigen::Isometry3d::Identity();
  double pose_time_offset_s = 0;
  /// The true pixel spacing and skew when they differ from what the sweep states (a freehand
  /// recording with a spacing error and skew injected); spacing 0 0: the sweep's own.
  std::array<double, 2> pixel_spacing_mm{0, 0};
  double skew_deg = 0;
  std::string source = "scenario scan.faults: calibration_translation_mm, calibration_rotation_deg, pose_delay_ms (offset = -delay)";
};
TrueCalibration TrueCalibrationOf(const RobotConfig& robot, const ScanConfig& scan,
                                  const ProbeConfig& probe);

/// The image grid every simulated scan records (sweep.yaml): probe.image_width_px x
/// probe.image_height_px over probe.aperture_width_mm x probe.depth_mm, so that the synthesizer
/// and the recorded poses agree. Used by the calibration scans here and by the tools' scans.
ScanImageConfig ImageGridOf(const ProbeConfig& probe);

}  // namespace bifurc
