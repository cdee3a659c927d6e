#include "pipeline/method/lifting.h"

#include <algorithm>

#include "pipeline/core/check.h"
#include "pipeline/core/pose.h"

namespace bifurc {

PoseInterpolator::PoseInterpolator(std::vector<double> times_s,
                                   std::vector<Eigen::Isometry3d> X_WP)
    : times_s_(std::move(times_s)), X_WP_(std::move(X_WP)) {
  BIFURC_CHECK(!times_s_.empty() && times_s_.size() == X_WP_.size());
}

Eigen::Isometry3d PoseInterpolator::At(double t, bool* clamped) const {
  if (clamped) *clamped = false;
  if (t <= times_s_.front() || t >= times_s_.back()) {
    const bool outside = t < times_s_.front() || t > times_s_.back();
    if (clamped) *clamped = outside;
    return t <= times_s_.front() ? X_WP_.front() : X_WP_.back();
  }
  const size_t hi = std::upper_bound(times_s_.begin(), times_s_.end(), t) - times_s_.begin();
  const size_t lo = hi - 1;
  const double s = (t - times_s_[lo]) / (times_s_[hi] - times_s_[lo]);
  if (s == 0) return X_WP_[lo];
  return InterpolatePose(X_WP_[lo], X_WP_[hi], s);
}

std::vector<std::vector<LiftedPoint>> LiftDetections(
    const RecordedSweep& sweep, const std::vector<FrameDetections>& detections,
    int* frames_clamped) {
  BIFURC_CHECK(detections.size() == sweep.frames.size());
  std::vector<double> times;
  std::vector<Eigen::Isometry3d> poses;
  for (const auto& f : sweep.frames) {
    times.push_back(f.time_s);
    poses.push_back(f.X_WP);
  }
  const PoseInterpolator interp(std::move(times), std::move(poses));
  const Eigen::Isometry3d X_PI = sweep.header.X_PI.ToPose();
  const double sx = sweep.header.pixel_spacing_mm[0] * 1e-3;
  const double sy = sweep.header.pixel_spacing_mm[1] * 1e-3;
  if (frames_clamped) *frames_clamped = 0;

  std::vector<std::vector<LiftedPoint>> out(detections.size());
  for (size_t i = 0; i < detections.size(); ++i) {
    const double t = sweep.frames[i].time_s;
    bool clamped = false;
    const Eigen::Isometry3d X_WI = interp.At(t + sweep.header.pose_time_offset_s, &clamped) * X_PI;
    if (clamped && frames_clamped) ++*frames_clamped;
    for (size_t k = 0; k < detections[i].detections.size(); ++k) {
      const Detection& d = detections[i].detections[k];
      LiftedPoint p;
      p.frame_index = static_cast<int>(i);
      p.time_s = t;
      p.p_W = X_WI * Eigen::Vector3d(d.u_px * sx, d.v_px * sy, 0);
      p.depth_mm = d.v_px * sweep.header.pixel_spacing_mm[1];
      p.detection_index = static_cast<int>(k);
      out[i].push_back(p);
    }
  }
  return out;
}

}  // namespace bifurc
