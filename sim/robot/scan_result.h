#pragma once
/// @file
/// What a simulated robot sweep produces, as plain values: every image frame with its true and
/// reported poses, state samples for rendering, run statistics (SimulateScan,
/// scan_simulator.h, and the calibration trajectory, sim/calibration/calibration_scan.h).

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "pipeline/core/recorded_sweep.h"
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

}  // namespace bifurc
