#include "pipeline/calibration/image_plane.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>

#include "pipeline/core/small_helpers.h"

namespace bifurc {
namespace image_plane_test {

using internal::kDeg;

// An affine ImageToProbe built from its parts: columns s_x R e_x(k), s_y R e_y(k).
Eigen::Matrix4d Affine(const Eigen::Matrix3d& R, double sx, double sy, double skew_deg, const Eigen::Vector3d& t_mm) {
  const double a = 0.5 * skew_deg * kDeg;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 1>(0, 0) = sx * R * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
  m.block<3, 1>(0, 1) = sy * R * Eigen::Vector3d(std::sin(a), std::cos(a), 0);
  m.block<3, 1>(0, 2) = R.col(2);
  m.block<3, 1>(0, 3) = t_mm;
  return m;
}

TEST(ImagePlane, DecomposesAnAffineIntoSpacingSkewAndTheClosestRotation) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  const Eigen::Matrix4d a = Affine(R, 0.0788, 0.0744, -0.3, {11.2, 48.4, -0.4});
  const ImagePlane p = ImagePlane::FromPlusMatrix(a);
  EXPECT_NEAR(p.pixel_spacing_mm[0], 0.0788, 1e-14);
  EXPECT_NEAR(p.pixel_spacing_mm[1], 0.0744, 1e-14);
  EXPECT_NEAR(p.skew_deg, -0.3, 1e-10);
  EXPECT_LT((p.X_PI.linear() - R).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((p.X_PI.translation() - Eigen::Vector3d(11.2e-3, 48.4e-3, -0.4e-3)).norm(), 1e-15);
  // The rotation is the orthogonal factor of the normalised columns' polar decomposition (SVD).
  Eigen::Matrix<double, 3, 2> n;
  n.col(0) = a.block<3, 1>(0, 0).normalized();
  n.col(1) = a.block<3, 1>(0, 1).normalized();
  const Eigen::JacobiSVD<Eigen::Matrix<double, 3, 2>> svd(n, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix<double, 3, 2> polar = svd.matrixU().leftCols<2>() * svd.matrixV().transpose();
  EXPECT_LT((p.X_PI.linear().leftCols<2>() - polar).cwiseAbs().maxCoeff(), 1e-12);
  // Pixels map as the affine maps them; the matrix comes back (its third column is PLUS's
  // normal times the mean spacing).
  for (const Eigen::Vector2d uv : {Eigen::Vector2d(0, 0), Eigen::Vector2d(819, 0), Eigen::Vector2d(410, 615)}) {
    const Eigen::Vector3d plus = (a * Eigen::Vector4d(uv.x(), uv.y(), 0, 1)).head<3>();
    EXPECT_LT((p.X_PI * (p.PointMm(uv.x(), uv.y()) * 1e-3) * 1e3 - plus).norm(), 1e-10);
  }
  const Eigen::Matrix4d back = p.ToPlusMatrix();
  EXPECT_LT((back.leftCols<2>() - a.leftCols<2>()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((back.col(3) - a.col(3)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((back.block<3, 1>(0, 2) - R.col(2) * 0.5 * (0.0788 + 0.0744)).norm(), 1e-12);
}

TEST(ImagePlane, ImagePointDistancesAreOfTheCornersAndTheCentre) {
  ImagePlane a;
  a.pixel_spacing_mm = {0.1, 0.2};
  ImagePlane b = a;
  b.X_PI.translation() = Eigen::Vector3d(0.5e-3, 0, 0);  // every point 0.5 mm away
  EXPECT_NEAR(ImagePointDistanceMm(a, b, 101, 51), 0.5, 1e-12);
  EXPECT_NEAR(ImagePointMeanDistanceMm(a, b, 101, 51), 0.5, 1e-12);
  ImagePlane c = a;
  c.pixel_spacing_mm = {0.11, 0.2};  // the lateral spacing 10 % larger: corners at u = 100 move 1 mm
  EXPECT_NEAR(ImagePointDistanceMm(a, c, 101, 51), 1.0, 1e-12);
  EXPECT_NEAR(ImagePointMeanDistanceMm(a, c, 101, 51), (0 + 1 + 0 + 1 + 0.5) / 5, 1e-12);
}

}  // namespace image_plane_test
}  // namespace bifurc
