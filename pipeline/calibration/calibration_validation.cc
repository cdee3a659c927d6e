#include "pipeline/calibration/calibration_validation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "pipeline/calibration/pose_spline.h"
#include "pipeline/calibration/wire_calibration.h"
#include "pipeline/core/check.h"

namespace bifurc {

namespace {

// Mean and population standard deviation (PLUS's igsioMath::ComputeMeanAndStdev).
void MeanStd(const std::vector<double>& v, double* mean, double* std) {
  *mean = *std = 0;
  if (v.empty()) return;
  double s = 0;
  for (double x : v) s += x;
  *mean = s / v.size();
  double q = 0;
  for (double x : v) q += (x - *mean) * (x - *mean);
  *std = std::sqrt(q / v.size());
}

double DistanceToLine(const Eigen::Vector3d& p, const Wire& w) {
  const Eigen::Vector3d d = w.Direction();
  const Eigen::Vector3d r = p - w.a_W;
  return (r - r.dot(d) * d).norm();
}

}  // namespace

CalibrationErrors EvaluateCalibration(const ImagePlane& plane, double offset_s, const CalibrationRecording& rec,
                                      const std::vector<LabelledNWireFrame>& frames, const std::vector<Wire>& wires,
                                      const std::vector<NWire>& n_wires) {
  BIFURC_CHECK(rec.times_s.size() == rec.X_WP.size());
  CalibrationErrors e;
  e.frames = static_cast<int>(rec.times_s.size());
  e.labelled_frames = static_cast<int>(frames.size());
  std::vector<double> errors_3d, to_wire;
  std::vector<std::vector<Eigen::Vector2d>> errors_2d(wires.size());
  const bool interpolate = offset_s != 0 && rec.times_s.size() >= 2;
  std::unique_ptr<PoseSpline> spline;
  if (interpolate) spline = std::make_unique<PoseSpline>(rec.times_s, rec.X_WP);
  for (const LabelledNWireFrame& f : frames) {
    const Eigen::Isometry3d X_WP = interpolate ? spline->At(rec.times_s[f.frame_index] + offset_s) : rec.X_WP[f.frame_index];
    const Eigen::Isometry3d X_WI = X_WP * plane.X_PI;
    for (size_t i = 0; i < f.patterns.size(); ++i) {
      const NWire& n = n_wires[f.patterns[i]];
      const std::array<Eigen::Vector2d, 3>& uv = f.uv_px[i];
      const double alpha = (uv[1] - uv[0]).norm() / (uv[2] - uv[0]).norm();
      const std::array<int, 3> ids{n.side_a, n.diagonal, n.side_b};
      std::array<Eigen::Vector3d, 3> lifted;
      for (int q = 0; q < 3; ++q) lifted[q] = X_WI * (plane.PointMm(uv[q].x(), uv[q].y()) * 1e-3);
      errors_3d.push_back((lifted[1] - n.MiddlePoint(alpha)).norm() * 1e3);
      for (int q = 0; q < 3; ++q) {
        to_wire.push_back(DistanceToLine(lifted[q], wires[ids[q]]) * 1e3);
        Eigen::Vector2d crossing;
        if (WireCrossingPx(wires[ids[q]], X_WI, plane, &crossing, /*segment=*/false))
          errors_2d[ids[q]].push_back(uv[q] - crossing);
      }
    }
  }
  // PLUS keeps the smallest 95 % of the 3D errors for its mean and standard deviation.
  e.reprojection_3d_points = static_cast<int>(errors_3d.size());
  std::sort(errors_3d.begin(), errors_3d.end());
  errors_3d.resize(static_cast<size_t>(std::lround(errors_3d.size() * 0.95)));
  MeanStd(errors_3d, &e.reprojection_3d_mean_mm, &e.reprojection_3d_std_mm);
  e.reprojection_3d_max_mm = errors_3d.empty() ? 0 : errors_3d.back();
  e.point_to_wire_points = static_cast<int>(to_wire.size());
  double sq = 0;
  for (double d : to_wire) e.point_to_wire_mean_mm += d, sq += d * d;
  if (!to_wire.empty()) {
    e.point_to_wire_mean_mm /= to_wire.size();
    e.point_to_wire_rms_mm = std::sqrt(sq / to_wire.size());
  }
  for (const NWire& n : n_wires)
    for (int id : {n.side_a, n.diagonal, n.side_b}) {
      WireReprojection2d w;
      w.name = wires[id].name;
      w.count = static_cast<int>(errors_2d[id].size());
      for (int axis = 0; axis < 2; ++axis) {
        std::vector<double> v;
        for (const Eigen::Vector2d& x : errors_2d[id]) v.push_back(x[axis]);
        MeanStd(v, &w.mean_px[axis], &w.std_px[axis]);
      }
      e.per_wire_2d.push_back(w);
    }
  return e;
}

CalibrationErrors ValidateCalibration(const ImagePlane& plane, double offset_s, const CalibrationRecording& rec,
                                      const std::vector<std::vector<WireEcho>>& echoes, const std::vector<Wire>& wires,
                                      const std::vector<NWire>& n_wires, const std::array<double, 2>& spacing_mm,
                                      const NWireStartConfig& config, std::vector<LabelledNWireFrame>* labelled) {
  BIFURC_CHECK(echoes.size() == rec.times_s.size());
  // The lines of every image.
  std::vector<std::pair<int, std::vector<NWireLine>>> found;
  for (size_t k = 0; k < echoes.size(); ++k) {
    std::vector<NWireLine> lines = FindNWireLines(echoes[k], n_wires, spacing_mm, config);
    if (!lines.empty()) found.emplace_back(static_cast<int>(k), std::move(lines));
  }
  // The patterns by their planes' offset (as the closed form orders them).
  std::vector<int> by_offset(n_wires.size());
  for (size_t i = 0; i < by_offset.size(); ++i) by_offset[i] = static_cast<int>(i);
  if (!n_wires.empty()) {
    const Eigen::Vector3d normal = n_wires[0].normal_W;
    std::sort(by_offset.begin(), by_offset.end(), [&](int a, int b) {
      return normal.dot(n_wires[a].meet_a_W) < normal.dot(n_wires[b].meet_a_W);
    });
  }
  // Every labelling; the one whose 3D errors are smallest.
  const int hypotheses = n_wires.empty() || n_wires.size() > 8 ? 0 : 2 << n_wires.size();
  std::vector<LabelledNWireFrame> best;
  double best_mean = std::numeric_limits<double>::infinity();
  CalibrationErrors best_errors;
  for (int h = 0; h < hypotheses; ++h) {
    std::vector<LabelledNWireFrame> frames;
    for (const auto& [k, lines] : found) {
      LabelledNWireFrame f;
      f.frame_index = k;
      for (size_t i = 0; i < lines.size(); ++i) {
        f.patterns.push_back(by_offset[(h & 1) ? lines.size() - 1 - i : i]);
        std::array<Eigen::Vector2d, 3> uv = lines[i].uv_px;
        if ((h >> (1 + i)) & 1) std::swap(uv[0], uv[2]);
        f.uv_px.push_back(uv);
      }
      frames.push_back(f);
    }
    const CalibrationErrors e = EvaluateCalibration(plane, offset_s, rec, frames, wires, n_wires);
    if (e.reprojection_3d_points > 0 && e.reprojection_3d_mean_mm < best_mean) {
      best_mean = e.reprojection_3d_mean_mm;
      best = frames;
      best_errors = e;
    }
  }
  if (best.empty()) {
    best_errors = EvaluateCalibration(plane, offset_s, rec, {}, wires, n_wires);
  }
  if (labelled) *labelled = best;
  return best_errors;
}

}  // namespace bifurc
