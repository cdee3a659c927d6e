#pragma once
/// @file
/// What a realistic frame adds to the phantom's acoustic scene, as plain values: the look-alike
/// structures (lymph nodes, nerve, fascia sheets) and the per-frame deformation of the lumens
/// (pulsation, vein compression). RealisticScene (realistic_scene.h) builds them;
/// PhantomAcousticScene (phantom_scene.h) reads them when it answers a query for such a frame.

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "sim/ultrasound/acoustic_scene.h"
#include "sim/ultrasound/realism_config.h"

namespace bifurc {

/// An axis-aligned solid ellipsoid of one tissue in L (a lymph node, its hilum, the nerve).
struct LookalikeEllipsoid {
  Eigen::Vector3d centre_L = Eigen::Vector3d::Zero();
  Eigen::Vector3d semi_axes_m = Eigen::Vector3d::Ones();  ///< along x_L, y_L, z_L
  Tissue tissue = Tissue::kLymphNode;
  bool Contains(const Eigen::Vector3d& p_L) const;
};

/// A flat fascia sheet between two depths below the skin.
struct FasciaSheet {
  double top_depth_m = 0, bottom_depth_m = 0;
};

/// Look-alikes of one anatomy. Later ellipsoids lie inside earlier ones where they overlap
/// (a hilum inside its node) and win there; lumens, plaques and bone win over all of them.
struct Lookalikes {
  std::vector<LookalikeEllipsoid> ellipsoids;
  std::vector<FasciaSheet> sheets;
};

/// Places the look-alikes of `config` around the phantom's vessels, seeded by `seed` (same
/// seed and phantom: same placement): nodes in the subcutaneous fat near the veins, clear of
/// every lumen wall by 1 mm (a node that fits nowhere after 50 draws is left out); the nerve
/// lateral to the CFA at its depth from above the scan to the bifurcation, tapering, 2-12 mm
/// clear of the arterial walls and 1 mm clear of every wall (left out when that fails);
/// the fascia lata at the fat/muscle boundary and an intermuscular fascia 6 mm below the
/// deepest CFA wall.
Lookalikes PlaceLookalikes(const Phantom& phantom, const LookalikesConfig& config, double wall_m,
                           uint64_t seed);

/// One deformed cluster of lumens in an image plane (image coordinates, metres).
struct LumenCluster {
  int tree = -1;
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;  ///< rest bounds (grown by a margin)
  double anchor_x = 0, anchor_y = 0;
  double scale_x = 1, scale_y = 1;
  bool closed = false;  ///< a collapsed vein: no lumen left
  /// True if the in-plane point (x, y) lies in the rest bounds.
  bool Holds(double x, double y) const { return x >= x_min && x <= x_max && y >= y_min && y <= y_max; }
  bool Identity() const { return !closed && scale_x == 1 && scale_y == 1; }
};

/// The deformation of one frame's image plane.
struct FrameDeformation {
  Eigen::Isometry3d X_LI = Eigen::Isometry3d::Identity();
  std::vector<LumenCluster> clusters;  ///< only clusters that change
  double artery_factor = 1;            ///< pulsation diameter factor of this frame
  double force_n = 0;                  ///< contact force used for the veins
  bool Any() const { return !clusters.empty(); }
};

/// The deformation at time t_s with contact force force_n for the image plane X_LI.
/// `aperture_m` is the probe aperture width (the strip load's length across the image).
FrameDeformation ComputeFrameDeformation(const Phantom& phantom, const RealismConfig& config,
                                         const Eigen::Isometry3d& X_LI, double t_s, double force_n,
                                         double aperture_m);

}  // namespace bifurc
