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

#include "pipeline/core/yaml_archive.h"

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
///
/// Acceleration (none of it changes a value): the segments are binned along y_L; a point's
/// value of vessel i is the minimum of the segment values over the candidates of its bin
/// (the segments that can come within `cutoff` of the bin; a vessel with none gets the positive
/// far value), folded over the vessels in order with SmoothMin. Candidates and whole vessels are
/// skipped only when a rigorous lower bound proves them irrelevant by more than kSkipMargin:
/// a skipped segment's value is above the minimum, and a skipped vessel's value is at least the
/// blend radius above the running smooth minimum (where SmoothMin returns its first argument
/// exactly). So every value is the one the plain minimum-and-fold over the candidates gives,
/// bit for bit, whichever order the candidates are tried in.
class TreeField {
 public:
  /// @throws std::logic_error (BIFURC_CHECK) for a vessel with < 2 nodes, a zero-length or
  /// vertical segment, or a non-positive semi-axis.
  explicit TreeField(const VesselTree& tree);

  /// Implicit function at p_L (m): < 0 inside the lumen, 0 on its surface; about the signed
  /// distance near the surface.
  double operator()(const Eigen::Vector3d& p_L) const;

  /// Exactly (*this)(p_L) < 0, sooner for most inside points: the value is at most that of any
  /// candidate segment, so one negative segment value settles it.
  bool IsInside(const Eigen::Vector3d& p_L) const;

  /// The field of one vessel alone (index into tree.vessels): the minimum over all its segments.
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

  /// A skip needs its lower bound to beat the value it is compared with by this much (m): far
  /// above the rounding of any value here (about 1e-17 m), far below any length that matters.
  static constexpr double kSkipMargin = 1e-12;

 private:
  struct Segment {
    Eigen::Vector3d p0, t, w, h, mid;
    double length, aw0, aw1, ah0, ah1, g0, g1, bound_radius, min_scale, max_axis;
    // Bounds (vessel_tree.cc): 1 / sqrt of the largest axis ratio, the largest g, and per end
    // 1 / max(aw, ah)^2 and 1 / g^2.
    double inv_sqrt_k, max_scale, inv_a0_sq, inv_a1_sq, inv_g0_sq, inv_g1_sq;
  };
  // One candidate of a bin: a segment and a lower bound of the value of it and of every later
  // candidate of the list for any point of the bin.
  struct Candidate {
    int segment;
    double suffix_bound;
  };
  // The candidates of one vessel in one bin, nearest first, and their bounding box and bound
  // constants (vessel_tree.cc, VesselLowerBound).
  struct BinVessel {
    int begin = 0, end = 0;
    Eigen::Vector3d lo, hi;
    double inv_sqrt_k = 1, max_scale = 0, min_scale = 0, max_axis = 0;
  };
  double SegmentValue(const Segment& s, const Eigen::Vector3d& p) const;
  /// min(best, SegmentValue(s, p)), skipping the evaluation when a lower bound beats best.
  double MinWithSegment(const Segment& s, const Eigen::Vector3d& p, double best) const;
  // Minimum over the candidates of one vessel in a bin (far_value_ if none).
  double BinnedVesselValue(const BinVessel& bv, const Eigen::Vector3d& p) const;
  // A lower bound of BinnedVesselValue at p.
  double VesselLowerBound(const BinVessel& bv, const Eigen::Vector3d& p) const;
  int BinOf(double y) const;

  VesselTree tree_;
  std::vector<Segment> segments_;       // all vessels' segments, vessel by vessel
  std::vector<int> vessel_begin_;       // first segment of each vessel, then the total
  Eigen::Vector3d box_min_, box_max_;
  // Acceleration: bins along y_L; per bin and vessel the segments that can be within
  // cutoff_m_ of a point of the bin. Farther points get the positive value far_value_.
  double bin_y0_ = 0, bin_size_ = 0.002, cutoff_m_ = 0, far_value_ = 0, max_axis_ = 0;
  int num_bins_ = 0;
  std::vector<BinVessel> bins_;          // [bin * num_vessels + vessel]
  std::vector<Candidate> candidates_;    // the lists of bins_
};

}  // namespace bifurc
