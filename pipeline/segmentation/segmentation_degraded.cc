// The degraded segmentation backend (docs/segmentation.md): the exact mask with the errors the
// paper describes, all scaled by one strength s and correlated over time, then s calibrated
// so that the scan's mean IoU reaches segmentation.target_iou.
#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>
#include <set>

#include "pipeline/core/check.h"
#include "pipeline/core/random.h"
#include "pipeline/segmentation/segmentation.h"

namespace bifurc {

namespace {

// Counter-based randomness (pipeline/core/random.h): every draw is a pure function of (seed,
// stream, frame, index), so draws do not depend on the order they are made in.
enum Stream : uint64_t { kNoise = 1, kMerge, kMissFrame, kMissVessel, kBirthCount, kBirth, kBirthShape, kSplitLag };
double Uniform(uint64_t seed, uint64_t stream, uint64_t frame, uint64_t index) {
  return UniformNonzero01(SplitMix64(SplitMix64(SplitMix64(seed ^ 0x5eedu) ^ (stream << 56) ^ frame) ^ index));
}
double Normal(uint64_t seed, uint64_t stream, uint64_t frame, uint64_t index) {
  // Box-Muller on two counter draws.
  const double u1 = Uniform(seed, stream, frame, 2 * index), u2 = Uniform(seed, stream, frame, 2 * index + 1);
  return BoxMuller(u1, u2);
}
double NormalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// A gamma draw with the given mean and standard deviation (Marsaglia-Tsang, its uniform and
// normal draws from the counters (seed, stream, frame, index * 64 + attempt)); sd = 0 gives the mean.
double GammaDraw(double mean, double sd, uint64_t seed, uint64_t stream, uint64_t frame, uint64_t index) {
  if (mean <= 0) return 0;
  if (sd <= 0) return mean;
  const double k = (mean / sd) * (mean / sd), theta = sd * sd / mean;
  // Shape below 1: draw with k + 1 and scale by U^(1/k).
  const double kk = k < 1 ? k + 1 : k;
  const double d = kk - 1.0 / 3, c = 1 / std::sqrt(9 * d);
  double x = d;
  for (uint64_t attempt = 0; attempt < 64; ++attempt) {
    const double z = Normal(seed, stream, frame, index * 128 + 2 * attempt);
    const double v = std::pow(1 + c * z, 3);
    if (v <= 0) continue;
    const double u = Uniform(seed, stream, frame, index * 128 + 2 * attempt + 1);
    if (std::log(u) < 0.5 * z * z + d - d * v + d * std::log(v)) {
      x = d * v;
      break;
    }
  }
  if (k < 1) x *= std::pow(Uniform(seed, stream, frame, index * 128 + 127), 1 / k);
  return x * theta;
}

// The exact masks as a segmentation that resolves the septum between splitting lumens late: where
// a connected lumen of frame f-1 overlaps two or more lumens of frame f, those lumens (and the
// ones overlapping them in the next frames) are filled with their convex hull for a drawn number
// of frames. The hull has no waist, so erosion cannot split it (docs/segmentation.md).
std::vector<cv::Mat> WithSplitLag(const std::vector<cv::Mat>& exact, const DegradedConfig& c,
                                  double frame_spacing_m, uint64_t seed) {
  std::vector<cv::Mat> seen(exact.size());
  for (size_t f = 0; f < exact.size(); ++f) seen[f] = exact[f].clone();
  if (c.split_lag_mm <= 0 || exact.size() < 2 || !(frame_spacing_m > 0)) return seen;
  constexpr int kMinOverlapPx = 4;
  const int n = static_cast<int>(exact.size());
  std::vector<cv::Mat> comp(n);
  std::vector<int> count(n);
  for (int f = 0; f < n; ++f) count[f] = cv::connectedComponents(exact[f], comp[f], 8, CV_32S);
  // Overlap counts between the components of f-1 (rows) and f (columns).
  auto overlaps = [&](int f) {
    std::map<std::pair<int, int>, int> o;
    for (int v = 0; v < comp[f].rows; ++v) {
      const int* a = comp[f - 1].ptr<int>(v);
      const int* b = comp[f].ptr<int>(v);
      for (int u = 0; u < comp[f].cols; ++u)
        if (a[u] > 0 && b[u] > 0) ++o[{a[u], b[u]}];
    }
    return o;
  };
  struct Event {
    int last_frame;          // the hull is drawn up to this frame
    std::set<int> members;   // its lumens in the current frame
  };
  std::vector<Event> active;
  for (int f = 1; f < n; ++f) {
    std::map<std::pair<int, int>, int> o = overlaps(f);
    // Follow the active events into frame f.
    std::vector<Event> next;
    for (Event e : active) {
      std::set<int> now;
      for (const auto& [ab, px] : o)
        if (px >= kMinOverlapPx && e.members.count(ab.first)) now.insert(ab.second);
      e.members = now;
      if (f <= e.last_frame && e.members.size() >= 2) next.push_back(e);
    }
    // New splits: a lumen of f-1 whose pixels continue into two or more lumens of f.
    std::map<int, std::set<int>> children;
    for (const auto& [ab, px] : o)
      if (px >= kMinOverlapPx) children[ab.first].insert(ab.second);
    for (const auto& [parent, kids] : children) {
      if (kids.size() < 2) continue;
      const double lag_m = 1e-3 * GammaDraw(c.split_lag_mm, c.split_lag_sd_mm, seed, kSplitLag, f, parent);
      const int frames = static_cast<int>(std::lround(lag_m / frame_spacing_m));
      if (frames >= 1) next.push_back({f + frames - 1, kids});
    }
    active = next;
    for (const Event& e : active) {
      cv::Mat members = cv::Mat::zeros(comp[f].size(), CV_8UC1);
      for (int id : e.members) members.setTo(255, comp[f] == id);
      std::vector<cv::Point> pts, hull;
      cv::findNonZero(members, pts);
      if (pts.size() < 3) continue;
      cv::convexHull(pts, hull);
      cv::fillConvexPoly(seen[f], hull, cv::Scalar(255));
    }
  }
  return seen;
}

// A latent AR(1) Gaussian per frame, mapped to a uniform (its marginal): an event with
// probability p happens where the uniform is below p, in runs of correlated frames.
std::vector<double> CorrelatedUniforms(int frames, double rho, uint64_t seed, uint64_t stream, uint64_t index) {
  std::vector<double> u(frames);
  double g = 0;
  for (int f = 0; f < frames; ++f) {
    const double z = Normal(seed, stream, f, index);
    g = f == 0 ? z : rho * g + std::sqrt(1 - rho * rho) * z;
    u[f] = NormalCdf(g);
  }
  return u;
}

cv::Mat SignedDistance(const cv::Mat& mask) {
  // > 0 inside (distance to the background), < 0 outside; the boundary between pixel centres.
  cv::Mat in, out, not_mask;
  cv::bitwise_not(mask, not_mask);
  cv::distanceTransform(mask, in, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::distanceTransform(not_mask, out, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  return in - out;
}

struct Blob {
  int first_frame = 0, birth = 0;
  cv::Point2f centre;
  cv::Size2f axes;
  float angle_deg = 0;
};

// Everything that does not depend on the strength, drawn once per scan.
class Degrader {
 public:
  Degrader(const SegmentationInput& in, const SegmentationConfig& config) : c_(config.degraded) {
    BIFURC_CHECK(!in.labels.empty());
    const int n = static_cast<int>(in.labels.size());
    const double rho = c_.temporal_correlation;
    labels_ = in.labels;
    for (const cv::Mat& l : in.labels) exact_.push_back(ExactVesselMask(l, config.classes, in.artery_ids));
    // What the segmentation sees before its boundary errors: the exact masks with late splits.
    seen_ = WithSplitLag(exact_, c_, in.frame_spacing_m, in.seed);
    for (const cv::Mat& m : seen_) sd_.push_back(SignedDistance(m));
    event_scale_ = c_.scaling == DegradedScaling::kAll;
    // Smooth unit-variance noise fields, AR(1) in time: drawn on a half-resolution grid.
    const cv::Size full = in.labels[0].size(), half((full.width + 1) / 2, (full.height + 1) / 2);
    cv::Mat prev;
    for (int f = 0; f < n; ++f) {
      cv::Mat w(half, CV_32F);
      for (int v = 0; v < half.height; ++v)
        for (int u = 0; u < half.width; ++u)
          w.at<float>(v, u) = static_cast<float>(Normal(in.seed, kNoise, f, uint64_t(v) * half.width + u));
      const double sigma = std::max(0.5, 0.5 * c_.boundary_noise_scale_px);
      cv::GaussianBlur(w, w, cv::Size(), sigma, sigma, cv::BORDER_REFLECT);
      cv::Scalar mean, sd;
      cv::meanStdDev(w, mean, sd);
      w = (w - mean[0]) / std::max(1e-9, sd[0]);
      cv::Mat field = prev.empty() ? w : cv::Mat(rho * prev + std::sqrt(1 - rho * rho) * w);
      prev = field;
      cv::Mat up;
      cv::resize(field, up, full, 0, 0, cv::INTER_LINEAR);
      noise_.push_back(up);
    }
    merge_u_ = CorrelatedUniforms(n, rho, in.seed, kMerge, 0);
    miss_frame_u_ = CorrelatedUniforms(n, rho, in.seed, kMissFrame, 0);
    // Per-vessel misses, keyed by label id.
    for (const cv::Mat& l : labels_) {
      for (int v = 0; v < l.rows; ++v)
        for (int u = 0; u < l.cols; ++u) {
          const int id = l.at<uint16_t>(v, u);
          if (id && !miss_vessel_u_.count(id))
            miss_vessel_u_[id] = CorrelatedUniforms(n, rho, in.seed, kMissVessel, id);
        }
    }
    // Potential spurious blobs: enough births for the strongest setting, in dark regions.
    const int max_births = static_cast<int>(std::ceil(c_.spurious_rate * (event_scale_ ? c_.max_strength : 1.0))) + 1;
    for (int f = 0; f < n; ++f) {
      birth_u_.push_back(Uniform(in.seed, kBirthCount, f, 0));
      cv::Mat dark;
      if (!in.bmode.empty()) {
        cv::Mat smooth;
        cv::GaussianBlur(in.bmode[f], smooth, cv::Size(), 3);
        cv::Scalar m = cv::mean(smooth);
        dark = smooth < 0.5 * m[0];
      }
      cv::Mat away;
      cv::dilate(exact_[f], away, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(9, 9)));
      for (int b = 0; b < max_births; ++b) {
        Blob blob;
        blob.first_frame = f;
        blob.birth = b;
        bool placed = false;
        for (int k = 0; k < 200 && !placed; ++k) {
          const int u = static_cast<int>(Uniform(in.seed, kBirth, f, uint64_t(b) * 1000 + 2 * k) * full.width);
          const int v = static_cast<int>(Uniform(in.seed, kBirth, f, uint64_t(b) * 1000 + 2 * k + 1) * full.height);
          if (v < full.height / 20 || away.at<uint8_t>(v, u)) continue;  // not at the skin, not on a vessel
          if (!dark.empty() && !dark.at<uint8_t>(v, u)) continue;
          blob.centre = cv::Point2f(static_cast<float>(u), static_cast<float>(v));
          placed = true;
        }
        if (!placed) continue;
        const double r = c_.spurious_radius_px * (0.6 + 0.8 * Uniform(in.seed, kBirthShape, f, 3 * b));
        const double aspect = 0.6 + 0.4 * Uniform(in.seed, kBirthShape, f, 3 * b + 1);
        blob.axes = cv::Size2f(static_cast<float>(r), static_cast<float>(r * aspect));
        blob.angle_deg = static_cast<float>(180 * Uniform(in.seed, kBirthShape, f, 3 * b + 2));
        blobs_.push_back(blob);
      }
    }
  }

  const std::vector<cv::Mat>& exact() const { return exact_; }

  std::vector<cv::Mat> Apply(double s) const {
    const int n = static_cast<int>(exact_.size());
    // Events grow with the strength only when every error is scaled.
    const double es = event_scale_ ? s : 1.0;
    std::vector<cv::Mat> out(n);
    const int gap = std::max(3, 2 * static_cast<int>(std::round(c_.merge_gap_px / 2)) + 1);
    const cv::Mat merge_kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(gap, gap));
    const int lifetime = c_.spurious_lifetime_frames;
    for (int f = 0; f < n; ++f) {
      // Missed frame.
      if (miss_frame_u_[f] < c_.miss_frame_probability * es) {
        out[f] = cv::Mat::zeros(exact_[f].size(), CV_8UC1);
        continue;
      }
      // Missed vessels: their pixels leave the mask before the boundary noise.
      cv::Mat sd = sd_[f];
      cv::Mat kept;
      for (const auto& [id, u] : miss_vessel_u_) {
        if (u[f] >= c_.miss_vessel_probability * es) continue;
        if (kept.empty()) kept = seen_[f].clone();
        kept.setTo(0, labels_[f] == id);
      }
      if (!kept.empty()) sd = SignedDistance(kept);
      // Boundary noise and bias: threshold the displaced signed distance.
      cv::Mat field = sd + noise_[f] * (c_.boundary_noise_px * s) + c_.bias_px * s;
      cv::Mat m = field > 0;
      // Adjacent vessels merged.
      if (merge_u_[f] < c_.merge_probability * es) cv::morphologyEx(m, m, cv::MORPH_CLOSE, merge_kernel);
      // Spurious blobs born in the last `lifetime` frames.
      for (const Blob& b : blobs_) {
        if (b.first_frame > f || b.first_frame + lifetime <= f) continue;
        const int births = static_cast<int>(std::floor(c_.spurious_rate * es + birth_u_[b.first_frame]));
        if (b.birth >= births) continue;
        cv::ellipse(m, cv::RotatedRect(b.centre, b.axes * 2.0f, b.angle_deg), cv::Scalar(255), cv::FILLED);
      }
      out[f] = m;
    }
    return out;
  }

 private:
  DegradedConfig c_;
  bool event_scale_ = true;
  std::vector<cv::Mat> labels_, exact_, seen_, sd_, noise_;
  std::vector<double> merge_u_, miss_frame_u_, birth_u_;
  std::map<int, std::vector<double>> miss_vessel_u_;
  std::vector<Blob> blobs_;
};

}  // namespace

std::vector<cv::Mat> DegradeMasks(const SegmentationInput& in, const SegmentationConfig& config,
                                  double strength) {
  return Degrader(in, config).Apply(strength);
}

SegmentationOutput SegmentDegraded(const SegmentationInput& in, const SegmentationConfig& config) {
  if (in.labels.empty()) throw InputError("segmentation.backend: degraded needs exact labels");
  const Degrader d(in, config);
  const double target = config.target_iou;
  SegmentationOutput out;
  double best_err = std::numeric_limits<double>::infinity();
  auto consider = [&](double s) {
    std::vector<cv::Mat> m = d.Apply(s);
    const double iou = EvaluateSegmentation(m, d.exact()).mean_iou;
    if (std::abs(iou - target) < best_err) {
      best_err = std::abs(iou - target);
      out.masks = std::move(m);
      out.degraded_strength = s;
    }
    return iou;
  };
  if (consider(0) <= target) return out;
  double lo = 0, hi = config.degraded.max_strength;
  if (consider(hi) > target) return out;  // the model cannot degrade that far: the strongest
  // IoU falls with the strength (every error grows with it): bisect.
  for (int it = 0; it < 40 && best_err > 0.002; ++it) {
    const double mid = 0.5 * (lo + hi);
    (consider(mid) > target ? lo : hi) = mid;
  }
  return out;
}

}  // namespace bifurc
