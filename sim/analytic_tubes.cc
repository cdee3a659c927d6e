#include "sim/analytic_tubes.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "pipeline/check.h"
#include "pipeline/image_io.h"
#include "pipeline/pose.h"

namespace bifurc {

namespace fs = std::filesystem;

bool Tube::Contains(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d axis = b_W - a_W;
  const double len2 = axis.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - a_W).dot(axis) / len2, 0.0, 1.0) : 0.0;
  const Eigen::Vector3d d = p - (a_W + s * axis);
  const Eigen::Vector3d u = len2 > 0 ? Eigen::Vector3d(axis / std::sqrt(len2)) : Eigen::Vector3d::UnitY();
  // Lateral and depth directions normal to the axis.
  const Eigen::Vector3d e1 = (lateral_W - lateral_W.dot(u) * u).normalized();
  const Eigen::Vector3d e2 = u.cross(e1);
  const double x = d.dot(e1) / radius_lateral_m;
  const double y = d.dot(e2) / radius_depth_m;
  const double z = d.dot(u) / std::min(radius_lateral_m, radius_depth_m);
  return x * x + y * y + z * z < 1.0;
}

AnalyticSweep MakeAnalyticSweep(const std::vector<Tube>& tubes, const AnalyticSweepSpec& spec) {
  BIFURC_CHECK(spec.frames > 0 && spec.fps > 0 && spec.width_px > 0 && spec.height_px > 0);
  AnalyticSweep out;
  SweepHeader& h = out.sweep.header;
  h.image_width_px = spec.width_px;
  h.image_height_px = spec.height_px;
  const double sx_mm = spec.aperture_mm / spec.width_px, sy_mm = spec.depth_mm / spec.height_px;
  h.pixel_spacing_mm = {sx_mm, sy_mm};
  // Probe frame P: origin at the transducer-face centre, x_P lateral, y_P into the tissue,
  // z_P along the sweep (elevation). Image frame I: same axes, origin at the centre of the
  // top-left pixel, i.e. half the field of view to the left of the face centre.
  const Eigen::Isometry3d X_PI =
      MakePose(Eigen::Vector3d(-0.5 * (spec.width_px - 1) * sx_mm * 1e-3, 0, 0),
               Eigen::Quaterniond::Identity());
  h.X_PI = CalibrationConfig::FromPose(X_PI);
  h.pose_time_offset_s = spec.pose_time_offset_s;

  // R_WP: x_P -> +x_W, y_P -> -z_W (down into the leg), z_P -> +y_W (sweep), then the tilt
  // about the sweep axis.
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d::UnitX();
  R.col(1) = -Eigen::Vector3d::UnitZ();
  R.col(2) = Eigen::Vector3d::UnitY();
  const Eigen::Matrix3d R_WP =
      Eigen::AngleAxisd(spec.tilt_deg * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix() * R;
  auto pose_at = [&](double t_pose) {
    const double y = (spec.start_y_mm + spec.speed_mm_s * t_pose) * 1e-3;
    return MakePose(Eigen::Vector3d(spec.probe_x_mm * 1e-3, y, 0), Eigen::Quaterniond(R_WP));
  };

  for (int i = 0; i < spec.frames; ++i) {
    const double t = i / spec.fps;
    SweepFrame f;
    f.frame = i;
    f.time_s = t;
    f.X_WP = pose_at(t);
    char name[32];
    std::snprintf(name, sizeof(name), "masks/%04d.png", i);
    f.mask = name;
    out.sweep.frames.push_back(f);

    const Eigen::Isometry3d X_WI = pose_at(t + spec.pose_time_offset_s) * X_PI;
    out.X_WI.push_back(X_WI);
    cv::Mat mask = cv::Mat::zeros(spec.height_px, spec.width_px, CV_16U);
    const bool blank =
        std::find(spec.empty_frames.begin(), spec.empty_frames.end(), i) != spec.empty_frames.end();
    if (!blank) {
      const Eigen::Vector3d ex = X_WI.linear().col(0) * sx_mm * 1e-3;
      const Eigen::Vector3d ey = X_WI.linear().col(1) * sy_mm * 1e-3;
      for (int v = 0; v < spec.height_px; ++v) {
        uint16_t* row = mask.ptr<uint16_t>(v);
        for (int u = 0; u < spec.width_px; ++u) {
          const Eigen::Vector3d p = X_WI.translation() + u * ex + v * ey;
          for (const Tube& tube : tubes) {
            if (tube.Contains(p)) {
              row[u] = static_cast<uint16_t>(tube.label);
              break;
            }
          }
        }
      }
    }
    out.masks.push_back(mask);
  }
  return out;
}

void WriteAnalyticSweep(const std::string& dir, const AnalyticSweep& s) {
  fs::create_directories(fs::path(dir) / "masks");
  for (size_t i = 0; i < s.masks.size(); ++i) {
    const std::string path = (fs::path(dir) / s.sweep.frames[i].mask).string();
    WritePng(path, s.masks[i]);
  }
  WriteSweep(dir, s.sweep);
}

std::vector<Tube> MakeY(const YSpec& spec, int parent_label, int child_label) {
  const double z = -spec.depth_mm * 1e-3;
  const Eigen::Vector3d J(spec.x_mm * 1e-3, spec.junction_y_mm * 1e-3, z);
  const double a = spec.half_angle_deg * M_PI / 180;
  const double child_len = (spec.end_y_mm - spec.junction_y_mm) * 1e-3 / std::cos(a);
  std::vector<Tube> tubes;
  Tube parent;
  parent.a_W = Eigen::Vector3d(J.x(), spec.start_y_mm * 1e-3, z);
  parent.b_W = J;
  parent.radius_lateral_m = parent.radius_depth_m = spec.parent_radius_mm * 1e-3;
  parent.label = parent_label;
  tubes.push_back(parent);
  for (int side : {-1, 1}) {
    Tube c;
    c.a_W = J;
    c.b_W = J + child_len * Eigen::Vector3d(side * std::sin(a), std::cos(a), 0);
    c.radius_lateral_m = c.radius_depth_m = spec.child_radius_mm * 1e-3;
    c.label = child_label;
    tubes.push_back(c);
  }
  return tubes;
}

YGeometry YGroundTruth(const YSpec& spec) {
  // In the plane y = y_J + s the children's sections are ellipses centred at x = +-s tan(a)
  // with lateral semi-axis r / cos(a); they separate when s tan(a) = r / cos(a), s = r / sin(a).
  const double a = spec.half_angle_deg * M_PI / 180;
  const double s = spec.child_radius_mm / std::sin(a);
  YGeometry g;
  g.junction_W = Eigen::Vector3d(spec.x_mm, spec.junction_y_mm, -spec.depth_mm) * 1e-3;
  g.carina_W = Eigen::Vector3d(spec.x_mm, spec.junction_y_mm + s, -spec.depth_mm) * 1e-3;
  return g;
}

Tube MakeStraightTube(double x_mm, double depth_mm, double radius_lateral_mm,
                      double radius_depth_mm, double y0_mm, double y1_mm, int label) {
  Tube t;
  t.a_W = Eigen::Vector3d(x_mm, y0_mm, -depth_mm) * 1e-3;
  t.b_W = Eigen::Vector3d(x_mm, y1_mm, -depth_mm) * 1e-3;
  t.radius_lateral_m = radius_lateral_mm * 1e-3;
  t.radius_depth_m = radius_depth_mm * 1e-3;
  t.label = label;
  return t;
}

}  // namespace bifurc
