#pragma once
/// @file
/// Analytic acoustic scenes: nested primitives (half-spaces for tissue layers, infinite
/// cylinders for vessels and bone, spheres) and point targets, whose ray crossings and labels
/// are closed forms. They are the reference scenes of the physics tests and the benchmark.
/// Nesting is by order, as in PLUS: a later primitive overrides earlier ones where it contains
/// a point; outside every primitive the background tissue applies.

#include <vector>

#include "sim/ultrasound/acoustic_scene.h"

namespace bifurc {

/// One solid of an AnalyticScene.
struct AnalyticPrimitive {
  enum class Kind { kHalfSpace, kCylinder, kSphere };
  Kind kind = Kind::kHalfSpace;
  /// Half-space: a point on the plane; cylinder: a point on the axis; sphere: the centre (m).
  Eigen::Vector3d point_L = Eigen::Vector3d::Zero();
  /// Half-space: outward unit normal (the solid is n . (p - point) < 0); cylinder: unit axis.
  Eigen::Vector3d direction_L = Eigen::Vector3d::UnitZ();
  double radius_m = 0;  ///< cylinder and sphere
  Tissue tissue = Tissue::kMuscle;
  int label = 0;        ///< ground-truth id inside (0: not labelled)

  /// True when p is inside the solid.
  bool Contains(const Eigen::Vector3d& p_L) const;
};

/// Nested analytic primitives plus point targets.
class AnalyticScene : public AcousticScene {
 public:
  explicit AnalyticScene(Tissue background = Tissue::kGel) : background_(background) {}

  /// The solid n . (p - p0) < 0 (everything below a plane when n = +z_L).
  AnalyticScene& AddHalfSpace(const Eigen::Vector3d& p0_L, const Eigen::Vector3d& outward_n_L,
                              Tissue tissue, int label = 0);
  /// Everything below depth_m (z_L < -depth_m): a tissue layer starting at that depth.
  AnalyticScene& AddLayerBelow(double depth_m, Tissue tissue);
  /// Infinite cylinder around the axis through p0_L along axis_L.
  AnalyticScene& AddCylinder(const Eigen::Vector3d& p0_L, const Eigen::Vector3d& axis_L,
                             double radius_m, Tissue tissue, int label = 0);
  /// A vessel: a wall cylinder of radius r + wall (unlabelled, like the phantom's masks) and
  /// a blood lumen of radius r labelled `label`.
  AnalyticScene& AddVessel(const Eigen::Vector3d& p0_L, const Eigen::Vector3d& axis_L,
                           double lumen_radius_m, double wall_m, int label);
  AnalyticScene& AddSphere(const Eigen::Vector3d& c_L, double radius_m, Tissue tissue,
                           int label = 0);
  AnalyticScene& AddPointTarget(const Eigen::Vector3d& p_L, double amplitude);

  void CastRay(const Eigen::Vector3d& origin_L, const Eigen::Vector3d& dir_L, double max_dist_m,
               std::vector<Interface>* out) const override;
  Tissue TissueAt(const Eigen::Vector3d& p_L) const override;
  int LabelAt(const Eigen::Vector3d& p_L) const override;
  /// One ray per column (labels are constant between surface crossings).
  cv::Mat LabelMask(const Eigen::Isometry3d& X_LI, int width, int height, double spacing_x_m,
                    double spacing_y_m) const override;
  const std::vector<PointTarget>& PointTargets() const override { return points_; }

 private:
  // Every primitive surface crossing along the ray (any sign of t), sorted, with normals.
  void Crossings(const Eigen::Vector3d& o, const Eigen::Vector3d& dir,
                 std::vector<std::pair<double, Eigen::Vector3d>>* out) const;

  Tissue background_;
  std::vector<AnalyticPrimitive> primitives_;
  std::vector<PointTarget> points_;
};

}  // namespace bifurc
