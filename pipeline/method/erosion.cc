#include "pipeline/method/erosion.h"

#include <algorithm>
#include <cstring>
#include <opencv2/imgproc.hpp>

#include "pipeline/core/check.h"
#include "pipeline/method/erosion_tree.h"
#include "pipeline/core/small_helpers.h"

namespace bifurc {

namespace {

// A piece of a frame: a zero-bordered local binary image and the frame position of its (0,0).
struct Piece {
  cv::Mat bin;     // CV_8U 0/255 with at least one zero pixel of border on every side
  cv::Point origin;
  cv::Mat dist;    // chessboard distance to background (erode rule), same size as bin
};

// Splits a zero-bordered binary image into its 8-connected components, each re-bordered.
std::vector<Piece> SplitPieces(const cv::Mat& bin, cv::Point origin) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(bin, labels, stats, centroids, 8, CV_32S);
  std::vector<Piece> out;
  out.reserve(n > 1 ? n - 1 : 0);
  for (int c = 1; c < n; ++c) {
    const cv::Rect box(stats.at<int>(c, cv::CC_STAT_LEFT), stats.at<int>(c, cv::CC_STAT_TOP),
                       stats.at<int>(c, cv::CC_STAT_WIDTH), stats.at<int>(c, cv::CC_STAT_HEIGHT));
    Piece p;
    p.bin = cv::Mat::zeros(box.height + 2, box.width + 2, CV_8U);
    cv::Mat inner = p.bin(cv::Rect(1, 1, box.width, box.height));
    const cv::Mat lab = labels(box);
    for (int y = 0; y < box.height; ++y) {
      const int* l = lab.ptr<int>(y);
      uint8_t* d = inner.ptr<uint8_t>(y);
      for (int x = 0; x < box.width; ++x) d[x] = l[x] == c ? 255 : 0;
    }
    p.origin = origin + box.tl() - cv::Point(1, 1);
    out.push_back(std::move(p));
  }
  return out;
}

// Chessboard distance of every set pixel to the nearest background pixel (1 at the boundary).
cv::Mat ChessboardDistance(const cv::Mat& bin) {
  cv::Mat dist;
  cv::distanceTransform(bin, dist, cv::DIST_C, 3, CV_32F);
  return dist;
}

ErodedSegment Emit(const Piece& p, int iterations, bool converged, const Circle& mec) {
  ErodedSegment s;
  s.pixels = p.bin;
  s.roi = cv::Rect(p.origin, p.bin.size());
  s.mec = mec;
  s.iterations = iterations;
  s.converged = converged;
  return s;
}

// The next erosion level of one piece (already split off from the rest of the frame).
cv::Mat NextLevel(const Piece& p, int next_iteration, ErosionRule rule) {
  if (rule == ErosionRule::kErode) {
    cv::Mat next;
    cv::threshold(p.dist, next, next_iteration, 255, cv::THRESH_BINARY);
    next.convertTo(next, CV_8U);
    return next;
  }
  return ErodeOnce(p.bin, rule);
}

// Per-segment erosion: depth-first over pieces, each stopping on its own MEC radius.
void ErodePerSegment(Piece piece, int iteration, const PipelineConfig& cfg,
                     std::vector<ErodedSegment>* out) {
  const Circle mec = MinEnclosingCircleOfMask(piece.bin, piece.origin);
  if (mec.radius_px < cfg.delta_s_px) {
    out->push_back(Emit(piece, iteration, true, mec));
    return;
  }
  if (iteration >= cfg.max_erosion_iterations) {
    out->push_back(Emit(piece, iteration, false, mec));
    return;
  }
  if (cfg.erosion_rule == ErosionRule::kErode && piece.dist.empty())
    piece.dist = ChessboardDistance(piece.bin);
  const cv::Mat next = NextLevel(piece, iteration + 1, cfg.erosion_rule);
  if (cfg.erosion_rule == ErosionRule::kBoxThreshold && cv::countNonZero(next != piece.bin) == 0) {
    out->push_back(Emit(piece, iteration, false, mec));  // fixed point of the majority filter
    return;
  }
  std::vector<Piece> children = SplitPieces(next, piece.origin);
  if (children.empty() && cfg.erosion_vanishing == ErosionVanishing::kKeepLast) {
    out->push_back(Emit(piece, iteration, false, mec));  // it erodes away: keep its last level
    return;
  }
  for (Piece& child : children) {
    if (cfg.erosion_rule == ErosionRule::kErode) {
      // The child's distances are the parent's (erosion levels nest), restricted to the child.
      const cv::Rect in_parent(child.origin - piece.origin, child.bin.size());
      child.dist = cv::Mat::zeros(child.bin.size(), CV_32F);
      piece.dist(in_parent).copyTo(child.dist, child.bin);
    }
    ErodePerSegment(std::move(child), iteration + 1, cfg, out);
  }
}

// Global erosion: the whole frame steps together until every segment is below delta_s.
// `padded` is the frame with one pixel of zero border, its (0,0) at frame (-1,-1).
void ErodeGlobal(const cv::Mat& padded, const PipelineConfig& cfg,
                 std::vector<ErodedSegment>* out) {
  const cv::Point origin(-1, -1);
  cv::Mat dist;
  if (cfg.erosion_rule == ErosionRule::kErode) dist = ChessboardDistance(padded);
  cv::Mat level = padded;
  for (int it = 0;; ++it) {
    std::vector<Piece> pieces = SplitPieces(level, origin);
    std::vector<Circle> mecs;
    double max_r = 0;
    for (const Piece& p : pieces) {
      mecs.push_back(MinEnclosingCircleOfMask(p.bin, p.origin));
      max_r = std::max(max_r, mecs.back().radius_px);
    }
    cv::Mat next;
    bool fixed_point = false;
    const bool done = pieces.empty() || max_r < cfg.delta_s_px;
    if (!done && it < cfg.max_erosion_iterations) {
      if (cfg.erosion_rule == ErosionRule::kErode) {
        cv::threshold(dist, next, it + 1, 255, cv::THRESH_BINARY);
        next.convertTo(next, CV_8U);
      } else {
        next = ErodeOnce(level, cfg.erosion_rule);
        fixed_point = cv::countNonZero(next != level) == 0;
      }
    }
    if (done || it >= cfg.max_erosion_iterations || fixed_point) {
      for (size_t i = 0; i < pieces.size(); ++i)
        out->push_back(Emit(pieces[i], it, done, mecs[i]));
      return;
    }
    // keep_last: a piece with no pixel left at the next level is emitted at this one.
    if (cfg.erosion_vanishing == ErosionVanishing::kKeepLast)
      for (size_t i = 0; i < pieces.size(); ++i) {
        const Piece& p = pieces[i];
        const cv::Rect in_level(p.origin - origin, p.bin.size());
        cv::Mat kept;
        cv::bitwise_and(next(in_level), p.bin, kept);
        if (cv::countNonZero(kept) == 0) out->push_back(Emit(p, it, false, mecs[i]));
      }
    level = next;
  }
}


// ---------------------------------------------------------------------------------------------
// Fast exact path for erosion_rule = erode with per-segment stopping (the presets' reading).
//
// Level j of a segment is S_j = {chessboard distance > j}. Within a range of levels where a
// piece stays one connected component, its MEC radius is non-increasing in j (S_{j+1} is a
// subset of S_j), so the first level below delta_s is found by binary search; the levels where
// the piece splits or vanishes come from one bottom-up union-find pass over its pixels in
// decreasing distance order. The result equals the level-by-level recursion (tested).
// Buffers reused across segments and frames. Between uses, dist/eff/mark are all zero and parent
// all -1 over their whole length, so a segment's grid needs no clearing: each use restores the
// pixels it touched.
struct ErosionWorkspace {
  std::vector<uint16_t> dist, eff;
  std::vector<int> parent, size;
  std::vector<uint8_t> mark;
  std::vector<int> lo, hi;
  std::vector<cv::Point> points;
  std::vector<uint16_t> row_tmp;
  void Reserve(size_t n) {
    if (dist.size() >= n) return;
    dist.resize(n, 0), eff.resize(n, 0), parent.resize(n, -1), size.resize(n, 0), mark.resize(n, 0);
  }
};

// Where FastPerSegment writes when it builds an erosion tree (ErosionTree::Build) instead of
// eroding for one delta_s.
struct TreeSink {
  const cv::Mat* mask;                      // the frame's mask (labels of the levels)
  std::vector<ErosionTree::Node>* nodes;
  std::vector<ErosionTree::Level>* levels;
  std::vector<uint16_t>* dist;              // the segment's distances, in run order
  int segment;                              // its index, and the index of its root node
};

class FastPerSegment {
 public:
  struct Run {
    int y, x0, x1;  // pixels [x0, x1) of row y
  };

  // Erodes one segment for cfg.delta_s_px into `out`, or, with `tree`, records the segment's
  // whole split hierarchy there (`out` unused).
  FastPerSegment(const std::vector<Run>& runs, const cv::Rect& box, const PipelineConfig& cfg,
                 ErosionWorkspace* ws, std::vector<ErodedSegment>* out, TreeSink* tree = nullptr)
      : cfg_(cfg), out_(out), tree_(tree), w_(box.width + 2), h_(box.height + 2),
        row_mul_((uint64_t{1} << 32) / static_cast<uint64_t>(w_) + 1), origin_(box.x - 1, box.y - 1), dist_(ws->dist), eff_(ws->eff), parent_(ws->parent),
        size_(ws->size), mark_(ws->mark), lo_(ws->lo), hi_(ws->hi), points_(ws->points),
        row_tmp_(ws->row_tmp) {
    // Local grid with one pixel of background border; chessboard distance by two passes.
    ws->Reserve(static_cast<size_t>(w_) * h_);
    const uint16_t kFar = 0x7FFF;  // above any distance, and +1 does not overflow
    std::vector<int> pixels;
    for (const Run& r : runs)
      for (int x = r.x0; x < r.x1; ++x) {
        const int i = (r.y - box.y + 1) * w_ + (x - box.x + 1);
        dist_[i] = kFar;
        pixels.push_back(i);
      }
    // Chamfer passes with unit weights (exact chessboard distance). Each row takes the minimum
    // over the three neighbours of the previous row (vectorisable), then a running scan along
    // the row; background stays 0.
    std::vector<uint16_t>& t = row_tmp_;
    t.resize(w_);
    for (int y = 1; y < h_ - 1; ++y) {
      const uint16_t* prev = &dist_[(y - 1) * w_];
      uint16_t* cur = &dist_[y * w_];
      for (int x = 1; x < w_ - 1; ++x)
        t[x] = static_cast<uint16_t>(std::min(std::min(prev[x - 1], prev[x]), prev[x + 1]) + 1);
      int run = 0;
      for (int x = 1; x < w_ - 1; ++x) {
        const int v = cur[x] ? std::min<int>(t[x], run + 1) : 0;
        cur[x] = static_cast<uint16_t>(v);
        run = v;
      }
    }
    for (int y = h_ - 2; y >= 1; --y) {
      const uint16_t* next = &dist_[(y + 1) * w_];
      uint16_t* cur = &dist_[y * w_];
      for (int x = 1; x < w_ - 1; ++x)
        t[x] = static_cast<uint16_t>(std::min(std::min(next[x - 1], next[x]), next[x + 1]) + 1);
      int run = 0;
      for (int x = w_ - 2; x >= 1; --x) {
        const int v = cur[x] ? std::min<int>(std::min<int>(cur[x], t[x]), run + 1) : 0;
        cur[x] = static_cast<uint16_t>(v);
        run = v;
      }
    }
    if (tree_) {
      tree_->dist->reserve(pixels.size());
      for (int i : pixels) tree_->dist->push_back(dist_[i]);
      ProcessTree(tree_->segment, pixels, 0);
    } else {
      Process(pixels, 0);
    }
    for (int i : pixels) dist_[i] = 0;  // restore the workspace invariant
  }

 private:
  // i / w_ by a multiply: exact for every grid index (i < 2^17, w_ < 2^9; see row_mul_).
  int Row(int i) const { return static_cast<int>((static_cast<uint64_t>(i) * row_mul_) >> 32); }

  int Find(int i) { return internal::FindRoot(parent_, i); }

  // Row extremes of the piece for every level: lo_[y * levels_ + j] is the leftmost x of row y
  // with dist > j (suffix minima over distance), hi_ the rightmost.
  void BuildRowExtremes(const std::vector<int>& pixels) {
    levels_ = 1;
    for (int i : pixels) levels_ = std::max<int>(levels_, dist_[i]);
    lo_.assign(static_cast<size_t>(h_) * levels_, w_);
    hi_.assign(static_cast<size_t>(h_) * levels_, -1);
    for (int i : pixels) {
      const int y = Row(i), x = i - y * w_, j = dist_[i] - 1;
      lo_[y * levels_ + j] = std::min(lo_[y * levels_ + j], x);
      hi_[y * levels_ + j] = std::max(hi_[y * levels_ + j], x);
    }
    for (int y = 0; y < h_; ++y)
      for (int j = levels_ - 2; j >= 0; --j) {
        lo_[y * levels_ + j] = std::min(lo_[y * levels_ + j], lo_[y * levels_ + j + 1]);
        hi_[y * levels_ + j] = std::max(hi_[y * levels_ + j], hi_[y * levels_ + j + 1]);
      }
  }

  // MEC of the piece's pixels above `level`, from the row extremes (the hull's support).
  Circle MecAbove(int level) {
    points_.clear();
    if (level < levels_) {
      for (int y = 0; y < h_; ++y) {
        const int lo = lo_[y * levels_ + level], hi = hi_[y * levels_ + level];
        if (hi < 0) continue;
        points_.emplace_back(origin_.x + lo, origin_.y + y);
        if (hi != lo) points_.emplace_back(origin_.x + hi, origin_.y + y);
      }
    }
    BIFURC_CHECK(!points_.empty());
    return MinEnclosingCircle(points_);
  }

  // Number of 8-connected components of {dist > j} within `pixels` for every j >= level (index
  // j - level), from Euler numbers by Gray's bit quads (4E = Q1 - Q3 - 2 QD, one pass over the
  // 2x2 windows for all levels at once). Exact when the piece has no holes: a hole in a level
  // set of a hole-free segment would be a region within chessboard distance j of the outside
  // yet enclosed by pixels farther than j, which cannot be, so C = E at every level. Returns an
  // empty vector when E at `level` is not 1 (the piece has holes); the caller then counts
  // components by union-find.
  std::vector<int> EulerCounts(const std::vector<int>& pixels, int level) {
    int dmax = level, x0 = w_, x1 = 0, y0 = h_, y1 = 0;
    for (int i : pixels) {
      eff_[i] = dist_[i];
      dmax = std::max<int>(dmax, dist_[i]);
      const int y = Row(i), x = i - y * w_;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
    std::vector<int> diff(dmax + 2, 0);
    for (int y = y0 - 1; y <= y1; ++y) {
      const uint16_t* top = &eff_[y * w_];
      const uint16_t* bot = &eff_[(y + 1) * w_];
      for (int x = x0 - 1; x <= x1; ++x) {
        if ((top[x] | top[x + 1] | bot[x] | bot[x + 1]) == 0) continue;
        // Keys value * 4 + position (0 top-left, 1 top-right, 2 bottom-left, 3 bottom-right),
        // sorted ascending by a branch-free network.
        int k0 = top[x] * 4, k1 = top[x + 1] * 4 + 1, k2 = bot[x] * 4 + 2, k3 = bot[x + 1] * 4 + 3;
        auto order = [](int& a, int& b) {
          const int lo = std::min(a, b), hi = std::max(a, b);
          a = lo, b = hi;
        };
        order(k0, k1), order(k2, k3), order(k0, k2), order(k1, k3), order(k1, k2);
        const int s0 = k0 >> 2, s1 = k1 >> 2, s2 = k2 >> 2, s3 = k3 >> 2;
        diff[s0] -= 1, diff[s1] += 1;  // three set: Q3 on [s0, s1)
        if ((k2 & 3) + (k3 & 3) == 3) diff[s1] -= 2, diff[s2] += 2;  // diagonal: QD on [s1, s2)
        diff[s2] += 1, diff[s3] -= 1;  // one set: Q1 on [s2, s3)
      }
    }
    for (int i : pixels) eff_[i] = 0;
    std::vector<int> counts(dmax - level + 1, 0);
    int four_e = 0;
    for (int j = 0; j <= dmax; ++j) {
      four_e += diff[j];
      if (j >= level) counts[j - level] = four_e / 4;
    }
    if (counts[0] != 1) return {};
    return counts;
  }

  // Number of components of {dist > j} within `pixels` for every j >= level (index j - level).
  std::vector<int> ComponentCounts(const std::vector<int>& pixels, int level) {
    int dmax = level;
    for (int i : pixels) dmax = std::max<int>(dmax, dist_[i]);
    std::vector<std::vector<int>> by_dist(dmax + 1);
    for (int i : pixels) by_dist[dist_[i]].push_back(i);
    std::vector<int> counts(dmax - level + 1, 0);
    int comps = 0;
    for (int d = dmax; d > level; --d) {
      for (int i : by_dist[d]) {
        // Join the new pixel to its already-active neighbours (union by size).
        parent_[i] = i;
        size_[i] = 1;
        ++comps;
        int root = i;
        static const int kDy[] = {-1, -1, -1, 0, 0, 1, 1, 1}, kDx[] = {-1, 0, 1, -1, 1, -1, 0, 1};
        for (int k = 0; k < 8; ++k) {
          const int j = i + kDy[k] * w_ + kDx[k];
          if (parent_[j] < 0) continue;
          int rj = Find(j);
          if (rj == root) continue;
          if (size_[rj] < size_[root]) std::swap(rj, root);
          parent_[root] = rj;
          size_[rj] += size_[root];
          root = rj;
          --comps;
        }
      }
      counts[d - 1 - level] = comps;  // components of {dist >= d} = S_{d-1}
    }
    for (int i : pixels) parent_[i] = -1;
    return counts;
  }

  void Emit(const std::vector<int>& pixels, int level, const Circle& mec, bool converged) {
    ErodedSegment s;
    s.pixels = cv::Mat::zeros(h_, w_, CV_8U);
    for (int i : pixels)
      if (dist_[i] > level) s.pixels.data[i] = 255;
    s.roi = cv::Rect(origin_, cv::Size(w_, h_));
    s.mec = mec;
    s.iterations = level;
    s.converged = converged;
    out_->push_back(std::move(s));
  }

  // `pixels`: one connected component of S_level.
  void Process(std::vector<int> pixels, int level) {
    std::vector<int> counts = EulerCounts(pixels, level);
    if (counts.empty()) counts = ComponentCounts(pixels, level);
    // Last level of the range where the piece is still one component, capped.
    int last = level;
    while (last + 1 - level < static_cast<int>(counts.size()) && counts[last + 1 - level] == 1) ++last;
    const int hi = std::min(last, std::max(level, cfg_.max_erosion_iterations));
    BuildRowExtremes(pixels);
    Circle c = MecAbove(level);
    if (c.radius_px < cfg_.delta_s_px) return Emit(pixels, level, c, true);
    const Circle c_hi = hi > level ? MecAbove(hi) : c;
    if (c_hi.radius_px < cfg_.delta_s_px) {
      // Smallest j in (level, hi] with radius < delta_s.
      int lo = level, up = hi;
      Circle best = c_hi;
      while (up - lo > 1) {
        const int mid = (lo + up) / 2;
        const Circle m = MecAbove(mid);
        if (m.radius_px < cfg_.delta_s_px) up = mid, best = m;
        else lo = mid;
      }
      return Emit(pixels, up, best, true);
    }
    if (hi >= cfg_.max_erosion_iterations) return Emit(pixels, hi, c_hi, false);
    // The piece splits (or vanishes) at level last + 1: recurse into its components there.
    const int next = last + 1;
    bool any = false;
    ForEachComponentAbove(pixels, next, [&](std::vector<int> child) {
      any = true;
      Process(std::move(child), next);
    });
    if (!any && cfg_.erosion_vanishing == ErosionVanishing::kKeepLast) Emit(pixels, hi, c_hi, false);
  }

  // Calls f(component) for each 8-connected component of {dist > level} within `pixels`.
  template <typename F>
  void ForEachComponentAbove(const std::vector<int>& pixels, int level, F&& f) {
    for (int i : pixels) mark_[i] = dist_[i] > level ? 1 : 0;
    for (int seed : pixels) {
      if (!mark_[seed]) continue;
      std::vector<int> child{seed};
      mark_[seed] = 0;
      for (size_t q = 0; q < child.size(); ++q) {
        const int i = child[q];
        static const int kDy[] = {-1, -1, -1, 0, 0, 1, 1, 1}, kDx[] = {-1, 0, 1, -1, 1, -1, 0, 1};
        for (int k = 0; k < 8; ++k) {
          const int j = i + kDy[k] * w_ + kDx[k];
          if (mark_[j]) mark_[j] = 0, child.push_back(j);
        }
      }
      f(std::move(child));
    }
  }

  // Mask value under grid pixel i (the frame's mask through tree_).
  int LabelAt(int i) const {
    const int y = Row(i), x = i - y * w_;
    const cv::Mat& m = *tree_->mask;
    return m.depth() == CV_16U ? m.at<uint16_t>(origin_.y + y, origin_.x + x)
                               : m.at<uint8_t>(origin_.y + y, origin_.x + x);
  }

  // Tree mode: the same walk as Process, for every delta_s at once. Records the node of
  // `pixels` (one component of S_level) at `node_index`: its one-component range, the MEC and
  // dominant label at each level it can stop at, and, unless the cap ends it, its children.
  void ProcessTree(int node_index, std::vector<int> pixels, int level) {
    std::vector<int> counts = EulerCounts(pixels, level);
    if (counts.empty()) counts = ComponentCounts(pixels, level);
    int last = level;
    while (last + 1 - level < static_cast<int>(counts.size()) && counts[last + 1 - level] == 1) ++last;
    const int cap = cfg_.max_erosion_iterations;
    const int hi = std::min(last, std::max(level, cap));
    ErosionTree::Node node;
    node.level = level;
    node.hi = hi;
    node.capped = hi >= cap;
    node.levels_begin = static_cast<int>(tree_->levels->size());
    node.segment = tree_->segment;
    node.seed = pixels.front();
    // MECs at every level the node can stop at (Process probes a subset of these).
    BuildRowExtremes(pixels);
    const int n = hi - level + 1;
    for (int j = level; j <= hi; ++j) tree_->levels->push_back({MecAbove(j), 0});
    // Dominant labels at every level: a pixel at distance d belongs to levels j < d, so bucket
    // the pixels by their top level in [level, hi] and sweep down, adding them.
    std::vector<int> start(n + 1, 0), order(pixels.size());
    auto top = [&](int i) { return std::min<int>(dist_[i] - 1, hi) - level; };
    for (int i : pixels) ++start[top(i) + 1];
    for (int t = 0; t < n; ++t) start[t + 1] += start[t];
    {
      std::vector<int> fill(start.begin(), start.end() - 1);
      for (int i : pixels) order[fill[top(i)]++] = LabelAt(i);
    }
    std::vector<std::pair<int, int>> label_counts;  // (value, pixels)
    for (int t = n - 1; t >= 0; --t) {
      for (int k = start[t]; k < start[t + 1]; ++k) {
        auto it = std::find_if(label_counts.begin(), label_counts.end(),
                               [&](const std::pair<int, int>& c) { return c.first == order[k]; });
        if (it == label_counts.end()) label_counts.emplace_back(order[k], 1);
        else ++it->second;
      }
      int best = 0, best_n = 0;  // DominantLabel: most pixels, ties to the smallest value
      for (const auto& [value, count] : label_counts)
        if (count > best_n || (count == best_n && value < best)) best = value, best_n = count;
      (*tree_->levels)[node.levels_begin + t].label = best;
    }
    // Children: the components at level last + 1, found as Process finds them.
    std::vector<std::vector<int>> children;
    if (!node.capped) {
      ForEachComponentAbove(pixels, last + 1,
                            [&](std::vector<int> child) { children.push_back(std::move(child)); });
    }
    node.children_begin = static_cast<int>(tree_->nodes->size());
    node.children_end = node.children_begin + static_cast<int>(children.size());
    tree_->nodes->resize(node.children_end);
    (*tree_->nodes)[node_index] = node;
    for (size_t k = 0; k < children.size(); ++k)
      ProcessTree(node.children_begin + static_cast<int>(k), std::move(children[k]), last + 1);
  }

  const PipelineConfig& cfg_;
  std::vector<ErodedSegment>* out_;
  TreeSink* tree_;
  int w_, h_;
  uint64_t row_mul_;  // floor(2^32 / w_) + 1: floor(i * row_mul_ / 2^32) = i / w_ for i < 2^17
  cv::Point origin_;
  std::vector<uint16_t>& dist_;
  std::vector<uint16_t>& eff_;
  std::vector<int>& parent_;
  std::vector<int>& size_;
  std::vector<uint8_t>& mark_;
  int levels_ = 1;
  std::vector<int>& lo_;
  std::vector<int>& hi_;
  std::vector<cv::Point>& points_;
  std::vector<uint16_t>& row_tmp_;
};

// 8-connected components of a binary image as row runs (much cheaper than a labelled image
// for sparse vessel masks), each with its bounding box.
// Non-zero runs of one row of `T` pixels, skipping background a 64-bit word at a time.
template <typename T>
void RowRuns(const T* p, int cols, int y, std::vector<FastPerSegment::Run>* runs) {
  constexpr int kPerWord = 8 / sizeof(T);
  int x = 0;
  while (x < cols) {
    while (x + kPerWord <= cols) {
      uint64_t word;
      std::memcpy(&word, p + x, 8);
      if (word) break;
      x += kPerWord;
    }
    while (x < cols && !p[x]) ++x;
    if (x >= cols) break;
    const int x0 = x;
    while (x < cols && p[x]) ++x;
    runs->push_back({y, x0, x});
  }
}

// 8-connected components of the non-zero pixels (CV_8U or CV_16U) as row runs.
void RunComponents(const cv::Mat& binary, std::vector<std::vector<FastPerSegment::Run>>* comps,
                   std::vector<cv::Rect>* boxes) {
  using Run = FastPerSegment::Run;
  std::vector<Run> runs;
  std::vector<int> row_start(binary.rows + 1, 0);
  for (int y = 0; y < binary.rows; ++y) {
    row_start[y] = static_cast<int>(runs.size());
    if (binary.depth() == CV_16U) {
      RowRuns(binary.ptr<uint16_t>(y), binary.cols, y, &runs);
    } else {
      RowRuns(binary.ptr<uint8_t>(y), binary.cols, y, &runs);
    }
  }
  row_start[binary.rows] = static_cast<int>(runs.size());
  std::vector<int> parent(runs.size());
  for (size_t i = 0; i < runs.size(); ++i) parent[i] = static_cast<int>(i);
  auto find = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (int y = 1; y < binary.rows; ++y) {
    int b = row_start[y - 1];
    for (int a = row_start[y]; a < row_start[y + 1]; ++a) {
      // Runs of the previous row touching run a (8-connected: overlap after widening by one).
      while (b < row_start[y] && runs[b].x1 < runs[a].x0) ++b;
      for (int c = b; c < row_start[y] && runs[c].x0 <= runs[a].x1; ++c) {
        const int ra = find(a), rc = find(c);
        if (ra != rc) parent[ra] = rc;
      }
    }
  }
  std::vector<int> comp_of(runs.size(), -1);
  for (size_t i = 0; i < runs.size(); ++i) {
    const int r = find(static_cast<int>(i));
    if (comp_of[r] < 0) {
      comp_of[r] = static_cast<int>(comps->size());
      comps->emplace_back();
      boxes->push_back(cv::Rect(runs[i].x0, runs[i].y, 0, 0));
    }
    const int c = comp_of[r];
    (*comps)[c].push_back(runs[i]);
    cv::Rect& box = (*boxes)[c];
    const int x0 = std::min(box.x, runs[i].x0), x1 = std::max(box.x + box.width, runs[i].x1);
    const int y0 = std::min(box.y, runs[i].y), y1 = std::max(box.y + box.height, runs[i].y + 1);
    box = cv::Rect(x0, y0, x1 - x0, y1 - y0);
  }
}
}  // namespace

ErosionTree ErosionTree::Build(const cv::Mat& mask, const PipelineConfig& config) {
  BIFURC_CHECK(mask.type() == CV_8UC1 || mask.type() == CV_16UC1);
  ErosionTree t;
  t.rule_ = config.erosion_rule;
  t.stop_ = config.erosion_stop;
  t.cap_ = config.max_erosion_iterations;
  t.exact_ = config.erosion_rule == ErosionRule::kErode && config.erosion_stop == ErosionStop::kPerSegment;
  std::vector<std::vector<FastPerSegment::Run>> comps;
  std::vector<cv::Rect> boxes;
  RunComponents(mask, &comps, &boxes);
  t.segments_before_ = static_cast<int>(comps.size());
  if (!t.exact_) {
    t.mask_ = mask;
    return t;
  }
  // The segments' nodes come first, in ErodeSegments' order; their pieces follow.
  t.nodes_.resize(comps.size());
  t.segments_.resize(comps.size());
  thread_local ErosionWorkspace workspace;
  for (size_t c = 0; c < comps.size(); ++c) {
    Segment& seg = t.segments_[c];
    const cv::Rect& box = boxes[c];
    seg.origin = box.tl() - cv::Point(1, 1);
    seg.width = box.width + 2;
    seg.height = box.height + 2;
    for (const FastPerSegment::Run& r : comps[c])
      seg.runs.insert(seg.runs.end(), {r.y - seg.origin.y, r.x0 - seg.origin.x, r.x1 - seg.origin.x});
    TreeSink sink{&mask, &t.nodes_, &t.levels_, &seg.dist, static_cast<int>(c)};
    FastPerSegment(comps[c], box, config, &workspace, nullptr, &sink);
  }
  return t;
}

cv::Mat ErodeOnce(const cv::Mat& binary, ErosionRule rule) {
  BIFURC_CHECK(binary.type() == CV_8UC1);
  cv::Mat bin01;
  cv::threshold(binary, bin01, 0, 1, cv::THRESH_BINARY);
  cv::Mat sum;
  // 3x3 box sum with zero padding: pixels outside the image count as background.
  cv::boxFilter(bin01, sum, CV_16U, cv::Size(3, 3), cv::Point(-1, -1), false,
                cv::BORDER_CONSTANT);
  cv::Mat out;
  // erode: all 9 set; box_threshold: sum / 9 > 0.5, i.e. sum >= 5.
  const double keep_from = rule == ErosionRule::kErode ? 9 : 5;
  cv::threshold(sum, out, keep_from - 0.5, 255, cv::THRESH_BINARY);
  out.convertTo(out, CV_8U);
  return out;
}

std::vector<ErodedSegment> ErodeSegments(const cv::Mat& mask, const PipelineConfig& config,
                                         int* segments_before, bool reference) {
  BIFURC_CHECK(mask.type() == CV_8UC1 || mask.type() == CV_16UC1);
  std::vector<ErodedSegment> out;
  if (!reference && config.erosion_rule == ErosionRule::kErode &&
      config.erosion_stop == ErosionStop::kPerSegment) {
    std::vector<std::vector<FastPerSegment::Run>> comps;
    std::vector<cv::Rect> boxes;
    RunComponents(mask, &comps, &boxes);
    if (segments_before) *segments_before = static_cast<int>(comps.size());
    thread_local ErosionWorkspace workspace;
    for (size_t c = 0; c < comps.size(); ++c)
      FastPerSegment(comps[c], boxes[c], config, &workspace, &out);
    return out;
  }
  cv::Mat binary;
  cv::compare(mask, 0, binary, cv::CMP_NE);
  cv::Mat padded;
  cv::copyMakeBorder(binary, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  std::vector<Piece> pieces = SplitPieces(padded, cv::Point(-1, -1));
  if (segments_before) *segments_before = static_cast<int>(pieces.size());
  if (config.erosion_stop == ErosionStop::kGlobal) {
    ErodeGlobal(padded, config, &out);
    return out;
  }
  for (Piece& p : pieces) ErodePerSegment(std::move(p), 0, config, &out);
  return out;
}

}  // namespace bifurc

