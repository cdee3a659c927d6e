#pragma once
/// @file
/// The erosion tree of one mask: everything erosion computes that does not depend on delta_s,
/// built once, so that a sweep over delta_s_px (and delta_n_px) only walks it.
///
/// For the default rules (erosion_rule erode, erosion_stop per_segment) the per-segment result
/// of erosion.h is a function of the mask and delta_s alone through the following structure,
/// which the tree stores:
///  - the mask's 8-connected segments, and for each the chessboard distance of its pixels (level
///    j of a segment = its pixels with distance > j, i.e. j steps of 3x3 erosion);
///  - the split hierarchy: a node is one connected piece appearing at level `level`, staying one
///    piece up to its last level `last`; its children are its pieces at level last + 1 (none when
///    it vanishes there). Levels above max_erosion_iterations are never reached, so a node whose
///    range reaches the cap is a leaf;
///  - for each node and each level in [level, hi] (hi = min(last, max(level, cap))): the MEC of the
///    piece at that level and the most frequent mask value under it (the detection's label).
/// A query for delta_s walks the hierarchy exactly as the fast per-segment erosion does (the same
/// probes of the same binary search over the same MECs), so it returns the same segments, in
/// the same order, with the same bits (tests/pipeline/method/erosion_tree_test.cc).
///
/// Other rules (box_threshold, or a global stop) have no such structure here: their tree keeps
/// the mask and its queries run ErodeSegments / DetectVessels on it.
///
/// A tree is immutable after Build and safe to query from several threads.

#include <opencv2/core.hpp>
#include <vector>

#include "pipeline/method/circle.h"
#include "pipeline/method/eroded_segment.h"
#include "pipeline/method/pipeline_config.h"

namespace bifurc {

/// Erosion tree of one mask (see the file comment).
class ErosionTree {
 public:
  /// What a piece is at one erosion level.
  struct Level {
    Circle mec;     ///< MEC of the piece's pixels above the level (frame pixel coordinates)
    int label = 0;  ///< most frequent mask value under them (ties: the smallest value)
  };

  /// One piece of the split hierarchy.
  struct Node {
    int level = 0;         ///< erosion level where the piece appears (0: a segment of the mask)
    int hi = 0;            ///< last level it can stop at: min(last, max(level, cap))
    bool capped = false;   ///< hi >= max_erosion_iterations: it stops there (unconverged) at the latest
    int levels_begin = 0;  ///< levels()[levels_begin + j - level] is level j, for j in [level, hi]
    int children_begin = 0, children_end = 0;  ///< its pieces at level last + 1 (node indices)
    int segment = 0;       ///< which segment of the mask it belongs to
    int seed = 0;          ///< one of its pixels (index into the segment's local grid)
  };

  /// Where one piece stops for a given delta_s (one ErodedSegment, without its pixels).
  struct Stop {
    int node = 0;           ///< index into nodes()
    int iterations = 0;     ///< the erosion level it stops at
    bool converged = true;  ///< false when stopped by max_erosion_iterations
    const Level* at = nullptr;  ///< MEC and label at that level (points into the tree)
  };

  /// Builds the tree of `mask` (CV_8U or CV_16U, non-zero = vessel) for the config's
  /// erosion_rule, erosion_stop and max_erosion_iterations; delta_s_px and delta_n_px are not
  /// read. For rules other than erode + per_segment the tree only keeps (shares) the mask.
  static ErosionTree Build(const cv::Mat& mask, const PipelineConfig& config);

  /// True when the tree holds the hierarchy (erode + per_segment), false when it falls back.
  bool exact() const { return exact_; }
  /// Number of segments of the mask before erosion.
  int segments_before() const { return segments_before_; }
  /// The mask it was built from (fallback trees only; shared, not copied; empty when exact).
  const cv::Mat& mask() const { return mask_; }
  /// Nodes; the first segments_before() are the segments themselves, in ErodeSegments' order.
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<Level>& levels() const { return levels_; }

  /// Whether `config` has the erosion_rule, erosion_stop and max_erosion_iterations the tree was
  /// built for (queries check it).
  bool BuiltFor(const PipelineConfig& config) const;

  /// The pieces erosion stops at for `delta_s_px` (and what a vanishing piece gives), in
  /// ErodeSegments' order. Exact trees only.
  std::vector<Stop> Stops(double delta_s_px, ErosionVanishing vanishing = ErosionVanishing::kDrop) const;

  /// The pixels of a stop: CV_8U, 255 on the piece at its level, covering the returned rect of
  /// the frame (ErodedSegment::pixels and roi). Exact trees only.
  cv::Mat StopPixels(const Stop& stop, cv::Rect* roi) const;

 private:
  // A segment of the mask: its local grid (one pixel of background border), its pixels as row
  // runs of that grid, and their chessboard distances in run order.
  struct Segment {
    cv::Point origin;  // frame position of grid (0,0)
    int width = 0, height = 0;
    std::vector<int> runs;          // y, x0, x1 (grid coordinates) per run
    std::vector<uint16_t> dist;     // per pixel, in run order
  };

  void Walk(int node, double delta_s_px, bool keep_last, std::vector<Stop>* out) const;

  bool exact_ = false;
  ErosionRule rule_ = ErosionRule::kErode;
  ErosionStop stop_ = ErosionStop::kPerSegment;
  int cap_ = 0;
  int segments_before_ = 0;
  cv::Mat mask_;
  std::vector<Segment> segments_;
  std::vector<Node> nodes_;
  std::vector<Level> levels_;
};

/// ErodeSegments over a tree: equal to ErodeSegments(tree.mask(), config, segments_before) for
/// every delta_s_px (config's other erosion keys must be the tree's: checked).
std::vector<ErodedSegment> ErodeSegments(const ErosionTree& tree, const PipelineConfig& config,
                                         int* segments_before = nullptr);

}  // namespace bifurc
