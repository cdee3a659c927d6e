#pragma once
/// @file
/// A phantom scene as plain data, before meshing: the vessel trees, the flat tissue layers
/// under the skin, the femoral head and optional plaques, each with a material name that the
/// ultrasound synthesizer maps to acoustic properties. Frame L, metres (docs/frames.md).
///
/// Structure ids form one id space (docs/phantoms.md): vessels 1..99 (their label-mask ids),
/// tissue layers 101.. (skin 101, fat 102, muscle 103), bone 201, plaques 301...

#include <Eigen/Geometry>
#include <limits>
#include <string>
#include <vector>

#include "phantoms/vessel_tree.h"

namespace bifurc {

/// First structure id of each kind.
inline constexpr int kFirstLayerId = 101;
inline constexpr int kBoneId = 201;
inline constexpr int kFirstPlaqueId = 301;

/// A flat layer between two depths below the skin plane z_L = 0 (depth = -z_L).
struct TissueLayer {
  int id = kFirstLayerId;
  std::string name;      ///< "skin", "fat", "muscle"
  std::string material;
  double top_depth_m = 0;
  double bottom_depth_m = std::numeric_limits<double>::infinity();  ///< inf for the last
};

/// A solid sphere (femoral head, plaque).
struct SphereStructure {
  int id = 0;
  std::string name;
  std::string material;
  Eigen::Vector3d centre_L = Eigen::Vector3d::Zero();  ///< m
  double radius_m = 0;
  int vessel_id = 0;  ///< for a plaque, the vessel whose wall it sits on; else 0
};

/// Everything a phantom is built from.
struct PhantomScene {
  std::vector<VesselTree> trees;    ///< each meshed as one closed surface
  std::vector<TissueLayer> layers;  ///< sorted by depth, contiguous from 0 to infinity
  std::vector<SphereStructure> bones;
  std::vector<SphereStructure> plaques;
  /// The y_L range over which the vessels are the modelled anatomy (rounded end caps lie
  /// outside it): a scan should stay inside [scan_y_min_m, scan_y_max_m].
  double scan_y_min_m = 0;
  double scan_y_max_m = 0;
};

}  // namespace bifurc
