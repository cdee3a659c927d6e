#include "pipeline/erosion.h"

#include <opencv2/imgproc.hpp>

#include "pipeline/check.h"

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
  for (Piece& child : SplitPieces(next, piece.origin)) {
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
    level = next;
  }
}

}  // namespace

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

std::vector<ErodedSegment> ErodeSegments(const cv::Mat& binary, const PipelineConfig& config,
                                         int* segments_before) {
  BIFURC_CHECK(binary.type() == CV_8UC1);
  std::vector<ErodedSegment> out;
  cv::Mat padded;
  cv::copyMakeBorder(binary, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::threshold(padded, padded, 0, 255, cv::THRESH_BINARY);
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

