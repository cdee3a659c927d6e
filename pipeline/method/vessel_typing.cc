#include "pipeline/method/vessel_typing.h"

#include <algorithm>
#include <cmath>
#include <map>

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

void TypeByDoppler(const Track& t, const TypingEvidence& e, const PipelineConfig& config, TrackTyping* out) {
  const double min_along = std::sin(config.typing_min_tilt_deg * M_PI / 180);
  std::vector<double> w;
  long pixels = 0, coloured = 0;
  for (const TrackPoint& p : t.points) {
    if (p.interpolated || p.detection_index < 0) continue;
    if (p.frame_index >= static_cast<int>(e.flow.size()) || p.frame_index >= static_cast<int>(e.beam_along_sweep.size()))
      continue;
    const auto& frame = e.flow[p.frame_index];
    if (p.detection_index >= static_cast<int>(frame.size())) continue;
    const DetectionFlow& f = frame[p.detection_index];
    pixels += f.pixels;
    coloured += f.coloured;
    // Arterial flow runs along the sweep in a proximal-to-distal scan (cranial: earlier).
    const double along = (config.cranial == CranialDirection::kLater ? -1 : 1) * e.beam_along_sweep[p.frame_index];
    if (f.coloured == 0 || std::abs(along) < min_along) continue;
    w.push_back(-f.mean_velocity_m_s / along);
  }
  out->colour_fraction = pixels > 0 ? static_cast<double>(coloured) / pixels : 0;
  out->frames_with_colour = static_cast<int>(w.size());
  if (w.empty()) return;
  double sum = 0, signs = 0;
  for (double x : w) sum += x, signs += (x > 0) - (x < 0);
  const double mean = sum / w.size();
  out->downstream_velocity_m_s = mean;
  const auto [lo, hi] = std::minmax_element(w.begin(), w.end());
  out->pulsatility = std::abs(mean) > 0 ? (*hi - *lo) / std::abs(mean) : 0;
  out->confidence = std::abs(signs) / w.size();
  if (out->frames_with_colour < config.typing_min_colour_frames || mean == 0 ||
      out->confidence < config.typing_min_confidence)
    return;
  out->type = mean > 0 ? VesselType::kArtery : VesselType::kVein;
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
    switch (config.vessel_typing) {
      case VesselTypingMode::kDoppler:
      case VesselTypingMode::kBoth:
        TypeByDoppler(t, evidence, config, &ty);
        break;
      case VesselTypingMode::kOracle:
        ty.type = ty.truth;
        ty.confidence = share;
        break;
      case VesselTypingMode::kNone:
      case VesselTypingMode::kCompression:
        break;
    }
    out.push_back(ty);
  }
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
