#pragma once
/// @file
/// The needle plan (docs/needle.md), made as the robot would make it: in the frame it believes
/// (the sweep's reported poses and assumed calibration, BIFURC's insertion point), from the
/// segmentation of images it takes at the site. Nothing here knows the truth, so the plan is
/// the same on a real robot; what happens to the needle is scored in
/// pipeline/scoring/needle_outcome.h.
///
///  1. The bifurcation: of BIFURC's, the one `needle.choose` names (most track pairs, the first,
///     or the most lateral); the robot acts on its insertion point p (none: the needle is not sent).
///  2. The site: the probe takes the orientation of the sweep frame nearest p, moved along the
///     image plane's normal so that p lies in the plane and laterally so that p is on the
///     image's centre column; it images there (site image 1).
///  3. The artery: in the site image's segmentation, the connected region nearest p's pixel (p is
///     on the parent artery's track); with `needle.site_vessel: lateral`, a vessel beside that
///     region on the lateral side instead, when there is one (the artery lies lateral of the
///     vein, so a site BIFURC put on the vein moves to the artery). The probe moves laterally to
///     centre it and images again
///     (site image 2, the insertion pose); there the artery's centroid and anterior wall are
///     measured on the centre column.
///  4. The needle: the target T (the centroid, or the anterior wall plus a margin); the needle
///     line through T at `needle.guide_angle_deg` to the skin (the plane of the probe face), out
///     of plane in the plane of the beam and the elevation axis, entering caudal of T
///     (retrograde) or cranial (antegrade), or in plane from the image's right side; the entry E
///     where it meets the skin; the planned advance |T - E| plus `needle.overshoot_mm`.
/// Frames: W is the robot's base frame (the sweep's), I the image frame (x_I lateral to the
/// right, y_I down the beam, origin at the centre of pixel (0, 0) on the probe face).

#include <Eigen/Geometry>
#include <functional>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/method/bifurcation.h"
#include "pipeline/needle/needle_config.h"

namespace bifurc {

/// The image grid of the site images (the sweep's).
struct SiteImageGrid {
  int width_px = 256;
  int height_px = 256;
  double pixel_x_m = 0.15e-3;  ///< lateral spacing
  double pixel_y_m = 0.195e-3; ///< axial spacing
};

/// What the robot knows besides BIFURC's result.
struct NeedlePlanInput {
  std::vector<Bifurcation> bifurcations;  ///< BIFURC's (or another method's), in W believed
  /// Image-plane poses X_WI the robot believes for the sweep's frames (reported X_WP * assumed X_PI).
  std::vector<Eigen::Isometry3d> X_WI_sweep;
  SiteImageGrid grid;
  /// The caudal direction of the leg in W, as the robot knows the patient's placement (unit).
  Eigen::Vector3d caudal_W = Eigen::Vector3d::UnitY();
  /// The leg's lateral direction in W, as the robot knows which leg it scans (unit).
  Eigen::Vector3d lateral_W = Eigen::Vector3d::UnitX();
  /// The binary segmentation (CV_8UC1, non-zero vessel, grid size) of the image the probe takes
  /// when the robot puts the image plane where it believes X_WI is. Called twice.
  std::function<cv::Mat(const Eigen::Isometry3d& X_WI_believed)> site_image;
};

/// The plan, in W as the robot believes it.
struct NeedlePlan {
  bool sent = false;           ///< false: no bifurcation, no insertion point, or no artery found
  std::string not_sent;        ///< why, when not sent
  int bifurcation = -1;        ///< index into NeedlePlanInput::bifurcations
  Eigen::Vector3d insertion_W = Eigen::Vector3d::Zero();  ///< the insertion point acted on
  Eigen::Isometry3d X_WI_first = Eigen::Isometry3d::Identity();  ///< site image 1
  Eigen::Isometry3d X_WI_site = Eigen::Isometry3d::Identity();   ///< site image 2: the insertion pose
  Eigen::Vector2d artery_px = Eigen::Vector2d::Zero();  ///< centroid (u, v) in site image 2
  double anterior_wall_px = 0;  ///< v of the artery's first pixel down the centre column
  double artery_area_px = 0;
  /// site_vessel lateral took a vessel beside the region at the insertion point, this far
  /// laterally of it (mm between centroids in site image 1); 0: the region itself.
  double moved_lateral_mm = 0;
  Eigen::Vector3d target_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d entry_W = Eigen::Vector3d::Zero();      ///< where the needle meets the skin
  Eigen::Vector3d direction_W = Eigen::Vector3d::UnitZ(); ///< unit, into the tissue
  double target_depth_m = 0;   ///< T below the skin (along the beam)
  double advance_m = 0;        ///< planned |T - E| + overshoot
};

/// The bifurcation `choice` names among those with an insertion point, or -1 (`lateral_W`: the
/// leg's lateral direction, for NeedleChoice::kLateral).
int ChooseBifurcation(const std::vector<Bifurcation>& bifurcations, NeedleChoice choice,
                      const Eigen::Vector3d& lateral_W = Eigen::Vector3d::UnitX());

/// The artery region of a site segmentation: the connected region (8-connected) containing
/// pixel `near_px`, or else the nearest to it within `max_distance_px`; its centroid, area and
/// the first pixel of it down column `column_px` (its anterior wall there). False when none.
bool FindArteryRegion(const cv::Mat& mask, const Eigen::Vector2d& near_px, double max_distance_px, double column_px,
                      Eigen::Vector2d* centroid_px, double* area_px, double* anterior_wall_px);

/// The region of a site segmentation the lateral rule takes instead of the one whose centroid is
/// `region_px` (area `area_px`): of the other 8-connected regions with at least a third of its
/// area whose centroid lies on the lateral side (`lateral_sign` +1: toward +u, -1: toward -u)
/// within `search_px` laterally and `search_px / 2` in depth (pixels of the lateral spacing; the
/// axial scaled by `axial_over_lateral`), the nearest laterally. False when there is none.
bool FindLateralVessel(const cv::Mat& mask, const Eigen::Vector2d& region_px, double area_px, int lateral_sign,
                       double search_px, double axial_over_lateral, Eigen::Vector2d* centroid_px);

/// The plan (see the file comment). Throws nothing for a validated config; a missing artery
/// is a plan that is not sent.
NeedlePlan PlanNeedle(const NeedlePlanInput& input, const NeedleConfig& config);

/// The needle's line for target T in an image frame: the unit direction into the tissue and the
/// entry point on the skin (y_I = 0), from the approach, direction, angle and the caudal
/// direction in that frame (caudal_I, unit). Used by the plan and by the tests.
void NeedleLineInImage(const Eigen::Vector3d& target_I, const Eigen::Vector3d& caudal_I, const NeedleConfig& config,
                       Eigen::Vector3d* direction_I, Eigen::Vector3d* entry_I);

}  // namespace bifurc
