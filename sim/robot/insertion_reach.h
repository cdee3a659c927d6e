#pragma once
/// @file
/// The UR3e at the needle's insertion pose (docs/needle.md, "The robot at the insertion"): after
/// a robot sweep the arm stands the probe on the skin at the insertion pose the needle plan
/// commands and holds the needle on its planned line with a guide on the flange. In the sweep's
/// MuJoCo scene (BuildScanSceneMjcf, with the guide as a capsule on the flange and every robot
/// geom colliding with the leg and the table), kinematic damped-least-squares IK on the flange
/// site from the sweep's last state, clamped to the joint limits, says whether the pose is
/// reachable, which pose is reached and which robot geoms touch the leg or the table there.
///
/// Frames as in scan_scene.h: W the robot base, F the flange, L the leg.

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "sim/robot/robot_config.h"
#include "sim/robot/scan_scene.h"
#include "sim/robot/ur3e_kinematics.h"

namespace bifurc {

/// The needle guide: a capsule on the needle's line, rigidly on the flange beside the probe,
/// from `standoff_m` above the planned skin entry (along the line, out of the tissue) for
/// `length_m` further back towards the flange.
struct NeedleGuideGeometry {
  double standoff_m = 0.020;
  double length_m = 0.060;
  double radius_m = 0.004;
};

/// A pose counts as reached when the IK's flange residual is below these.
inline constexpr double kReachPositionToleranceM = 0.1e-3;
inline constexpr double kReachOrientationToleranceRad = 0.1 * 3.14159265358979323846 / 180;

/// What the check is given.
struct InsertionReachInput {
  Eigen::Isometry3d X_WF_commanded = Eigen::Isometry3d::Identity();  ///< the insertion pose (flange)
  Eigen::Isometry3d X_WL = Eigen::Isometry3d::Identity();  ///< the leg at the insertion (mocap)
  /// The planned needle line in W (the frame of X_WF_commanded): skin entry and unit direction
  /// into the tissue. The guide is placed on it in F at the commanded pose.
  Eigen::Vector3d entry_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction_W = -Eigen::Vector3d::UnitZ();
  NeedleGuideGeometry guide;
  /// How the arm came from home: IK from the home joints through these flange poses in order
  /// gives the start of the insertion IK. The sweep's first and last reported poses follow the
  /// sweep's own branch (its controller moves continuously from the IK of its first pose, the
  /// face's orientation constant), so the start is the sweep's last state. Empty: from home.
  std::vector<Eigen::Isometry3d> X_WF_path;
  /// Planning limits (rad, symmetric per joint); none: the UR3e's (ur3e_kinematics.h).
  std::optional<std::array<double, 6>> joint_limit_rad;
};

/// A robot geom touching the leg or the table (other than the probe's lens on the skin).
struct InsertionContact {
  std::string robot_geom;  ///< e.g. "needle_guide", "wrist_2_link", "probe_housing"
  std::string other_geom;  ///< "leg_skin" or "table_top"
  double depth_m = 0;      ///< deepest penetration among its contact points
};

/// The result.
struct InsertionReach {
  bool converged = false;   ///< the residual is within kReach*Tolerance*
  bool reachable = false;   ///< converged, the joints within their limits
  double position_error_m = 0, orientation_error_rad = 0;  ///< reached flange pose vs commanded
  JointVector q_rad{};                      ///< the joint angles reached
  JointVector q_start_rad{};                ///< where the IK started
  std::vector<std::string> joints_at_limit; ///< joints the solution holds at a limit
  Eigen::Isometry3d X_WF_reached = Eigen::Isometry3d::Identity();  ///< MuJoCo's flange site at q_rad
  bool probe_on_skin = false;               ///< the lens touches the leg (expected; not a contact)
  double probe_skin_depth_m = 0;            ///< its deepest penetration
  std::vector<InsertionContact> contacts;   ///< every other robot-leg/table contact at q_rad
};

/// The flange capsule of the guide for the planned line, in F at the commanded pose (its name is
/// "needle_guide"): from `standoff_m` to `standoff_m + length_m` back along the line from the
/// entry.
FlangeCapsule NeedleGuideCapsule(const InsertionReachInput& in);

/// The check (see the file comment). Seeds: the end of X_WF_path and, when that does not reach,
/// home; the better is kept. Throws std::runtime_error on a MuJoCo error only.
InsertionReach ReachInsertionPose(const RobotConfig& robot, const InsertionReachInput& in);

}  // namespace bifurc
