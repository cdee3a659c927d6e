#pragma once
/// @file
/// Ground truth of a phantom scene: per junction the centreline junction point and the carina,
/// and the needle-insertion range along the parent artery (the paper: the site must lie at
/// least 2 cm above the bifurcation). Frame L, metres.

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "phantoms/scene.h"

namespace bifurc {

/// One bifurcation or confluence.
struct BifurcationTruth {
  std::string name;             ///< junction name, e.g. "femoral_bifurcation"
  std::string tree;             ///< tree name
  std::string parent;           ///< parent vessel name
  std::array<std::string, 2> branches;
  Eigen::Vector3d junction_L = Eigen::Vector3d::Zero();  ///< centreline junction point (m)
  /// Flow-divider apex: the most proximal point, along the parent's direction at the junction,
  /// at which a plane perpendicular to that direction cuts the lumen into two separate
  /// regions; the point midway between the two regions there (m).
  Eigen::Vector3d carina_L = Eigen::Vector3d::Zero();
  /// Distance from the junction to the carina plane along the parent direction (m).
  double carina_offset_m = 0;
};

/// One sample of the insertion range.
struct InsertionSample {
  double cranial_distance_m = 0;  ///< arc length along the parent centreline above the junction
  Eigen::Vector3d p_L = Eigen::Vector3d::Zero();  ///< centreline point (m)
  double semi_width_m = 0;   ///< lumen semi-axes there (m)
  double semi_height_m = 0;
  double radius_m = 0;       ///< equivalent radius sqrt(semi_width * semi_height) (m)
};

/// Everything scored against.
struct GroundTruth {
  std::vector<BifurcationTruth> bifurcations;  ///< the arterial (target) one first
  std::string insertion_vessel;                ///< parent artery of the target bifurcation
  std::array<double, 2> insertion_range_m{0.02, 0.05};
  std::vector<InsertionSample> insertion_samples;  ///< from the near end to the far end
};

/// Carina of `junction` in `tree` (see BifurcationTruth::carina_L), found by bisection on the
/// plane offset with a connected-component test of the implicit lumen on a planar grid of
/// spacing `resolution_m`.
/// @throws std::logic_error if the branches never separate within 20 parent radii.
Eigen::Vector3d FindCarina(const VesselTree& tree, const Junction& junction, double resolution_m,
                           double* offset_m = nullptr);

/// Ground truth of a scene; the target is the first junction of the first tree. The insertion
/// range [near, far] (m) is sampled every `step_m` along the parent centreline.
/// @throws InputError if the parent is shorter than the far end of the range.
GroundTruth ComputeGroundTruth(const PhantomScene& scene, const std::array<double, 2>& range_m,
                               double step_m);

}  // namespace bifurc
