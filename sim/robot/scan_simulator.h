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
#include "sim/robot/scan_scene.h"
#include "sim/robot/ur3e_kinematics.h"

namespace bifurc {

/// One image frame of the sweep (kept or dropped).
struct ScanFrame {
  int frame = 0;              ///< index in the sweep (gaps in the recording where dropped)
  double image_time_s = 0;    ///< simulation time of the image
  double pose_time_s = 0;     ///< time the reported pose was sampled (image time + lag)
  bool dropped = false;       ///< lost: absent from frames.csv and true_poses.csv
  JointVector q_true_rad{};      ///< joint angles at pose_time_s
  JointVector q_measured_rad{};  ///< q_true_rad + encoder noise
  Eigen::Isometry3d X_WP_reported = Eigen::Isometry3d::Identity();  ///< DH FK(q_measured)
  Eigen::Isometry3d X_WI_true = Eigen::Isometry3d::Identity();      ///< at image_time_s
  Eigen::Isometry3d X_WL_true = Eigen::Isometry3d::Identity();      ///< leg at image_time_s
  double contact_force_n = 0;  ///< probe-skin normal force at image_time_s
  double face_depth_mm = 0;    ///< face centre below the (true) skin plane at image_time_s
};

/// A snapshot of the simulation state (for rendering).
struct ScanStateSample {
  double time_s = 0;
  JointVector q_rad{};
  Eigen::Isometry3d X_WL = Eigen::Isometry3d::Identity();
};

/// Run statistics.
struct ScanStats {
  double simulated_time_s = 0;
  long physics_steps = 0;
  double wall_time_s = 0;                 ///< simulation only (excludes the IK plan)
  double max_tracking_error_mm = 0;       ///< face position error during the sweep
  double max_orientation_error_deg = 0;   ///< face orientation error during the sweep
  double mean_contact_force_n = 0;        ///< over the image frames
  std::vector<std::string> warnings;      ///< MuJoCo warnings (non-fatal)
};

/// Output of SimulateScan.
struct ScanResult {
  SweepHeader header;                  ///< sweep.yaml: image grid, assumed X_PI, offset 0
  Eigen::Isometry3d X_PI_true = Eigen::Isometry3d::Identity();  ///< with calibration error
  Eigen::Isometry3d X_WL_nominal = Eigen::Isometry3d::Identity();
  std::vector<ScanFrame> frames;       ///< every image frame, dropped ones flagged
  std::vector<ScanStateSample> states; ///< see ScanOptions::state_rate_hz
  std::string mjcf;                    ///< the simulated scene
  ScanStats stats;
};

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

/// true_poses.csv rows: the true X_WI of the kept frames, in frames.csv format.
std::vector<SweepFrame> TrueImagePoseRows(const ScanResult& result);

/// leg_poses.csv rows: the true X_WL of the kept frames (constant without subject motion).
std::vector<SweepFrame> LegPoseRows(const ScanResult& result);

}  // namespace bifurc
