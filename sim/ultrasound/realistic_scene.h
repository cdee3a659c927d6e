#pragma once
/// @file
/// The anatomy side of realism (docs/ultrasound.md "Realism"): look-alike structures
/// placed around a phantom's vessels (inguinal lymph nodes with a fatty hilum, the femoral
/// nerve, fascia sheets) and the per-frame deformation of its lumens (arterial pulsation, vein
/// compression), seen by the synthesizer through RealisticScene.
///
/// Lumen deformation without remeshing: in one image plane, the crossings of a tree's
/// centrelines with the plane are grouped into clusters (crossings whose discs overlap: the
/// lumens of one junction). A cluster is deformed by an affine map of the image plane,
/// y' = a + A (y - a), A = diag(s_x, s_y) in image axes (x_I lateral, y_I depth), about an
/// anchor a: its centre for pulsation (s_x = s_y = diameter factor), its deep edge for vein
/// compression (s_y = height factor, s_x = width factor: the vein flattens onto its deep wall).
/// An affine map takes straight scanlines to straight lines, so a deformed lumen's crossings
/// along a scanline are those of the rest mesh along the mapped line, mapped back: exact, and
/// the label mask uses the same crossings, so image and mask agree pixel for pixel.

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "sim/ultrasound/frame_deformation.h"
#include "sim/ultrasound/phantom_scene.h"
#include "sim/ultrasound/realism_config.h"

namespace bifurc {

/// A phantom acoustic scene with look-alikes and one frame's lumen deformation. Keeps
/// references: base, lookalikes and deformation must outlive it. Cheap to construct (one per
/// frame); thread-safe like the base.
class RealisticScene : public AcousticScene {
 public:
  RealisticScene(const PhantomAcousticScene& base, const Lookalikes& lookalikes,
                 const FrameDeformation& deformation);

  void CastRay(const Eigen::Vector3d& origin_L, const Eigen::Vector3d& dir_L, double max_dist_m,
               std::vector<Interface>* out) const override;
  Tissue TissueAt(const Eigen::Vector3d& p_L) const override;
  int LabelAt(const Eigen::Vector3d& p_L) const override;
  cv::Mat LabelMask(const Eigen::Isometry3d& X_LI, int width, int height, double spacing_x_m,
                    double spacing_y_m) const override;
  void PrepareSlice(const Eigen::Isometry3d& X_LI) const override { base_.PrepareSlice(X_LI); }

 private:
  const PhantomAcousticScene& base_;
  const Lookalikes& lookalikes_;
  const FrameDeformation& deformation_;
};

}  // namespace bifurc
