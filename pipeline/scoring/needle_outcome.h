#pragma once
/// @file
/// The needle's outcome, scored as clinicians score femoral arterial access
/// (../shared/facts/scoring.md, "The needle"; docs/needle.md): success is the needle entering
/// the common femoral artery between its bifurcation (the carina) and its cranial limit (the
/// inguinal ligament in a human; the end of the experts' range in a pig or phantom), without
/// crossing the vein or another vessel on the way, with the tip inside the lumen (not through
/// its back wall). Values in, values out: the crossings of the needle with the anatomy come from
/// whoever traced it (the phantom's meshes in a run, analytic tubes in the tests).

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace bifurc {

/// One surface of the anatomy along the needle's axis (or within its radius of it).
struct NeedleCrossing {
  double s_m = 0;  ///< along the needle from its skin entry (m)
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  enum class Kind { kLumen, kBone } kind = Kind::kLumen;
  int vessel_id = 0;    ///< the phantom's id (lumens)
  int tree = -1;        ///< the lumen's tree: an entering and the next leaving crossing of one tree bound a lumen
  std::string vessel;   ///< its name ("CFA", "CFV", ...); "femoral_head" for bone
  bool artery = false;  ///< an arterial lumen
  bool entering = true; ///< the axis passes from outside to inside
  bool graze = false;   ///< not crossed by the axis: the shaft's surface cuts the lumen's
};

/// A centreline as a polyline (W), first point at the cranial end for the parent artery, at the
/// junction for a branch.
struct NeedleCentreline {
  std::string vessel;
  std::vector<Eigen::Vector3d> points_W;
};

/// What the outcome is judged against (true, W).
struct NeedleTruth {
  NeedleCentreline parent;                 ///< the target's parent artery (CFA)
  std::vector<NeedleCentreline> branches;  ///< its branches (SFA, PFA) from the junction on
  Eigen::Vector3d carina_W = Eigen::Vector3d::Zero();
  /// Arc length of the carina's projection along the parent, from its cranial end (m).
  double carina_arc_m = 0;
  /// How far cranial of the carina the safe segment ends (m), and what ends it: "ligament"
  /// (human), "range" (pig, phantom: the far end of the experts' range), "vessel_end".
  double cranial_limit_m = 0.05;
  std::string cranial_limit;
  /// The femoral head (a sphere) beneath the artery, when the anatomy has one.
  bool has_femoral_head = false;
  Eigen::Vector3d head_centre_W = Eigen::Vector3d::Zero();
  double head_radius_m = 0;
  Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();  ///< out of the skin
};

/// How the tissue yields before a wall is punctured (needle.*_tenting_mm).
struct NeedleTenting {
  double artery_m = 1e-3;
  double vein_m = 3e-3;
};

/// The robot at the insertion pose (robot sweeps; tools/runner's needle stage fills it from
/// sim/robot/insertion_reach.h): whether the UR3e reaches the commanded flange pose within its
/// joint limits, the error of the pose it reaches and what of the arm or the needle guide touches
/// the leg or the table there (the probe's lens on the skin is expected and is not listed).
struct InsertionReachResult {
  bool checked = false;      ///< false for straight sweeps (no robot) and needles not planned
  bool reachable = false;    ///< the IK converged (0.1 mm, 0.1 deg) within the joint limits
  double position_error_mm = 0, orientation_error_deg = 0;  ///< of the flange pose reached
  std::vector<std::string> contacts;         ///< "robot_geom/leg_geom" pairs in contact
  std::vector<std::string> joints_at_limit;  ///< joints the solution holds at a limit
  bool probe_on_skin = false;                ///< the probe's lens touches the skin there
  std::array<double, 6> q_rad{};             ///< the joint angles reached
};

/// The outcome of one needle.
struct NeedleOutcome {
  bool sent = false;
  std::string not_sent;
  Eigen::Vector3d entry_W = Eigen::Vector3d::Zero();  ///< skin entry (true)
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitZ();
  double advance_m = 0;  ///< executed (after the depth error, overshoot and a bone stop)
  Eigen::Vector3d tip_W = Eigen::Vector3d::Zero();
  bool hit_bone = false;  ///< the tip stopped on bone before its planned advance
  /// Every lumen punctured up to the tip, in order (vessel names), and those only grazed.
  std::vector<std::string> lumens_entered;
  std::vector<std::string> grazed;
  bool artery_punctured = false;
  std::string punctured_artery;  ///< the first artery punctured
  Eigen::Vector3d puncture_W = Eigen::Vector3d::Zero();  ///< its anterior wall where the needle entered
  /// Signed distance along the parent artery from the carina to the puncture (m): positive
  /// cranial; negative in a branch (a low stick). NaN without an arterial puncture.
  double puncture_to_carina_m = 0;
  /// Signed distance from the safe segment's cranial limit (m): positive above it (a high stick).
  double puncture_to_cranial_limit_m = 0;
  /// The safe segment's cranial limit judged against (NeedleTruth's, copied).
  std::string cranial_limit;
  double cranial_limit_m = 0;
  std::optional<bool> over_femoral_head;  ///< none without a femoral head or a puncture
  bool tip_in_lumen = false;         ///< the tip lies in the punctured artery's lumen
  bool back_wall_crossed = false;    ///< the tip passed through the artery's back wall
  double back_wall_overshoot_m = 0;  ///< how far beyond it
  bool vein_crossed = false;         ///< a vein punctured or grazed before the tip
  bool other_vessel_crossed = false; ///< another vessel (not the target artery) entered first
  // The clinicians' classes (docs/needle.md).
  bool cannulation_success = false;
  bool low_stick = false;
  bool high_stick = false;
  bool needle_miss = false;
  InsertionReachResult robot;  ///< robot sweeps: the arm at the insertion pose (also when not sent)
};

/// The outcome of a needle entering at `entry_W` along `direction_W` (unit) and advanced by
/// `advance_m`, given every crossing of its line with the anatomy (sorted by s, as far as the
/// anatomy goes beyond the tip, so that the back wall is known). Tenting: a wall is punctured
/// once the tip is its tenting depth past it; a lumen shorter than that along the needle is
/// pressed flat and transfixed.
NeedleOutcome ClassifyNeedle(const Eigen::Vector3d& entry_W, const Eigen::Vector3d& direction_W, double advance_m,
                             const std::vector<NeedleCrossing>& crossings, const NeedleTruth& truth,
                             const NeedleTenting& tenting);

/// Arc length (m) along `points` of the point nearest `p`, and the distance to it.
double ArcOfNearest(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& p, double* distance_m = nullptr);

}  // namespace bifurc
