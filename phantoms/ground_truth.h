#pragma once
/// @file
/// Ground truth of a phantom scene: per junction the centreline junction point and the carina,
/// and the needle-insertion range along the parent artery (the paper: the site must lie at
/// least 2 cm above the bifurcation; ../shared/facts/scoring.md): measured from the carina
/// (the headline) and, for comparison, from the centreline junction, clipped at the
/// artery's cranial end (the inguinal ligament). Frame L, metres.

#include <Eigen/Geometry>
#include <array>
#include <limits>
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
  double cranial_distance_m = 0;  ///< cranial of the range's reference (carina or junction)
  Eigen::Vector3d p_L = Eigen::Vector3d::Zero();  ///< centreline point (m)
  double semi_width_m = 0;   ///< lumen semi-axes there (m)
  double semi_height_m = 0;
  double radius_m = 0;       ///< equivalent radius sqrt(semi_width * semi_height) (m)
};

/// An insertion range: the parent centreline from `near` to `far` cranial of a reference point.
struct InsertionRangeTruth {
  std::string reference = "carina";  ///< "carina" or "junction"
  std::array<double, 2> requested_m{0.02, 0.05};  ///< [near, far] asked for (m)
  double far_m = 0.05;    ///< far end after clipping at the artery's cranial end
  bool clipped = false;   ///< the artery ends before the requested far end
  bool available = true;  ///< false: the artery ends before the near end (no safe range)
  std::vector<InsertionSample> samples;  ///< from the near end to the far end
};

/// Everything scored against.
struct GroundTruth {
  std::vector<BifurcationTruth> bifurcations;  ///< the arterial (target) one first
  std::string insertion_vessel;                ///< parent artery of the target bifurcation
  /// Along the parent centreline cranial of the target's carina: arc length above the junction
  /// plus the carina's offset distal of the junction.
  InsertionRangeTruth insertion;
  InsertionRangeTruth insertion_from_junction;  ///< arc length above the junction
};

/// Carina of `junction` in `tree` (see BifurcationTruth::carina_L), found by bisection on the
/// plane offset with a connected-component test of the implicit lumen on a planar grid of
/// spacing `resolution_m`. Where a branch ends (the scene's edge) before the lumens have
/// separated, the carina is taken in the last plane that both branches cross, midway between
/// their centres: the split lies beyond the scene and no sweep of it images the carina.
/// @throws std::logic_error if the branches never separate within 20 parent radii.
Eigen::Vector3d FindCarina(const VesselTree& tree, const Junction& junction, double resolution_m,
                           double* offset_m = nullptr);

/// Ground truth of a scene; the target is the first junction of the first tree. The insertion
/// ranges [near, far] (m) are sampled every `step_m` along the parent centreline, clipped where
/// the centreline ends or crosses cranial of the plane y_L = `cranial_limit_y_m` (the inguinal
/// ligament, y_L = 0, in the femoral scene).
GroundTruth ComputeGroundTruth(const PhantomScene& scene, const std::array<double, 2>& range_m,
                               double step_m,
                               double cranial_limit_y_m = -std::numeric_limits<double>::infinity());

}  // namespace bifurc
