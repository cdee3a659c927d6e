#pragma once
/// @file
/// The vessel-tree model: centreline graphs with elliptical radius profiles, and the implicit
/// function whose zero level set is the lumen surface that phantoms/phantom.h meshes.
///
/// All coordinates are in frame L (docs/frames.md), in metres.
///
/// Shape of one vessel: a polyline of centreline nodes, each with a lumen semi-width (along
/// the horizontal normal w = normalize(t x z_L) of the local tangent t, i.e. roughly along x_L)
/// and semi-height (along h = w x t, roughly z_L), interpolated linearly along each segment.
/// A segment's field is f = (rho - 1) * sqrt(a_w * a_h) with
/// rho = |(u / a_w, v / a_h, s / sqrt(a_w a_h))|, where (u, v) are the offsets along w, h from
/// the closest centreline point and s the offset beyond a segment end (rounded caps). For a
/// round lumen f is the exact signed distance; for an ellipse its zero set is the exact
/// ellipse. A vessel is the minimum over its segments; a tree is the polynomial smooth minimum
/// (radius `blend_m`) over its vessels, which rounds the crotch of each junction.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "pipeline/yaml_archive.h"

namespace bifurc {

/// Artery or vein.
enum class VesselKind { kArtery, kVein };
BIFURC_ENUM_NAMES(VesselKind, {VesselKind::kArtery, "artery"}, {VesselKind::kVein, "vein"});

/// One centreline node of a vessel.
struct CentrelineNode {
  Eigen::Vector3d p_L = Eigen::Vector3d::Zero();  ///< position in L (m)
  double semi_width_m = 0;   ///< lumen semi-axis along w (horizontal, across the vessel)
  double semi_height_m = 0;  ///< lumen semi-axis along h (roughly vertical)
};

/// One vessel: a centreline polyline with a lumen profile.
struct Vessel {
  int id = 0;             ///< label id: > 0, unique in the phantom (docs/phantoms.md)
  std::string name;       ///< e.g. "CFA"
  VesselKind kind = VesselKind::kArtery;
  std::string material;   ///< material name of the lumen (e.g. "blood")
  int parent_id = 0;      ///< id of the vessel it branches from, 0 for a root
  std::vector<CentrelineNode> nodes;  ///< at least 2, proximal first
};

/// A bifurcation (or confluence) of a tree: the parent ends where both branches start.
struct Junction {
  std::string name;        ///< e.g. "femoral_bifurcation"
  int parent_id = 0;       ///< vessel that ends at the junction
  int branch_ids[2] = {0, 0};  ///< vessels that start at it
};

/// One connected vessel tree, meshed as one closed surface.
struct VesselTree {
  std::string name;  ///< e.g. "arterial_tree"; also the mesh file stem
  std::vector<Vessel> vessels;
  std::vector<Junction> junctions;
  double blend_m = 0.001;  ///< smooth-minimum radius at junctions (m), 0 = plain union
};

/// Polynomial smooth minimum of a and b with radius k >= 0 (k = 0: std::min). Equals
/// min(a, b) when |a - b| >= k and min(a, b) - k / 4 when a = b.
double SmoothMin(double a, double b, double k);

/// Fast evaluation of a tree's implicit function (precomputed segment frames and bounds).
/// Immutable after construction; safe to share between threads.
class TreeField {
 public:
  /// @throws std::logic_error (BIFURC_CHECK) for a vessel with < 2 nodes, a zero-length or
  /// vertical segment, or a non-positive semi-axis.
  explicit TreeField(const VesselTree& tree);

  /// Implicit function at p_L (m): < 0 inside the lumen, 0 on its surface; about the signed
  /// distance near the surface.
  double operator()(const Eigen::Vector3d& p_L) const;

  /// The field of one vessel alone (index into tree.vessels).
  double VesselValue(int vessel_index, const Eigen::Vector3d& p_L) const;

  /// Id of the vessel whose own field is smallest at p_L (the per-vessel label of a point of
  /// the tree's lumen).
  int NearestVesselId(const Eigen::Vector3d& p_L) const;

  /// How far beyond a range of y_L (m) the tree can be cut without changing its surface inside
  /// the range: 2 x the largest semi-axis a + 3 x the blend radius k + 2 mm. A segment that far
  /// from a point along y_L has rho >= 2 + (3k + 2 mm) / a there, so its value exceeds that of
  /// the surface by more than k (lumen aspect >= 0.4) and the smooth minimum near the surface
  /// does not see it.
  double cut_margin_m() const { return 2 * max_axis_ + 3 * tree_.blend_m + 0.002; }

  /// Bounding box of the lumen (m), without blend growth.
  Eigen::Vector3d box_min() const { return box_min_; }
  Eigen::Vector3d box_max() const { return box_max_; }

  const VesselTree& tree() const { return tree_; }

 private:
  struct Segment {
    Eigen::Vector3d p0, t, w, h, mid;
    double length, aw0, aw1, ah0, ah1, g0, g1, bound_radius, min_scale, max_axis;
  };
  double SegmentValue(const Segment& s, const Eigen::Vector3d& p) const;
  /// min(best, SegmentValue(s, p)), skipping the evaluation when a lower bound cannot beat best.
  double MinWithSegment(const Segment& s, const Eigen::Vector3d& p, double best) const;
  // Minimum over the candidate segments of vessel i in the y bin of p (+far if none).
  double BinnedVesselValue(int bin, int vessel_index, const Eigen::Vector3d& p) const;
  int BinOf(double y) const;

  VesselTree tree_;
  std::vector<std::vector<Segment>> segments_;  // per vessel
  Eigen::Vector3d box_min_, box_max_;
  // Acceleration: bins along y_L; per bin and vessel the segments that can be within
  // cutoff_m_ of a point of the bin. Farther points get the positive value far_value_.
  double bin_y0_ = 0, bin_size_ = 0.002, cutoff_m_ = 0, far_value_ = 0, max_axis_ = 0;
  std::vector<std::vector<std::vector<int>>> bins_;  // [bin][vessel] -> segment indices
};

}  // namespace bifurc
