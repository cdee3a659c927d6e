#include "pipeline/method/vessel_typing.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <opencv2/imgproc.hpp>

#include "pipeline/core/check.h"

namespace bifurc {

std::vector<DetectionFlow> SampleDetectionFlow(const cv::Mat& velocity, const FrameDetections& detections) {
  std::vector<DetectionFlow> out(detections.detections.size());
  if (velocity.empty()) return out;
  BIFURC_CHECK(velocity.type() == CV_32FC1);
  for (size_t i = 0; i < detections.detections.size(); ++i) {
    const Detection& d = detections.detections[i];
    const double r = std::max(1.0, d.radius_px);
    const int v0 = std::max(0, static_cast<int>(std::floor(d.v_px - r)));
    const int v1 = std::min(velocity.rows - 1, static_cast<int>(std::ceil(d.v_px + r)));
    const int u0 = std::max(0, static_cast<int>(std::floor(d.u_px - r)));
    const int u1 = std::min(velocity.cols - 1, static_cast<int>(std::ceil(d.u_px + r)));
    DetectionFlow& f = out[i];
    double sum = 0;
    for (int v = v0; v <= v1; ++v)
      for (int u = u0; u <= u1; ++u) {
        if ((u - d.u_px) * (u - d.u_px) + (v - d.v_px) * (v - d.v_px) > r * r) continue;
        ++f.pixels;
        const float x = velocity.at<float>(v, u);
        if (std::isnan(x)) continue;
        ++f.coloured;
        sum += x;
      }
    if (f.coloured > 0) f.mean_velocity_m_s = sum / f.coloured;
  }
  return out;
}

std::vector<double> BeamAlongSweep(const RecordedSweep& sweep) {
  std::vector<double> out(sweep.frames.size(), 0);
  if (sweep.frames.size() < 2) return out;
  const Eigen::Vector3d d = sweep.frames.back().X_WP.translation() - sweep.frames.front().X_WP.translation();
  if (d.norm() < 1e-9) return out;
  const Eigen::Vector3d d_unit = d.normalized();
  const Eigen::Isometry3d X_PI = sweep.header.X_PI.ToPose();
  for (size_t k = 0; k < sweep.frames.size(); ++k) {
    const Eigen::Vector3d b = (sweep.frames[k].X_WP * X_PI).linear().col(1);
    out[k] = b.dot(d_unit);
  }
  return out;
}

std::vector<double> SampleDetectionArea(const cv::Mat& mask, const FrameDetections& detections) {
  std::vector<double> out(detections.detections.size(), 0);
  if (mask.empty() || detections.detections.empty()) return out;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask != 0, labels, stats, centroids, 8, CV_32S);
  for (size_t i = 0; i < detections.detections.size(); ++i) {
    const Detection& d = detections.detections[i];
    const int u = static_cast<int>(std::lround(d.u_px)), v = static_cast<int>(std::lround(d.v_px));
    if (u < 0 || v < 0 || u >= labels.cols || v >= labels.rows) continue;
    const int k = labels.at<int>(v, u);
    if (k > 0 && k < n) out[i] = stats.at<int>(k, cv::CC_STAT_AREA);
  }
  return out;
}

namespace {

// The majority truth type of a track's measured points and its share.
VesselType MajorityTruth(const Track& t, const TypingEvidence& e, double* share) {
  std::map<VesselType, int> counts;
  int n = 0;
  for (const TrackPoint& p : t.points) {
    if (p.interpolated || p.detection_index < 0 || p.frame_index >= static_cast<int>(e.truth.size())) continue;
    const auto& frame = e.truth[p.frame_index];
    if (p.detection_index >= static_cast<int>(frame.size())) continue;
    ++counts[frame[p.detection_index]];
    ++n;
  }
  VesselType best = VesselType::kUnknown;
  int best_n = 0;
  for (const auto& [type, c] : counts)
    if (c > best_n) best = type, best_n = c;
  *share = n > 0 ? static_cast<double>(best_n) / n : 0;
  return best;
}

// The flow speed along the sweep w (+ arterial direction) at each measured, coloured point
// with a usable tilt, with the point's index in the track; counts the disc pixels seen.
struct FlowSample {
  size_t point = 0;
  int frame = 0;
  double w = 0;
};
std::vector<FlowSample> FlowSeries(const Track& t, const TypingEvidence& e, const PipelineConfig& config,
                                   long* pixels = nullptr, long* coloured = nullptr) {
  const double min_along = std::sin(config.typing_min_tilt_deg * M_PI / 180);
  // Arterial flow runs along the sweep in a proximal-to-distal scan (cranial: earlier).
  const double arterial = config.cranial == CranialDirection::kLater ? -1 : 1;
  std::vector<FlowSample> out;
  for (size_t i = 0; i < t.points.size(); ++i) {
    const TrackPoint& p = t.points[i];
    if (p.interpolated || p.detection_index < 0) continue;
    if (p.frame_index >= static_cast<int>(e.flow.size()) || p.frame_index >= static_cast<int>(e.beam_along_sweep.size()))
      continue;
    const auto& frame = e.flow[p.frame_index];
    if (p.detection_index >= static_cast<int>(frame.size())) continue;
    const DetectionFlow& f = frame[p.detection_index];
    if (pixels) *pixels += f.pixels;
    if (coloured) *coloured += f.coloured;
    const double along = arterial * e.beam_along_sweep[p.frame_index];
    if (f.coloured == 0 || std::abs(along) < min_along) continue;
    out.push_back({i, p.frame_index, -f.mean_velocity_m_s / along});
  }
  return out;
}

// Mean and (sample) standard deviation of w over [begin, end).
std::pair<double, double> MeanSd(const std::vector<FlowSample>& s, size_t begin, size_t end) {
  const size_t n = end - begin;
  if (n == 0) return {0, 0};
  double sum = 0;
  for (size_t i = begin; i < end; ++i) sum += s[i].w;
  const double mean = sum / n;
  double ss = 0;
  for (size_t i = begin; i < end; ++i) ss += (s[i].w - mean) * (s[i].w - mean);
  return {mean, n > 1 ? std::sqrt(ss / (n - 1)) : 0};
}

// A verdict from a measured value against its threshold: `above` when value >= threshold, else
// `below`; confidence |ln(value / threshold)| / ln(certain), at most 1 (a factor `certain` away
// is certain).
VesselType Verdict(double value, double threshold, double certain, VesselType above, VesselType below,
                   double* confidence) {
  const double v = std::max(value, 1e-12);
  *confidence = std::min(1.0, std::abs(std::log(v / threshold)) / std::log(certain));
  return value >= threshold ? above : below;
}

void TypeByDoppler(const Track& t, const TypingEvidence& e, const PipelineConfig& config, TrackTyping* out,
                   double* confidence) {
  long pixels = 0, coloured = 0;
  const std::vector<FlowSample> w = FlowSeries(t, e, config, &pixels, &coloured);
  out->colour_fraction = pixels > 0 ? static_cast<double>(coloured) / pixels : 0;
  out->frames_with_colour = static_cast<int>(w.size());
  *confidence = 0;
  if (w.empty()) return;
  const auto [mean, sd] = MeanSd(w, 0, w.size());
  out->downstream_velocity_m_s = mean;
  out->pulsation_m_s = sd;
  const auto [lo, hi] = std::minmax_element(w.begin(), w.end(), [](const FlowSample& a, const FlowSample& b) {
    return a.w < b.w;
  });
  out->pulsatility = std::abs(mean) > 0 ? (hi->w - lo->w) / std::abs(mean) : 0;
  if (out->frames_with_colour < config.typing_min_colour_frames) return;
  const VesselType type = Verdict(sd, config.typing_pulsation_m_s, 2.0, VesselType::kArtery, VesselType::kVein, confidence);
  // Steady forward flow is also an artery's diastole, for a few frames.
  if (type == VesselType::kVein && mean > 0 && out->frames_with_colour < config.typing_steady_forward_frames) {
    *confidence = 0;
    return;
  }
  out->doppler = type;
}

void TypeByCompression(const Track& t, const TypingEvidence& e, const PipelineConfig& config, TrackTyping* out,
                       double* confidence) {
  *confidence = 0;
  // Area and force at each of the track's frames (a gap: area 0, a closed lumen).
  std::vector<std::pair<double, double>> samples;  // (force, area)
  for (const TrackPoint& p : t.points) {
    if (p.frame_index >= static_cast<int>(e.force_n.size()) || std::isnan(e.force_n[p.frame_index])) continue;
    double area = 0;
    if (!p.interpolated && p.detection_index >= 0) {
      if (p.frame_index >= static_cast<int>(e.area_px.size())) continue;
      const auto& frame = e.area_px[p.frame_index];
      if (p.detection_index >= static_cast<int>(frame.size())) continue;
      area = frame[p.detection_index];
    }
    samples.emplace_back(e.force_n[p.frame_index], area);
  }
  if (samples.size() < 2) return;
  const auto [lo, hi] = std::minmax_element(samples.begin(), samples.end());
  const double f_lo = lo->first, f_hi = hi->first;
  out->force_swing_n = f_hi - f_lo;
  if (out->force_swing_n < config.typing_min_force_swing_n) return;
  double low_sum = 0, high_sum = 0;
  int low_n = 0, high_n = 0;
  for (const auto& [f, area] : samples) {
    if (f <= f_lo + out->force_swing_n / 3) low_sum += area, ++low_n;
    if (f >= f_hi - out->force_swing_n / 3) high_sum += area, ++high_n;
  }
  if (low_n == 0 || high_n == 0 || low_sum <= 0) return;
  out->compression_ratio = (high_sum / high_n) / (low_sum / low_n);
  out->compression = Verdict(out->compression_ratio, config.typing_compression_ratio, std::sqrt(2.0), VesselType::kArtery,
                             VesselType::kVein, confidence);
}

// The log-likelihood cost of a segment, n ln(max(variance, floor^2)) (maximum-likelihood
// variance).
double SegmentCost(const std::vector<FlowSample>& s, size_t begin, size_t end) {
  const size_t n = end - begin;
  const auto [mean, sd] = MeanSd(s, begin, end);
  const double var_ml = n > 1 ? sd * sd * (n - 1) / n : 0;
  return n * std::log(std::max(var_ml, 1e-4));
}

// The split points (indices into s) of [begin, end), recursively.
void SplitPoints(const std::vector<FlowSample>& s, size_t begin, size_t end, const PipelineConfig& config,
                 std::vector<size_t>* out) {
  const size_t m = static_cast<size_t>(config.typing_split_min_frames);
  const size_t n = end - begin;
  if (n < 2 * m) return;
  const double whole = SegmentCost(s, begin, end);
  double best_gain = 3 * std::log(static_cast<double>(n));
  size_t best = 0;
  for (size_t k = begin + m; k + m <= end; ++k) {
    const double gain = whole - SegmentCost(s, begin, k) - SegmentCost(s, k, end);
    if (gain <= best_gain) continue;
    const double sd_left = MeanSd(s, begin, k).second, sd_right = MeanSd(s, k, end).second;
    if ((sd_left >= config.typing_pulsation_m_s) == (sd_right >= config.typing_pulsation_m_s)) continue;
    best_gain = gain;
    best = k;
  }
  if (best == 0) return;
  SplitPoints(s, begin, best, config, out);
  out->push_back(best);
  SplitPoints(s, best, end, config, out);
}

bool ReadsDoppler(VesselTypingMode mode) {
  return mode == VesselTypingMode::kDoppler || mode == VesselTypingMode::kBoth;
}
bool ReadsCompression(VesselTypingMode mode) {
  return mode == VesselTypingMode::kCompression || mode == VesselTypingMode::kBoth;
}

}  // namespace

std::vector<TrackTyping> TypeTracks(const std::vector<Track>& tracks, const TypingEvidence& evidence,
                                    const PipelineConfig& config) {
  std::vector<TrackTyping> out;
  out.reserve(tracks.size());
  for (const Track& t : tracks) {
    TrackTyping ty;
    ty.track_id = t.id;
    double share = 0;
    if (!evidence.truth.empty()) ty.truth = MajorityTruth(t, evidence, &share);
    if (config.vessel_typing == VesselTypingMode::kOracle) {
      ty.type = ty.truth;
      ty.confidence = share;
    } else {
      double c_doppler = 0, c_compression = 0;
      if (ReadsDoppler(config.vessel_typing)) TypeByDoppler(t, evidence, config, &ty, &c_doppler);
      if (ReadsCompression(config.vessel_typing)) TypeByCompression(t, evidence, config, &ty, &c_compression);
      if (c_doppler < config.typing_min_confidence) ty.doppler = VesselType::kUnknown;
      if (c_compression < config.typing_min_confidence) ty.compression = VesselType::kUnknown;
      // Both: agreement, or the one that speaks; a disagreement stays unknown.
      if (ty.doppler != VesselType::kUnknown && ty.compression != VesselType::kUnknown) {
        if (ty.doppler == ty.compression) ty.type = ty.doppler, ty.confidence = std::max(c_doppler, c_compression);
      } else if (ty.doppler != VesselType::kUnknown) {
        ty.type = ty.doppler, ty.confidence = c_doppler;
      } else if (ty.compression != VesselType::kUnknown) {
        ty.type = ty.compression, ty.confidence = c_compression;
      } else {
        ty.confidence = std::max(c_doppler, c_compression);
      }
    }
    out.push_back(ty);
  }
  return out;
}

namespace {

// Where a track is cut (indices of the points that start a new piece): Doppler typing where
// its flow turns between pulsatile and steady, each piece starting at its first coloured
// sample; the oracle where the truth type of its measured points changes.
std::vector<size_t> TrackCuts(const Track& t, const TypingEvidence& evidence, const PipelineConfig& config) {
  std::vector<size_t> cuts;
  if (config.vessel_typing == VesselTypingMode::kOracle) {
    VesselType previous = VesselType::kUnknown;
    for (size_t i = 0; i < t.points.size(); ++i) {
      const TrackPoint& p = t.points[i];
      if (p.interpolated || p.detection_index < 0 || p.frame_index >= static_cast<int>(evidence.truth.size()))
        continue;
      const auto& frame = evidence.truth[p.frame_index];
      if (p.detection_index >= static_cast<int>(frame.size())) continue;
      const VesselType type = frame[p.detection_index];
      if (type == VesselType::kUnknown) continue;
      if (previous != VesselType::kUnknown && type != previous) cuts.push_back(i);
      previous = type;
    }
    return cuts;
  }
  const std::vector<FlowSample> w = FlowSeries(t, evidence, config);
  std::vector<size_t> at;
  SplitPoints(w, 0, w.size(), config, &at);
  for (size_t k : at) cuts.push_back(w[k].point);
  return cuts;
}

// The cuts of `cuts` (ascending) that leave every piece at least two measured points, the least
// a piece's line (FitLine) needs: a cut is kept when the piece it closes and the rest of the
// track after it both have two; otherwise the piece goes on past it. (The oracle cuts wherever
// the truth type changes, so a lone detection of the other type between two cuts would be a
// piece of one point.)
std::vector<size_t> FittableCuts(const Track& t, const std::vector<size_t>& cuts) {
  std::vector<size_t> measured_before(t.points.size() + 1, 0);  // measured points in [0, i)
  for (size_t i = 0; i < t.points.size(); ++i) measured_before[i + 1] = measured_before[i] + !t.points[i].interpolated;
  const size_t total = measured_before.back();
  std::vector<size_t> kept;
  size_t begin = 0;
  for (const size_t c : cuts)
    if (measured_before[c] - measured_before[begin] >= 2 && total - measured_before[c] >= 2) {
      kept.push_back(c);
      begin = c;
    }
  return kept;
}

}  // namespace

std::vector<Track> SplitMixedTracks(const std::vector<Track>& tracks, const TypingEvidence& evidence,
                                    const PipelineConfig& config, std::vector<int>* split_from) {
  split_from->assign(tracks.size(), -1);
  const bool oracle = config.vessel_typing == VesselTypingMode::kOracle && !evidence.truth.empty();
  if (!oracle && (!ReadsDoppler(config.vessel_typing) || config.typing_split_min_frames <= 0)) return tracks;
  int next_id = 0;
  for (const Track& t : tracks) next_id = std::max(next_id, t.id + 1);
  std::vector<Track> out;
  std::vector<int> from;
  for (const Track& t : tracks) {
    const std::vector<size_t> cuts = FittableCuts(t, TrackCuts(t, evidence, config));
    if (cuts.empty()) {
      out.push_back(t);
      from.push_back(-1);
      continue;
    }
    // Each piece starts at the frame of its first coloured sample.
    size_t begin = 0;
    for (size_t c = 0; c <= cuts.size(); ++c) {
      const size_t end = c < cuts.size() ? cuts[c] : t.points.size();
      Track piece;
      piece.id = c == 0 ? t.id : next_id++;
      piece.points.assign(t.points.begin() + begin, t.points.begin() + end);
      out.push_back(std::move(piece));
      from.push_back(c == 0 ? -1 : t.id);
      begin = end;
    }
  }
  *split_from = std::move(from);
  return out;
}

std::vector<Track> NonVenousTracks(const std::vector<Track>& tracks, const std::vector<TrackTyping>& typing) {
  BIFURC_CHECK(tracks.size() == typing.size());
  std::vector<Track> out;
  for (size_t i = 0; i < tracks.size(); ++i)
    if (typing[i].type != VesselType::kVein) out.push_back(tracks[i]);
  return out;
}

TypingScore ScoreTyping(const std::vector<TrackTyping>& typing) {
  TypingScore s;
  for (const TrackTyping& t : typing) {
    if (t.truth == VesselType::kUnknown) continue;
    ++s.tracks;
    s.typed += t.type != VesselType::kUnknown;
    s.correct += t.type == t.truth;
  }
  if (s.tracks > 0) {
    s.accuracy = static_cast<double>(s.correct) / s.tracks;
    s.coverage = static_cast<double>(s.typed) / s.tracks;
  }
  return s;
}

}  // namespace bifurc
