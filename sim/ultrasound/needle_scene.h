#pragma once
/// @file
/// A needle in the images (docs/ultrasound.md, "The needle in the images"): an acoustic scene
/// that puts a solid steel shaft (Tissue::kSteel) into another scene, from the skin entry to the
/// tip. Its surface is an interface like any other, so the synthesizer's specular model gives its
/// echo (bright when the shaft is square to the beam, faint when steep), its steel reverberates
/// (the comet tail, BModeSimulator) and its impedance shadows what lies behind. Inside the shaft
/// the labels are kNeedleLabel.

#include "sim/ultrasound/acoustic_scene.h"

namespace bifurc {

/// The needle's id in label masks (docs/phantoms.md "Ids": apart from every phantom id).
constexpr int kNeedleLabel = 401;

/// A needle's shaft in frame L: the solid cylinder of radius `radius_m` around the segment from
/// `entry_L` to `tip_L`, with flat ends (a blunt tip: the bevel is not modelled).
struct NeedleShaft {
  Eigen::Vector3d entry_L = Eigen::Vector3d::Zero();
  Eigen::Vector3d tip_L = Eigen::Vector3d::Zero();
  double radius_m = 0;

  /// True when p lies inside the cylinder (surface included).
  bool Contains(const Eigen::Vector3d& p_L) const;
  /// The part of the ray origin + t dir (dir unit) inside the cylinder: false when it misses;
  /// else [t0, t1] (t0 may be negative: the origin is inside) and the unit outward normals
  /// there (of the side or of an end).
  bool Clip(const Eigen::Vector3d& origin_L, const Eigen::Vector3d& dir_L, double* t0, double* t1,
            Eigen::Vector3d* n0_L, Eigen::Vector3d* n1_L) const;
};

/// `base` with a needle in it. Queries outside the shaft are the base scene's; inside it, steel
/// and kNeedleLabel. The base scene must outlive this one. Safe to query from several threads.
class NeedleScene : public AcousticScene {
 public:
  NeedleScene(const AcousticScene& base, const NeedleShaft& shaft) : base_(base), shaft_(shaft) {}

  void CastRay(const Eigen::Vector3d& origin_L, const Eigen::Vector3d& dir_L, double max_dist_m,
               std::vector<Interface>* out) const override;
  Tissue TissueAt(const Eigen::Vector3d& p_L) const override;
  int LabelAt(const Eigen::Vector3d& p_L) const override;
  /// The base scene's mask with every pixel whose point lies in the shaft set to kNeedleLabel.
  cv::Mat LabelMask(const Eigen::Isometry3d& X_LI, int width, int height, double spacing_x_m,
                    double spacing_y_m) const override;
  void PrepareSlice(const Eigen::Isometry3d& X_LI) const override { base_.PrepareSlice(X_LI); }
  const std::vector<PointTarget>& PointTargets() const override { return base_.PointTargets(); }

  const NeedleShaft& shaft() const { return shaft_; }

 private:
  const AcousticScene& base_;
  NeedleShaft shaft_;
};

}  // namespace bifurc
