#pragma once
/// @file
/// The simulated robotic scan (paper section "Experiments"): the UR3e approaches above
/// the start point, descends into skin contact, sweeps at constant speed with the probe normal
/// to the skin and the image plane transverse to the sweep, and lifts off. The motion is real
/// stepped MuJoCo dynamics with position servos, gravity compensation and probe-skin contact;
/// the servo targets come from damped-least-squares differential IK on the transducer-face
/// site (mj_jacSite). Every image frame records the true image-plane pose and the pose the robot
/// reports (DH forward kinematics of the measured joint angles), with the faults of
/// ScanFaultsConfig applied (docs/robot.md#faults).

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "pipeline/core/recorded_sweep.h"
#include "sim/robot/robot_config.h"
#include "sim/robot/scan_result.h"
#include "sim/robot/scan_scene.h"
#include "sim/robot/ur3e_kinematics.h"

namespace bifurc {

/// Extra outputs.
struct ScanOptions {
  double state_rate_hz = 0;  ///< record ScanResult::states at this rate over the whole run (0: no)
  SceneOptions scene;        ///< visual extras (ignored by the dynamics)
  ScanImageConfig image;     ///< the image grid written to sweep.yaml (and used for X_PI)
};

/// Simulates the scan. Randomness (faults) derives from `seed` only.
/// @throws InputError if the UR3e cannot reach a pose of the plan, if the probe leaves skin
///   contact or the tracking error exceeds robot.max_tracking_error_mm during the sweep (the
///   message names the time and the pose), or for inconsistent rates.
/// @throws std::runtime_error for a MuJoCo error or simulation instability.
ScanResult SimulateScan(const RobotConfig& robot, const ScanConfig& scan, uint64_t seed,
                        const ScanOptions& options = {});

/// The recorded sweep (sweep.yaml + frames.csv rows: kept frames, reported X_WP; masks and
/// images empty) for folder `dir`.
RecordedSweep ToRecordedSweep(const ScanResult& result, const std::string& dir);

/// X_PI as it truly is on the robot: the nominal image-in-probe pose with the scan's
/// calibration faults (scan.faults.calibration_*), as SimulateScan images with it.
Eigen::Isometry3d TrueImageInProbe(const RobotConfig& robot, const ScanConfig& scan, const ScanImageConfig& image);

/// true_poses.csv rows: the true X_WI of the kept frames, in frames.csv format.
std::vector<SweepFrame> TrueImagePoseRows(const ScanResult& result);

/// leg_poses.csv rows: the true X_WL of the kept frames (constant without subject motion).
std::vector<SweepFrame> LegPoseRows(const ScanResult& result);

}  // namespace bifurc
