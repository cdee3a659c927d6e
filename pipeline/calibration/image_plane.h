#pragma once
/// @file
/// The image-to-probe calibration as PLUS writes it, an affine 4x4 `ImageToProbe` (pixels -> mm)
/// whose first two columns carry the pixel spacing and, from a least-squares fit, a little skew,
/// and the same map as the harness models it: a rigid X_PI, two pixel spacings and a skew
/// (docs/calibration.md, docs/file-formats.md).
///
/// Model. Pixel (u, v) (centre of the top-left pixel at (0, 0)) is the point
///   p_I = u * s_x * e_x(k) + v * s_y * e_y(k),   e_x = (cos k/2, sin k/2, 0), e_y = (sin k/2, cos k/2, 0)
/// of the image frame I (mm), with s_x, s_y the lateral and axial spacing (mm per pixel) and k the
/// skew: the image axes meet at 90 - k degrees, each tilted by k/2 towards the other, so that the
/// rigid part X_PI is the rotation closest to the affine's (its polar decomposition) and k = 0 is
/// the orthogonal image of docs/recorded-sweep-format.md. Then p_P = X_PI * p_I.

#include <Eigen/Geometry>
#include <array>

namespace bifurc {

/// Spacing, skew and the rigid image pose in the probe frame.
struct ImagePlane {
  Eigen::Isometry3d X_PI = Eigen::Isometry3d::Identity();  ///< metres
  std::array<double, 2> pixel_spacing_mm{1, 1};           ///< lateral, axial
  double skew_deg = 0;                                     ///< 90 - angle between the image axes

  /// The in-plane map pixels -> p_I (mm): columns (s_x e_x, s_y e_y).
  Eigen::Matrix2d PixelToPlaneMm() const;
  /// The point p_I (mm, z = 0) of pixel (u, v).
  Eigen::Vector3d PointMm(double u_px, double v_px) const;
  /// PLUS's ImageToProbe (mm): columns s_x X_PI e_x, s_y X_PI e_y, the unit normal times the mean
  /// spacing (PLUS's choice for the third column), and the origin in mm.
  Eigen::Matrix4d ToPlusMatrix() const;
  /// Decomposes an affine ImageToProbe (first two columns and translation; the third column is
  /// not used: pixels lie at z = 0). The normal of the image is e_x x e_y (right-handed).
  /// Precondition: the first two columns are non-zero and not parallel.
  static ImagePlane FromPlusMatrix(const Eigen::Matrix4d& image_to_probe_mm);
};

/// Largest distance (mm) between where `a` and `b` put the corners and the centre of a
/// `width_px` x `height_px` image (pixel centres 0 .. width - 1, 0 .. height - 1), in the probe frame.
double ImagePointDistanceMm(const ImagePlane& a, const ImagePlane& b, int width_px, int height_px);

/// The same, mean over the four corners and the centre.
double ImagePointMeanDistanceMm(const ImagePlane& a, const ImagePlane& b, int width_px, int height_px);

}  // namespace bifurc
