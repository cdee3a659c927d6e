#pragma once
/// @file
/// The robot's calibration scan over the wire phantom (docs/calibration.md#trajectory): the
/// UR3e of the scenario moves from home to above the tank's start point (joint space),
/// descends into the water, and follows the trajectory's segments with the transducer face,
/// each segment a smooth (quintic rest-to-rest) or linear (constant velocity) move of the face
/// centre and orientation. The motion is stepped MuJoCo dynamics with the same servo,
/// gravity compensation and differential IK as the anatomy scan (scan_simulator.h); the probe
/// touches nothing (the tank floor is the scene's box, far below).
///
/// Images are taken at scan.frame_rate_hz during segments with `record: true`. The recording
/// carries the same faults as an anatomy scan of the scenario (scan.faults): calibration error
/// (true X_PI), pose delay and jitter, encoder noise, dropped frames, each from the same random
/// stream; subject motion does not apply to the tank and is ignored.

#include <cstdint>

#include "sim/calibration/calibration_config.h"
#include "sim/robot/scan_simulator.h"

namespace bifurc {

/// Simulates the calibration scan. The result's X_WL_nominal and frames' X_WL_true are the tank
/// pose X_WT; header, frames and faults are as SimulateScan's.
/// @throws InputError if the UR3e cannot reach a pose of the trajectory (naming the segment and
///   the pose in W and T), if the tracking error exceeds robot.max_tracking_error_mm, or for
///   rates that do not divide.
/// @throws std::runtime_error for a MuJoCo error or simulation instability.
ScanResult SimulateCalibrationScan(const RobotConfig& robot,
                                   const CalibrationSectionConfig& calibration,
                                   const ScanConfig& scan, uint64_t seed,
                                   const ScanOptions& options = {});

}  // namespace bifurc
