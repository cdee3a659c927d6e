#pragma once
/// @file
/// The MuJoCo scene of the simulated scan, as MJCF text generated from the config: a UR3e
/// (hand-written from Universal Robots' kinematic data, in the Menagerie style of nested links
/// with joints about y and z), a linear probe on the flange, the leg (a mocap box whose top face
/// is the skin plane z_L = 0) and the table. Also the fixed frames of the setup (docs/robot.md):
///
///  - W: the robot base frame (= the UR DH base frame, base rotation identity).
///  - F: the flange (DH frame 6, "tool0"). The recorded probe frame P is F.
///  - S: the transducer-face site: origin at the centre of the face, x_S lateral across the
///    aperture (= x_F), y_S into the tissue (= z_F), z_S elevation (= -y_F).
///  - I: the image frame: axes of S, origin at the centre of pixel (0, 0), i.e. shifted by
///    -(width_px - 1) / 2 * lateral spacing along x_S (sweep.yaml, pipeline/core/recorded_sweep.h).
///  - L: the phantom frame (docs/frames.md), placed by robot.leg.

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "sim/robot/robot_config.h"

namespace bifurc {

/// A visual-only triangle mesh attached to the leg, in frame L (metres): e.g. a vessel tree.
struct LegVisualMesh {
  std::string name;                          ///< unique, [A-Za-z0-9_]
  std::vector<Eigen::Vector3d> vertices_L_m;
  std::vector<std::array<int, 3>> faces;
  std::array<double, 4> rgba{0.8, 0.1, 0.1, 1};
};

/// A capsule rigidly attached to the flange, in frame F (metres): the needle guide beside the
/// probe (sim/robot/insertion_reach.h).
struct FlangeCapsule {
  std::string name;  ///< unique, [A-Za-z0-9_]
  Eigen::Vector3d from_F = Eigen::Vector3d::Zero(), to_F = Eigen::Vector3d::Zero();
  double radius_m = 0.004;
};

/// What besides the config shapes the scene.
struct SceneOptions {
  std::vector<LegVisualMesh> leg_meshes;  ///< drawn inside the leg (never collide)
  double leg_alpha = 1.0;                 ///< opacity of the leg box
  int offscreen_width_px = 640;           ///< upper bound of offscreen renders
  int offscreen_height_px = 480;
  std::vector<FlangeCapsule> flange_capsules;  ///< massless, on the flange (collide as the arm does)
  /// Every robot geom (links, probe, flange capsules) collides with the leg and the table
  /// (contype 2 against conaffinity 2), not only the probe's lens with the leg. The sweeps leave
  /// it off (their dynamics and scene.xml unchanged); the insertion check turns it on to find
  /// the arm's contacts.
  bool robot_collides_with_leg = false;
};

/// Names of the model's elements the simulator and renderer look up.
namespace scene_names {
inline constexpr const char* kFlangeSite = "flange";
inline constexpr const char* kFaceSite = "probe_face";
inline constexpr const char* kLensGeom = "probe_lens";
inline constexpr const char* kLegBody = "leg";
inline constexpr const char* kLegGeom = "leg_skin";
inline constexpr const char* kTableGeom = "table_top";
inline constexpr std::array<const char*, 6> kJoints = {"shoulder_pan", "shoulder_lift", "elbow",
                                                       "wrist_1", "wrist_2", "wrist_3"};
}  // namespace scene_names

/// Geom groups: 0 environment (table, floor), 1 robot and probe, 2 leg, 3 leg meshes.
inline constexpr int kRobotGeomGroup = 1;

/// The MJCF text of the scene. Throws nothing for a validated config.
std::string BuildScanSceneMjcf(const RobotConfig& robot, const SceneOptions& options = {});

/// X_WL: pose of phantom frame L in the robot base W, from robot.leg (metres).
Eigen::Isometry3d LegPoseInBase(const LegConfig& leg);

/// X_FS: the transducer-face site in the flange frame.
Eigen::Isometry3d FaceSiteInFlange(const ProbeBodyConfig& probe);

/// X_PI as assumed (and written to sweep.yaml): the image frame in the probe frame P = F.
Eigen::Isometry3d NominalImageInProbe(const ProbeBodyConfig& probe, const ScanImageConfig& image);

}  // namespace bifurc
