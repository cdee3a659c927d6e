#include "pipeline/diagnosis/attribution.h"

#include <algorithm>
#include <map>
#include <opencv2/imgproc.hpp>

#include "pipeline/core/check.h"
#include "pipeline/method/erosion.h"

namespace bifurc {

namespace {

// Per-label pixel counts of several sets (regions, components) in one flat table, or in maps
// when the label ids are too large for one.
class Histograms {
 public:
  Histograms(int sets, int max_label) : sets_(sets), width_(max_label + 1) {
    flat_ = static_cast<size_t>(sets_) * width_ <= (size_t{1} << 22);
    if (flat_) counts_.assign(static_cast<size_t>(sets_) * width_, 0);
    else maps_.resize(sets_);
  }
  void Add(int set, int label) {
    if (flat_) ++counts_[static_cast<size_t>(set) * width_ + label];
    else ++maps_[set][label];
  }
  // The set's labels with their counts, most first (ties: the smaller label).
  std::vector<std::pair<int, int>> Of(int set) const {
    std::vector<std::pair<int, int>> out;
    if (flat_) {
      for (int l = 0; l < width_; ++l)
        if (const int n = counts_[static_cast<size_t>(set) * width_ + l]) out.emplace_back(l, n);
    } else {
      for (const auto& [l, n] : maps_[set]) out.emplace_back(l, n);
    }
    std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
    return out;
  }

 private:
  int sets_, width_;
  bool flat_;
  std::vector<int> counts_;
  std::vector<std::map<int, int>> maps_;
};

Attribution FromCounts(const std::vector<std::pair<int, int>>& counts) {
  Attribution a;
  for (const auto& [l, n] : counts) a.pixels += n;
  for (size_t i = 0; i < counts.size() && i < 3; ++i)
    a.vessels.push_back({counts[i].first, counts[i].second, a.pixels > 0 ? double(counts[i].second) / a.pixels : 0.0});
  return a;
}

// The region (0-based) under the first pixel of a piece; `regions` covers `box` of the frame.
int RegionOf(const cv::Mat& regions, const cv::Rect& box, const cv::Mat& pixels, const cv::Rect& roi) {
  for (int y = 0; y < pixels.rows; ++y) {
    const uint8_t* p = pixels.ptr<uint8_t>(y);
    for (int x = 0; x < pixels.cols; ++x) {
      const int fx = roi.x + x - box.x, fy = roi.y + y - box.y;
      if (p[x] && fx >= 0 && fy >= 0 && fx < regions.cols && fy < regions.rows) return regions.at<int>(fy, fx) - 1;
    }
  }
  return -1;
}

}  // namespace

double Attribution::ShareOf(int v) const {
  for (const VesselShare& s : vessels)
    if (s.vessel == v) return s.share;
  return 0;
}

const VesselInFrame* FrameAttribution::Vessel(int v) const {
  for (const VesselInFrame& x : vessels)
    if (x.vessel == v) return &x;
  return nullptr;
}

Attribution AttributePixels(const cv::Mat& labels, const cv::Mat& pixels, const cv::Rect& roi) {
  std::map<int, int> counts;
  for (int y = 0; y < pixels.rows; ++y) {
    const int fy = roi.y + y;
    if (fy < 0 || fy >= labels.rows) continue;
    const uint8_t* p = pixels.ptr<uint8_t>(y);
    const uint16_t* l = labels.ptr<uint16_t>(fy);
    for (int x = 0; x < pixels.cols; ++x) {
      const int fx = roi.x + x;
      if (p[x] && fx >= 0 && fx < labels.cols) ++counts[l[fx]];
    }
  }
  std::vector<std::pair<int, int>> v(counts.begin(), counts.end());
  std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return FromCounts(v);
}

cv::Rect NonZeroBox(const cv::Mat& labels, const cv::Mat& mask) {
  int x0 = labels.cols, y0 = labels.rows, x1 = -1, y1 = -1;
  for (int y = 0; y < labels.rows; ++y) {
    const uint16_t* l = labels.ptr<uint16_t>(y);
    const uint8_t* m = mask.ptr<uint8_t>(y);
    int first = -1, last = -1;
    for (int x = 0; x < labels.cols; ++x)
      if (l[x] | m[x]) {
        if (first < 0) first = x;
        last = x;
      }
    if (first < 0) continue;
    x0 = std::min(x0, first), x1 = std::max(x1, last), y0 = std::min(y0, y), y1 = y;
  }
  return x1 < 0 ? cv::Rect() : cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
}

int MaskRegions(const cv::Mat& mask, const cv::Rect& box, cv::Mat* regions, cv::Mat* stats) {
  if (box.area() == 0) {
    *regions = cv::Mat();
    return 0;
  }
  cv::Mat centroids, local_stats;
  const int n = cv::connectedComponentsWithStats(mask(box) != 0, *regions, stats ? *stats : local_stats, centroids, 8,
                                                 CV_32S) - 1;
  return n;
}

FrameAttribution AttributeFrame(const cv::Mat& labels, const cv::Mat& mask, const ErosionTree* tree,
                                const FrameDetections& detections, const PipelineConfig& config, bool pieces) {
  BIFURC_CHECK(labels.type() == CV_16UC1 && mask.type() == CV_8UC1 && labels.size() == mask.size());
  FrameAttribution f;
  // Regions of the mask and components of the exact vessel mask, inside the box of every
  // non-zero pixel of either (most of a frame is background).
  const cv::Rect box = NonZeroBox(labels, mask);
  f.box = box;
  cv::Mat regions, exact, stats, centroids;
  const int n_regions = MaskRegions(mask, box, &regions, &stats);
  const int n_exact = box.area() ? cv::connectedComponents(labels(box) != 0, exact, 8, CV_32S) - 1 : 0;
  double max_label = 0;
  if (box.area()) cv::minMaxLoc(labels(box), nullptr, &max_label);
  const int ml = static_cast<int>(max_label);
  // One pass: each region's labels, each exact component's labels, each vessel's regions.
  Histograms region_labels(n_regions + 1, ml), exact_labels(n_exact + 1, ml);
  std::vector<int> true_px(ml + 1, 0), covered(ml + 1, 0);
  std::map<int, std::map<int, int>> vessel_regions;  // vessel -> region -> covered pixels
  for (int y = 0; y < box.height; ++y) {
    const uint16_t* l = labels.ptr<uint16_t>(box.y + y) + box.x;
    const uint8_t* m = mask.ptr<uint8_t>(box.y + y) + box.x;
    const int* r = regions.ptr<int>(y);
    const int* e = exact.ptr<int>(y);
    for (int x = 0; x < box.width; ++x) {
      if (l[x]) {
        ++true_px[l[x]];
        exact_labels.Add(e[x], l[x]);
      }
      if (!m[x]) continue;
      region_labels.Add(r[x], l[x]);
      if (l[x]) {
        ++covered[l[x]];
        ++vessel_regions[l[x]][r[x]];
      }
    }
  }
  std::vector<int> region_px(n_regions + 1, 0);
  f.regions.resize(n_regions);
  for (int i = 1; i <= n_regions; ++i) {
    f.regions[i - 1].of = FromCounts(region_labels.Of(i));
    region_px[i] = f.regions[i - 1].of.pixels;
    f.regions[i - 1].box = cv::Rect(box.x + stats.at<int>(i, cv::CC_STAT_LEFT), box.y + stats.at<int>(i, cv::CC_STAT_TOP),
                                    stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
  }
  // Each exact component's majority vessel, and each vessel's component by its pixels.
  std::map<int, std::pair<int, int>> vessel_component;  // vessel -> (component, pixels)
  for (int c = 1; c <= n_exact; ++c)
    for (const auto& [v, n] : exact_labels.Of(c)) {
      auto it = vessel_component.find(v);
      if (it == vessel_component.end() || n > it->second.second) vessel_component[v] = {c - 1, n};
    }
  for (int v = 1; v <= ml; ++v) {
    if (true_px[v] == 0 && covered[v] == 0) continue;
    VesselInFrame x;
    x.vessel = v;
    x.true_pixels = true_px[v];
    x.covered = covered[v];
    int best = -1, best_n = 0;
    for (const auto& [r, n] : vessel_regions[v])
      if (n > best_n) best = r, best_n = n;
    if (best > 0) {
      x.region = best - 1;
      x.region_iou = double(best_n) / (region_px[best] + true_px[v] - best_n);
    }
    if (vessel_component.count(v)) x.exact_component = vessel_component[v].first;
    f.vessels.push_back(x);
  }
  if (!pieces) return f;

  // The pieces erosion stops at: from the tree when it has the hierarchy, else eroded again.
  auto add_piece = [&](PieceFate fate, const cv::Mat& px, const cv::Rect& roi, const Circle& mec, int iterations,
                       bool converged) {
    PieceAttribution p;
    p.fate = fate;
    p.of = AttributePixels(labels, px, roi);
    p.mec = mec;
    p.iterations = iterations;
    p.converged = converged;
    p.region = RegionOf(regions, box, px, roi);
    f.pieces.push_back(std::move(p));
  };
  const bool exact_tree = tree != nullptr && tree->exact() && tree->BuiltFor(config);
  if (exact_tree) {
    for (const ErosionTree::Stop& s : tree->Stops(config.delta_s_px, config.erosion_vanishing)) {
      cv::Rect roi;
      const cv::Mat px = tree->StopPixels(s, &roi);
      add_piece(s.at->mec.radius_px < config.delta_n_px ? PieceFate::kBelowNoise : PieceFate::kDetected, px, roi,
                s.at->mec, s.iterations, s.converged);
    }
  } else {
    const cv::Mat& source = tree != nullptr && !tree->mask().empty() ? tree->mask() : mask;
    for (const ErodedSegment& s : ErodeSegments(source, config))
      add_piece(s.mec.radius_px < config.delta_n_px ? PieceFate::kBelowNoise : PieceFate::kDetected, s.pixels, s.roi,
                s.mec, s.iterations, s.converged);
  }
  for (size_t i = 0; i < f.pieces.size(); ++i)
    if (f.pieces[i].fate == PieceFate::kDetected) {
      f.pieces[i].detection = static_cast<int>(f.detection_piece.size());
      f.detection_piece.push_back(static_cast<int>(i));
    }
  BIFURC_CHECK_MSG(f.detection_piece.size() == detections.detections.size(),
                   "AttributeFrame: " << f.detection_piece.size() << " detected pieces for "
                                      << detections.detections.size() << " detections");
  // What `drop` loses: the pieces keep_last would detect at their last level.
  if (exact_tree && config.erosion_vanishing == ErosionVanishing::kDrop)
    for (const ErosionTree::Stop& s : tree->Stops(config.delta_s_px, ErosionVanishing::kKeepLast)) {
      const ErosionTree::Node& n = tree->nodes()[s.node];
      if (s.converged || n.capped || n.children_begin != n.children_end) continue;
      cv::Rect roi;
      const cv::Mat px = tree->StopPixels(s, &roi);
      add_piece(PieceFate::kVanished, px, roi, s.at->mec, s.iterations, false);
    }
  return f;
}

}  // namespace bifurc
