#pragma once
/// @file
/// A straight line (a needle's axis) traced through a scene's anatomy: where it enters and
/// leaves each vessel lumen and the bones, and where it passes a lumen within a given radius
/// without entering it. The lumens are the trees' implicit functions (vessel_tree.h), the exact
/// surfaces the meshes approximate, so a line is traced the same inside and outside the part
/// of the scene a phantom meshed; bones are the scene's spheres. Frame L, metres.

#include <Eigen/Geometry>
#include <vector>

#include "phantoms/scene.h"
#include "phantoms/vessel_tree.h"

namespace bifurc {

/// One crossing of the line.
struct LineCrossing {
  double s_m = 0;  ///< along the unit direction from the origin
  Eigen::Vector3d p_L = Eigen::Vector3d::Zero();
  int structure_id = 0;  ///< vessel id (the nearest vessel of the tree there) or bone id
  int tree = -1;         ///< vessel tree index; -1 for a bone
  bool entering = true;  ///< from outside to inside
  bool graze = false;    ///< not entered: the line's closest approach to the lumen, within the radius
  double clearance_m = 0;  ///< for a graze: the lumen's implicit value there (about the distance)
};

/// The crossings of origin_L + s dir_L, 0 < s <= length_m (dir_L unit), sorted by s: each
/// lumen boundary found by bisection (to 1e-7 m) on a march of `step_m`, each bone sphere in
/// closed form, and one graze per lumen the line passes within `radius_m` of without entering.
/// `fields` holds one TreeField per scene tree, in order.
std::vector<LineCrossing> TraceLine(const PhantomScene& scene, const std::vector<TreeField>& fields,
                                    const Eigen::Vector3d& origin_L, const Eigen::Vector3d& dir_L, double length_m,
                                    double radius_m, double step_m = 1e-4);

}  // namespace bifurc
