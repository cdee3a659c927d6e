#include "sim/analytic_tubes.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "pipeline/core/check.h"
#include "pipeline/core/image_io.h"
#include "pipeline/core/pose.h"

namespace bifurc {

namespace fs = std::filesystem;

namespace {

/// A tube with everything Contains needs that does not depend on the point, computed once
/// (the same expressions as evaluating them per point, so the same bits): a 256 x 256 mask
/// asks every tube for every pixel.
struct PreparedTube {
  explicit PreparedTube(const Tube& t)
      : a_W(t.a_W), axis(t.b_W - t.a_W), len2(axis.squaredNorm()), label(t.label) {
    u = len2 > 0 ? Eigen::Vector3d(axis / std::sqrt(len2)) : Eigen::Vector3d::UnitY();
    // Lateral and depth directions normal to the axis.
    e1 = (t.lateral_W - t.lateral_W.dot(u) * u).normalized();
    e2 = u.cross(e1);
    rx = t.radius_lateral_m;
    ry = t.radius_depth_m;
    rz = std::min(t.radius_lateral_m, t.radius_depth_m);
  }
  bool Contains(const Eigen::Vector3d& p) const {
    const double s = len2 > 0 ? std::clamp((p - a_W).dot(axis) / len2, 0.0, 1.0) : 0.0;
    const Eigen::Vector3d d = p - (a_W + s * axis);
    const double x = d.dot(e1) / rx;
    const double y = d.dot(e2) / ry;
    const double z = d.dot(u) / rz;
    return x * x + y * y + z * z < 1.0;
  }
  Eigen::Vector3d a_W, axis;
  double len2;
  int label;
  Eigen::Vector3d u, e1, e2;
  double rx = 0, ry = 0, rz = 0;
};

/// Pixels [u0, u1] x [v0, v1] of one image outside which the tube contains no pixel.
struct PixelBox {
  size_t tube = 0;
  int u0 = 0, u1 = -1, v0 = 0, v1 = -1;
};

/// For an image with pixel (u, v) at o + u ex + v ey (ex, ey orthogonal): a box per tube that
/// reaches the image plane, in the tubes' order. A point inside a tube lies within
/// max(radii) of a point of its segment (|d|^2 <= max r^2 (x^2 + y^2 + z^2) < max r^2), so
/// only the part of the segment within that distance of the plane can reach it, and its
/// in-plane projection, grown by the radius (and a pixel for rounding), bounds the pixels.
std::vector<PixelBox> TubeBoxes(const std::vector<PreparedTube>& tubes, const Eigen::Vector3d& o,
                                const Eigen::Vector3d& ex, const Eigen::Vector3d& ey, int width,
                                int height) {
  const Eigen::Vector3d n = ex.cross(ey).normalized();
  const double lx = ex.norm(), ly = ey.norm();
  std::vector<PixelBox> boxes;
  for (size_t i = 0; i < tubes.size(); ++i) {
    const PreparedTube& t = tubes[i];
    const double r = std::max({t.rx, t.ry, t.rz});
    const double da = n.dot(t.a_W - o), db = n.dot(t.a_W + t.axis - o);
    if ((da > r && db > r) || (da < -r && db < -r)) continue;
    double t0 = 0, t1 = 1;
    if (std::abs(db - da) > 1e-15) {
      const double ta = (-r - da) / (db - da), tb = (r - da) / (db - da);
      t0 = std::max(0.0, std::min(ta, tb));
      t1 = std::min(1.0, std::max(ta, tb));
    }
    double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
    for (const double s : {t0, t1}) {
      const Eigen::Vector3d q = t.a_W + s * t.axis - o;
      const double uq = q.dot(ex) / (lx * lx), vq = q.dot(ey) / (ly * ly);
      umin = std::min(umin, uq);
      umax = std::max(umax, uq);
      vmin = std::min(vmin, vq);
      vmax = std::max(vmax, vq);
    }
    PixelBox b;
    b.tube = i;
    b.u0 = static_cast<int>(std::max(-1.0, std::floor(umin - r / lx) - 1));
    b.u1 = static_cast<int>(std::min<double>(width, std::ceil(umax + r / lx) + 1));
    b.v0 = static_cast<int>(std::max(-1.0, std::floor(vmin - r / ly) - 1));
    b.v1 = static_cast<int>(std::min<double>(height, std::ceil(vmax + r / ly) + 1));
    if (b.u1 < 0 || b.v1 < 0 || b.u0 >= width || b.v0 >= height) continue;
    boxes.push_back(b);
  }
  return boxes;
}

}  // namespace

bool Tube::Contains(const Eigen::Vector3d& p) const { return PreparedTube(*this).Contains(p); }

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

  const std::vector<PreparedTube> prepared(tubes.begin(), tubes.end());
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
      // Only the pixels a tube can reach are asked (same mask: the others answer no).
      const std::vector<PixelBox> boxes = TubeBoxes(prepared, X_WI.translation(), ex, ey,
                                                    spec.width_px, spec.height_px);
      for (int v = 0; v < spec.height_px; ++v) {
        uint16_t* row = mask.ptr<uint16_t>(v);
        for (int u = 0; u < spec.width_px; ++u) {
          const Eigen::Vector3d p = X_WI.translation() + u * ex + v * ey;
          for (const PixelBox& box : boxes) {
            if (v < box.v0 || v > box.v1 || u < box.u0 || u > box.u1) continue;
            const PreparedTube& tube = prepared[box.tube];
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
  std::error_code ec;  // a folder that cannot be made shows at the first mask's write, as one line
  fs::create_directories(fs::path(dir) / "masks", ec);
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
