#pragma once
/// @file
/// A simulated freehand tracked calibration recording (docs/calibration.md, "A simulated freehand
/// recording"), the kind PLUS's fCal records: a hand moves the probe along the calibration
/// trajectory (face_path.h, with a little tremor) over the wire phantom; an optical tracker (frame
/// Tracker) reports each image's ProbeToTracker (the probe marker P) and ReferenceToTracker (a
/// marker fixed to the phantom), with noise, a pose delay and occluded frames; the images are the
/// B-mode synthesizer's at the true image poses, with the true pixel spacing and skew (both off the
/// nominal ones by the configured errors). No robot: the probe pose is what the tracker says.
///
/// Frames: T the phantom (tank), Ref the reference marker (X_T_Ref from
/// calibration.freehand.reference_in_phantom), Tracker (tracker_in_phantom), P the probe marker,
/// I the image. PLUS's Phantom-to-Reference registration is X_Ref_T. The truth: X_PI =
/// image_in_marker * X_err(scan.faults.calibration_*), pose_time_offset_s = -pose_delay_ms
/// (the tracker reports, at an image's time t, the probe pose of time t + delay, as the robot's
/// encoders do in calibration_scan.h), spacing = nominal * (1 + error / 100), skew.

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <vector>

#include "pipeline/calibration/image_plane.h"
#include "pipeline/calibration/wires_file.h"
#include "sim/calibration/calibration_config.h"
#include "sim/calibration/wire_calibration_sim.h"
#include "sim/robot/robot_config.h"
#include "sim/ultrasound/ultrasound_config.h"

namespace bifurc {

/// One recording as a PLUS file holds it.
struct FreehandRecording {
  std::vector<cv::Mat> images;                  ///< CV_8UC1, MF orientation
  std::vector<double> times_s;                  ///< image timestamps
  std::vector<Eigen::Matrix4d> probe_to_tracker_mm, reference_to_tracker_mm;
  std::vector<bool> reference_ok;               ///< false: ReferenceToTracker INVALID (occluded)
  std::vector<Eigen::Isometry3d> X_TI_true;     ///< the true image poses in T (tests)
};

/// Everything a simulated freehand calibration produced.
struct FreehandCalibrationSim {
  FreehandRecording calibration, validation;  ///< validation empty unless validation_recording
  WiresFile phantom;                          ///< wires in T; X_WT = Phantom to Reference (X_Ref_T)
  TrueCalibration truth;                      ///< with the true spacing and skew
  ImagePlane true_plane;
  std::array<double, 2> nominal_spacing_mm{0, 0};  ///< what the device set states
  double render_s = 0;
};

/// Simulates both recordings. @throws InputError for a phantom with wires outside N-wires (a PLUS
/// phantom definition holds N-wires only) or without N-wires.
FreehandCalibrationSim SimulateFreehandCalibration(const ScanConfig& scan, const ProbeConfig& probe,
                                                   const UltrasoundConfig& ultrasound,
                                                   const CalibrationSectionConfig& calibration, uint64_t seed);

}  // namespace bifurc
