#include "pipeline/calibration/image_plane.h"

#include <algorithm>
#include <cmath>

#include "pipeline/core/check.h"
#include "pipeline/core/small_helpers.h"

namespace bifurc {

namespace {
using internal::kDeg;
}  // namespace

Eigen::Matrix2d ImagePlane::PixelToPlaneMm() const {
  const double a = 0.5 * skew_deg * kDeg;
  Eigen::Matrix2d m;
  m << pixel_spacing_mm[0] * std::cos(a), pixel_spacing_mm[1] * std::sin(a),  //
      pixel_spacing_mm[0] * std::sin(a), pixel_spacing_mm[1] * std::cos(a);
  return m;
}

Eigen::Vector3d ImagePlane::PointMm(double u_px, double v_px) const {
  const Eigen::Vector2d q = PixelToPlaneMm() * Eigen::Vector2d(u_px, v_px);
  return Eigen::Vector3d(q.x(), q.y(), 0);
}

Eigen::Matrix4d ImagePlane::ToPlusMatrix() const {
  const Eigen::Matrix2d m = PixelToPlaneMm();
  const Eigen::Matrix3d R = X_PI.linear();
  Eigen::Matrix4d out = Eigen::Matrix4d::Identity();
  out.block<3, 1>(0, 0) = R * Eigen::Vector3d(m(0, 0), m(1, 0), 0);
  out.block<3, 1>(0, 1) = R * Eigen::Vector3d(m(0, 1), m(1, 1), 0);
  out.block<3, 1>(0, 2) = R.col(2) * 0.5 * (pixel_spacing_mm[0] + pixel_spacing_mm[1]);
  out.block<3, 1>(0, 3) = X_PI.translation() * 1e3;
  return out;
}

ImagePlane ImagePlane::FromPlusMatrix(const Eigen::Matrix4d& a) {
  const Eigen::Vector3d c1 = a.block<3, 1>(0, 0), c2 = a.block<3, 1>(0, 1);
  ImagePlane p;
  p.pixel_spacing_mm = {c1.norm(), c2.norm()};
  BIFURC_CHECK(p.pixel_spacing_mm[0] > 0 && p.pixel_spacing_mm[1] > 0);
  const Eigen::Vector3d n1 = c1 / p.pixel_spacing_mm[0], n2 = c2 / p.pixel_spacing_mm[1];
  const double c = std::clamp(n1.dot(n2), -1.0, 1.0);
  BIFURC_CHECK(std::abs(c) < 1 - 1e-12);
  p.skew_deg = std::asin(c) / kDeg;
  // The rotation closest to (n1, n2): both axes turned by skew / 2 about their bisector.
  const Eigen::Vector3d b = (n1 + n2).normalized(), d = (n1 - n2).normalized();
  Eigen::Matrix3d R;
  R.col(0) = (b + d).normalized();
  R.col(1) = (b - d).normalized();
  R.col(2) = R.col(0).cross(R.col(1));
  p.X_PI = Eigen::Isometry3d::Identity();
  p.X_PI.linear() = R;
  p.X_PI.translation() = a.block<3, 1>(0, 3) * 1e-3;
  return p;
}

namespace {
std::array<Eigen::Vector2d, 5> CornersAndCentre(int w, int h) {
  const double x = w - 1, y = h - 1;
  return {Eigen::Vector2d(0, 0), Eigen::Vector2d(x, 0), Eigen::Vector2d(0, y), Eigen::Vector2d(x, y),
          Eigen::Vector2d(0.5 * x, 0.5 * y)};
}

double PointDistanceMm(const ImagePlane& a, const ImagePlane& b, const Eigen::Vector2d& uv) {
  const Eigen::Vector3d pa = a.X_PI * (a.PointMm(uv.x(), uv.y()) * 1e-3);
  const Eigen::Vector3d pb = b.X_PI * (b.PointMm(uv.x(), uv.y()) * 1e-3);
  return (pa - pb).norm() * 1e3;
}
}  // namespace

double ImagePointDistanceMm(const ImagePlane& a, const ImagePlane& b, int w, int h) {
  double d = 0;
  for (const Eigen::Vector2d& uv : CornersAndCentre(w, h)) d = std::max(d, PointDistanceMm(a, b, uv));
  return d;
}

double ImagePointMeanDistanceMm(const ImagePlane& a, const ImagePlane& b, int w, int h) {
  double d = 0;
  for (const Eigen::Vector2d& uv : CornersAndCentre(w, h)) d += PointDistanceMm(a, b, uv);
  return d / 5;
}

}  // namespace bifurc
