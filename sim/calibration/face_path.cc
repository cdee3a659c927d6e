#include "sim/calibration/face_path.h"

#include <algorithm>

#include "pipeline/core/small_helpers.h"
#include "sim/robot/internal/robot_sweep.h"

namespace bifurc {

namespace {
using internal::kDeg;

Eigen::Vector3d LogRot(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}
}  // namespace

Eigen::Matrix3d StartFaceRotation() {
  Eigen::Matrix3d R_TS0;
  R_TS0.col(0) = Eigen::Vector3d::UnitX();
  R_TS0.col(1) = -Eigen::Vector3d::UnitZ();
  R_TS0.col(2) = Eigen::Vector3d::UnitY();
  return R_TS0;
}

FacePath::FacePath(const CalibrationTrajectoryConfig& tr, const Eigen::Isometry3d& X_WT, double t0_s,
                   const std::vector<TrajectorySegmentConfig>* segments) {
  using robot_sweep::ExpRot;
  using robot_sweep::V3;
  const std::vector<TrajectorySegmentConfig>& segs = segments ? *segments : tr.segments;
  const Eigen::Vector3d start_T = V3(tr.start_in_T_mm) * 1e-3;
  start_.p = X_WT * start_T;
  start_.R = X_WT.linear() * StartFaceRotation();
  double t = t0_s;
  for (const TrajectorySegmentConfig& s : segs) {
    FacePose end;
    end.p = X_WT * (start_T + V3(s.offset_mm) * 1e-3);
    end.R = start_.R * ExpRot(V3(s.rotation_deg) * kDeg);
    ends_.push_back(end);
    profiles_.push_back(s.profile);
    seg_start_.push_back(t);
    seg_duration_.push_back(s.duration_s);
    record_.push_back(s.record);
    t += s.duration_s;
  }
  end_s_ = t;
}

FacePose FacePath::At(double t) const {
  if (ends_.empty() || t < seg_start_.front()) return start_;
  if (t >= end_s_) {
    FacePose x = ends_.back();
    x.v = x.w = Eigen::Vector3d::Zero();
    return x;
  }
  int i = static_cast<int>(std::upper_bound(seg_start_.begin(), seg_start_.end(), t) - seg_start_.begin()) - 1;
  i = std::clamp(i, 0, static_cast<int>(ends_.size()) - 1);
  const FacePose& a = i == 0 ? start_ : ends_[i - 1];
  const FacePose& b = ends_[i];
  const double T = seg_duration_[i], tau = std::clamp((t - seg_start_[i]) / T, 0.0, 1.0);
  const bool smooth = profiles_[i] == SegmentProfile::kSmooth;
  const double s = smooth ? robot_sweep::Smooth(tau) : tau;
  const double s_rate = (smooth ? robot_sweep::SmoothRate(tau) : 1.0) / T;
  const Eigen::Vector3d phi = LogRot(a.R.transpose() * b.R);
  FacePose x;
  x.p = a.p + s * (b.p - a.p);
  x.v = s_rate * (b.p - a.p);
  x.R = a.R * robot_sweep::ExpRot(s * phi);
  x.w = s_rate * (a.R * phi);
  x.segment = i;
  return x;
}

}  // namespace bifurc
