#include "pipeline/method/line_fit.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "pipeline/core/check.h"

namespace bifurc {

Line3 FitLine(const Track& track) {
  std::vector<Eigen::Vector3d> pts;
  for (const auto& p : track.points)
    if (!p.interpolated) pts.push_back(p.p_W);
  BIFURC_CHECK_MSG(pts.size() >= 2, "track " << track.id << " has " << pts.size() << " points");
  Line3 line;
  for (const auto& p : pts) line.S += p;
  line.S /= static_cast<double>(pts.size());
  Eigen::MatrixXd centred(pts.size(), 3);
  for (size_t i = 0; i < pts.size(); ++i) centred.row(i) = (pts[i] - line.S).transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinV);
  line.V = svd.matrixV().col(0).normalized();
  // Orient forward in time so that directions are comparable between tracks.
  if ((pts.back() - pts.front()).dot(line.V) < 0) line.V = -line.V;
  return line;
}

void InterpolateGaps(Track* track, const std::vector<double>& frame_times_s) {
  std::vector<TrackPoint> measured;
  for (const auto& p : track->points)
    if (!p.interpolated) measured.push_back(p);
  std::vector<TrackPoint> out;
  for (size_t k = 0; k < measured.size(); ++k) {
    out.push_back(measured[k]);
    if (k + 1 == measured.size()) break;
    const TrackPoint& a = measured[k];
    const TrackPoint& b = measured[k + 1];
    for (int f = a.frame_index + 1; f < b.frame_index; ++f) {
      const double t = frame_times_s[f];
      const double s = (t - a.time_s) / (b.time_s - a.time_s);
      TrackPoint p;
      p.frame_index = f;
      p.time_s = t;
      p.p_W = (1 - s) * a.p_W + s * b.p_W;
      p.depth_mm = (1 - s) * a.depth_mm + s * b.depth_mm;
      p.source_track = a.source_track;
      p.detection_index = -1;
      p.interpolated = true;
      out.push_back(p);
    }
  }
  track->points = std::move(out);
}

ClosestApproach ComputeClosestApproach(const Line3& a, const Line3& b, double parallel_tolerance) {
  ClosestApproach c;
  const double v1v2 = a.V.dot(b.V);
  const double v1v1 = a.V.squaredNorm(), v2v2 = b.V.squaredNorm();
  c.denominator = v1v2 * v1v2 - v1v1 * v2v2;
  c.parallel = std::abs(c.denominator) <= parallel_tolerance;
  const Eigen::Vector3d d = b.S - a.S;
  if (c.parallel) {
    // No unique closest pair: report the distance between the parallel lines from S1.
    c.t1 = 0;
    c.t2 = (a.S - b.S).dot(b.V) / v2v2;
  } else {
    const double r1 = d.dot(a.V), r2 = d.dot(b.V);
    c.t1 = (-v2v2 * r1 + v1v2 * r2) / c.denominator;
    c.t2 = (-v1v2 * r1 + v1v1 * r2) / c.denominator;
  }
  c.p1 = a.S + c.t1 * a.V;
  c.p2 = b.S + c.t2 * b.V;
  c.midpoint = 0.5 * (c.p1 + c.p2);
  c.distance = (c.p1 - c.p2).norm();
  return c;
}

double LineAngleDeg(const Line3& a, const Line3& b) {
  const double c = std::min(1.0, std::abs(a.V.normalized().dot(b.V.normalized())));
  return std::acos(c) * 180.0 / M_PI;
}

}  // namespace bifurc
