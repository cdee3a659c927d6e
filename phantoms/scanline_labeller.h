#pragma once
/// @file
/// The scanline walk of the label masks: Phantom::LabelMask (phantoms/phantom.h) and the deformed
/// masks of PhantomAcousticScene (sim/ultrasound/phantom_scene.h) both label an image column by
/// column from the vessel crossings of its scanline, and differ only in which label a pixel
/// inside a vessel tree gets. This header owns the walk; each caller owns its label rule.
/// Header-only so that the caller's rule inlines into the per-pixel loop.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "phantoms/scene.h"

namespace bifurc {

/// The pixels of one scanline between two consecutive vessel crossings, inside a vessel tree.
struct ScanlineRun {
  int tree = -1;        ///< the vessel tree (of those the ray is inside, the lowest index)
  int v0 = 0;           ///< first pixel row, >= 0
  int v1 = -1;          ///< last pixel row (inclusive), < height; v1 < v0: no pixel
  int entry_label = 0;  ///< structure id through which the ray entered `tree` (or, if the
                        ///< scanline starts inside it, of the crossing where it first leaves)
  int entry_hit = -1;   ///< index in `hits` of that crossing
  int exit_label = 0;   ///< structure id of the crossing ending the run if it is of `tree`, else 0
  /// The run lies in one vessel: `tree` has one vessel, or the ray enters and leaves it through
  /// the same one. Then entry_label (or, when 0, the tree's first vessel) labels every pixel.
  bool single = false;
};

/// Walks the scanlines of one mask: pixel row v of a column lies at distance v * spacing_axial_m
/// along the scanline's unit direction from its origin (row 0), rows 0 .. height_px - 1.
class ScanlineLabeller {
 public:
  /// `scene` must outlive the labeller. Preconditions: height_px > 0, spacing_axial_m > 0.
  ScanlineLabeller(const PhantomScene& scene, int height_px, double spacing_axial_m)
      : scene_(scene),
        height_px_(height_px),
        spacing_m_(spacing_axial_m),
        depth_(scene.trees.size()),
        entry_label_(scene.trees.size()),
        entry_hit_(scene.trees.size()) {}

  /// Calls fill(const ScanlineRun&) for every run of the column inside a vessel tree, in order
  /// of depth, and stops at the image depth. `hits`: the vessel crossings of the whole ray
  /// (from the origin to infinity, so that a column starting inside a lumen is known), sorted
  /// by distance.
  template <typename Fill>
  void Walk(const std::vector<RayHit>& hits, Fill&& fill) {
    const int num_trees = static_cast<int>(depth_.size());
    // Initial state per tree: inside if that tree's first crossing leaves it.
    std::fill(depth_.begin(), depth_.end(), 0);
    std::fill(entry_label_.begin(), entry_label_.end(), 0);
    std::fill(entry_hit_.begin(), entry_hit_.end(), -1);
    std::vector<bool> seen(num_trees, false);
    for (size_t k = 0; k < hits.size(); ++k) {
      const RayHit& h = hits[k];
      if (seen[h.tree]) continue;
      seen[h.tree] = true;
      if (!h.entering) {
        depth_[h.tree] = 1;
        entry_label_[h.tree] = h.structure_id;
        entry_hit_[h.tree] = static_cast<int>(k);
      }
    }
    // Walk the intervals between crossings and hand over the pixels they cover.
    double t_prev = 0;
    for (size_t k = 0; k <= hits.size(); ++k) {
      const double t_next = k < hits.size() ? hits[k].distance_m : std::numeric_limits<double>::infinity();
      int tree_in = -1;
      for (int ti = 0; ti < num_trees; ++ti)
        if (depth_[ti] > 0) {
          tree_in = ti;
          break;
        }
      if (tree_in >= 0) {
        ScanlineRun run;
        run.tree = tree_in;
        // The rows whose sample lies in [t_prev, t_next).
        run.v0 = std::max(0, static_cast<int>(std::ceil(t_prev / spacing_m_)));
        const double v_end = t_next / spacing_m_;
        run.v1 = std::isfinite(v_end) ? static_cast<int>(std::ceil(v_end)) - 1 : height_px_ - 1;
        if (std::isfinite(v_end) && run.v1 >= 0 && run.v1 * spacing_m_ >= t_next) --run.v1;
        run.v1 = std::min(run.v1, height_px_ - 1);
        run.entry_label = entry_label_[tree_in];
        run.entry_hit = entry_hit_[tree_in];
        run.exit_label = k < hits.size() && hits[k].tree == tree_in ? hits[k].structure_id : 0;
        run.single = scene_.trees[tree_in].vessels.size() == 1 ||
                     (run.entry_label != 0 && run.entry_label == run.exit_label);
        fill(run);
      }
      if (k == hits.size()) break;
      const RayHit& h = hits[k];
      if (h.entering) {
        if (depth_[h.tree]++ == 0) {
          entry_label_[h.tree] = h.structure_id;
          entry_hit_[h.tree] = static_cast<int>(k);
        }
      } else {
        depth_[h.tree] = std::max(0, depth_[h.tree] - 1);
      }
      t_prev = t_next;
      // Below the image: no later run has a pixel.
      if (t_prev > height_px_ * spacing_m_) break;
    }
  }

 private:
  const PhantomScene& scene_;
  int height_px_;
  double spacing_m_;
  std::vector<int> depth_, entry_label_, entry_hit_;  // per tree, reused column to column
};

}  // namespace bifurc
