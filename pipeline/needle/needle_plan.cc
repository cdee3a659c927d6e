#include "pipeline/needle/needle_plan.h"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "pipeline/core/check.h"

namespace bifurc {

double NeedleOuterDiameterM(int gauge) {
  // ISO 9626:2016 nominal outer diameters (regular wall), mm.
  static const double kOd[] = {2.108, 1.829, 1.651, 1.473, 1.270, 1.067, 0.908,
                               0.819, 0.718, 0.641, 0.566, 0.515, 0.464, 0.413};
  if (gauge < 14 || gauge > 27) return 0;
  return kOd[gauge - 14] * 1e-3;
}

void NeedleConfig::Validate() const {
  if (NeedleOuterDiameterM(gauge) <= 0) throw ValidationError("gauge", "no such needle gauge (14 to 27 G)", gauge);
}

int ChooseBifurcation(const std::vector<Bifurcation>& bifurcations, NeedleChoice choice,
                      const Eigen::Vector3d& lateral_W) {
  int best = -1;
  auto lateral = [&](size_t i) { return bifurcations[i].insertion->point.p_W.dot(lateral_W); };
  for (size_t i = 0; i < bifurcations.size(); ++i) {
    if (!bifurcations[i].insertion) continue;
    if (best < 0) best = static_cast<int>(i);
    if (choice == NeedleChoice::kFirst) break;
    const bool better = choice == NeedleChoice::kLateral
                            ? lateral(i) > lateral(best)
                            : bifurcations[i].pair_count > bifurcations[best].pair_count;
    if (better) best = static_cast<int>(i);
  }
  return best;
}

bool FindLateralVessel(const cv::Mat& mask, const Eigen::Vector2d& region_px, double area_px, int lateral_sign,
                       double search_px, double axial_over_lateral, Eigen::Vector2d* centroid_px) {
  BIFURC_CHECK(mask.type() == CV_8UC1);
  cv::Mat binary = mask > 0, labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S);
  double best = std::numeric_limits<double>::infinity();
  for (int r = 1; r < n; ++r) {
    const Eigen::Vector2d c(centroids.at<double>(r, 0), centroids.at<double>(r, 1));
    const double beside = lateral_sign * (c.x() - region_px.x());
    const double depth = std::abs(c.y() - region_px.y()) * axial_over_lateral;
    if (stats.at<int>(r, cv::CC_STAT_AREA) * 3 < area_px || beside <= 0.5 || beside > search_px ||
        depth > 0.5 * search_px)
      continue;
    if (beside < best) best = beside, *centroid_px = c;
  }
  return std::isfinite(best);
}

bool FindArteryRegion(const cv::Mat& mask, const Eigen::Vector2d& near_px, double max_distance_px, double column_px,
                      Eigen::Vector2d* centroid_px, double* area_px, double* anterior_wall_px) {
  BIFURC_CHECK(mask.type() == CV_8UC1);
  cv::Mat binary = mask > 0, labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S);
  // The region holding the point, else the one whose nearest pixel is closest to it.
  const int u0 = static_cast<int>(std::lround(near_px.x())), v0 = static_cast<int>(std::lround(near_px.y()));
  int region = 0;
  if (u0 >= 0 && v0 >= 0 && u0 < labels.cols && v0 < labels.rows) region = labels.at<int>(v0, u0);
  if (region == 0) {
    double best = max_distance_px * max_distance_px;
    for (int v = 0; v < labels.rows; ++v)
      for (int u = 0; u < labels.cols; ++u) {
        const int l = labels.at<int>(v, u);
        if (l == 0) continue;
        const double d2 = (u - near_px.x()) * (u - near_px.x()) + (v - near_px.y()) * (v - near_px.y());
        if (d2 <= best) best = d2, region = l;
      }
  }
  if (region <= 0 || region >= n) return false;
  *centroid_px = {centroids.at<double>(region, 0), centroids.at<double>(region, 1)};
  *area_px = stats.at<int>(region, cv::CC_STAT_AREA);
  // The anterior wall: the region's first pixel down the column; a column that misses the region
  // falls back to its topmost pixel.
  const int c = std::clamp(static_cast<int>(std::lround(column_px)), 0, labels.cols - 1);
  *anterior_wall_px = stats.at<int>(region, cv::CC_STAT_TOP);
  for (int v = 0; v < labels.rows; ++v)
    if (labels.at<int>(v, c) == region) {
      *anterior_wall_px = v;
      break;
    }
  return true;
}

void NeedleLineInImage(const Eigen::Vector3d& target_I, const Eigen::Vector3d& caudal_I, const NeedleConfig& config,
                       Eigen::Vector3d* direction_I, Eigen::Vector3d* entry_I) {
  const double a = config.guide_angle_deg * M_PI / 180;
  const Eigen::Vector3d down = Eigen::Vector3d::UnitY();
  Eigen::Vector3d back;  // the horizontal way the needle comes from (from the entry toward T: -back)
  if (config.approach == NeedleApproach::kInPlane) {
    back = Eigen::Vector3d::UnitX();  // enters on the image's right
  } else {
    // Out of plane, along the elevation axis z_I: toward the caudal side for a retrograde needle.
    const double s = caudal_I.z();
    back = Eigen::Vector3d(0, 0, s < 0 ? -1 : 1);
    if (config.direction == NeedleDirection::kAntegrade) back = -back;
  }
  *direction_I = (-std::cos(a) * back + std::sin(a) * down).normalized();
  // The entry: where the line through T meets the skin plane y_I = 0.
  const double s = target_I.y() / direction_I->y();
  *entry_I = target_I - s * *direction_I;
}

namespace {

// The image pose with the orientation of `X` moved within its plane's frame by (dx, 0, dz).
Eigen::Isometry3d Shifted(const Eigen::Isometry3d& X, double dx, double dz) {
  Eigen::Isometry3d out = X;
  out.translation() += X.linear() * Eigen::Vector3d(dx, 0, dz);
  return out;
}

}  // namespace

NeedlePlan PlanNeedle(const NeedlePlanInput& in, const NeedleConfig& config) {
  NeedlePlan plan;
  plan.bifurcation = ChooseBifurcation(in.bifurcations, config.choose, in.lateral_W);
  if (plan.bifurcation < 0) {
    plan.not_sent = in.bifurcations.empty() ? "no bifurcation was found" : "no bifurcation has an insertion point";
    return plan;
  }
  if (in.X_WI_sweep.empty()) {
    plan.not_sent = "the sweep has no frame";
    return plan;
  }
  const Bifurcation& b = in.bifurcations[plan.bifurcation];
  plan.insertion_W = b.insertion->point.p_W;
  // The sweep frame whose plane is nearest the insertion point gives the probe's orientation.
  size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < in.X_WI_sweep.size(); ++k) {
    const double d = std::abs((in.X_WI_sweep[k].inverse() * plan.insertion_W).z());
    if (d < best) best = d, nearest = k;
  }
  const SiteImageGrid& g = in.grid;
  const double u_centre = 0.5 * (g.width_px - 1);
  const double x_centre = u_centre * g.pixel_x_m;
  // Site image 1: the insertion point in the plane, on the centre column.
  const Eigen::Vector3d p_I = in.X_WI_sweep[nearest].inverse() * plan.insertion_W;
  plan.X_WI_first = Shifted(in.X_WI_sweep[nearest], p_I.x() - x_centre, p_I.z());
  const cv::Mat first = in.site_image(plan.X_WI_first);
  const Eigen::Vector3d p1 = plan.X_WI_first.inverse() * plan.insertion_W;
  const double max_px = 6e-3 / g.pixel_x_m;  // the artery lies within 6 mm of its track point
  Eigen::Vector2d c1;
  double area = 0, wall = 0;
  if (!FindArteryRegion(first, {p1.x() / g.pixel_x_m, p1.y() / g.pixel_y_m}, max_px, u_centre, &c1, &area, &wall)) {
    plan.not_sent = "no vessel within 6 mm of the insertion point in the site image";
    return plan;
  }
  if (config.site_vessel == NeedleSiteVessel::kLateral) {
    const int side = (plan.X_WI_first.linear().transpose() * in.lateral_W).x() >= 0 ? 1 : -1;
    Eigen::Vector2d beside;
    if (FindLateralVessel(first, c1, area, side, config.lateral_search_mm * 1e-3 / g.pixel_x_m,
                          g.pixel_y_m / g.pixel_x_m, &beside)) {
      plan.moved_lateral_mm = std::abs(beside.x() - c1.x()) * g.pixel_x_m * 1e3;
      c1 = beside;
    }
  }
  // Site image 2: the artery centred laterally; its centroid and anterior wall measured there.
  plan.X_WI_site = Shifted(plan.X_WI_first, (c1.x() - u_centre) * g.pixel_x_m, 0);
  const cv::Mat second = in.site_image(plan.X_WI_site);
  Eigen::Vector2d c2;
  if (!FindArteryRegion(second, {u_centre, c1.y()}, max_px, u_centre, &c2, &area, &wall)) {
    plan.not_sent = "the artery left the site image when it was centred";
    return plan;
  }
  plan.artery_px = c2;
  plan.artery_area_px = area;
  plan.anterior_wall_px = wall;
  // The target and the needle's line.
  const double v_target = config.target == NeedleTarget::kCentre
                              ? c2.y()
                              : wall + config.anterior_wall_margin_mm * 1e-3 / g.pixel_y_m;
  const Eigen::Vector3d target_I(c2.x() * g.pixel_x_m, v_target * g.pixel_y_m, 0);
  const Eigen::Matrix3d R = plan.X_WI_site.linear();
  Eigen::Vector3d d_I, e_I;
  NeedleLineInImage(target_I, R.transpose() * in.caudal_W, config, &d_I, &e_I);
  plan.target_W = plan.X_WI_site * target_I;
  plan.entry_W = plan.X_WI_site * e_I;
  plan.direction_W = R * d_I;
  plan.target_depth_m = target_I.y();
  plan.advance_m = (target_I - e_I).norm() + config.overshoot_mm * 1e-3;
  plan.sent = true;
  return plan;
}

}  // namespace bifurc
