#include "pipeline/calibration/pose_spline.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "pipeline/core/check.h"

namespace bifurc {

namespace {

Eigen::Vector3d Log(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d Exp(const Eigen::Vector3d& w) {
  const double a = w.norm();
  if (a < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

// Cubic Hermite basis at s in [0, 1].
struct Hermite {
  double h00, h10, h01, h11;
  explicit Hermite(double s) {
    const double s2 = s * s, s3 = s2 * s;
    h00 = 2 * s3 - 3 * s2 + 1;
    h10 = s3 - 2 * s2 + s;
    h01 = -2 * s3 + 3 * s2;
    h11 = s3 - s2;
  }
};

}  // namespace

PoseSpline::PoseSpline(std::vector<double> times_s, std::vector<Eigen::Isometry3d> X_WP)
    : times_(std::move(times_s)) {
  const size_t n = times_.size();
  BIFURC_CHECK(n >= 2 && X_WP.size() == n);
  for (size_t i = 1; i < n; ++i) BIFURC_CHECK(times_[i] > times_[i - 1]);
  for (const auto& X : X_WP) {
    p_.push_back(X.translation());
    R_.push_back(X.linear());
  }
  // Catmull-Rom tangents for non-uniform times; one-sided at the ends.
  v_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
    v_[i] = (p_[b] - p_[a]) / (times_[b] - times_[a]);
  }
}

Eigen::Isometry3d PoseSpline::At(double t, bool* outside) const {
  const size_t n = times_.size();
  if (outside) *outside = t < times_.front() || t > times_.back();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  // Outside the span: constant-velocity extrapolation from the end sample.
  if (t <= times_.front() || t >= times_.back()) {
    const size_t e = t <= times_.front() ? 0 : n - 1;
    const size_t o = e == 0 ? 1 : n - 2;
    const double dt = t - times_[e];
    const Eigen::Vector3d w = Log(R_[e].transpose() * R_[o]) / (times_[o] - times_[e]);
    X.translation() = p_[e] + v_[e] * dt;
    X.linear() = R_[e] * Exp(w * dt);
    return X;
  }
  const size_t k = std::upper_bound(times_.begin(), times_.end(), t) - times_.begin() - 1;
  const double h = times_[k + 1] - times_[k];
  const Hermite H((t - times_[k]) / h);
  X.translation() = H.h00 * p_[k] + H.h10 * h * v_[k] + H.h01 * p_[k + 1] + H.h11 * h * v_[k + 1];

  // Rotation: Hermite in the tangent space at R_k, phi(k) = 0, phi(k + 1) = Log(R_k^T R_k+1),
  // tangents by central differences of the neighbours expressed at R_k.
  const Eigen::Matrix3d Rk_T = R_[k].transpose();
  const size_t a = k == 0 ? 0 : k - 1, b = std::min(n - 1, k + 2);
  const Eigen::Vector3d phi_a = Log(Rk_T * R_[a]), phi_1 = Log(Rk_T * R_[k + 1]),
                        phi_b = Log(Rk_T * R_[b]);
  const Eigen::Vector3d w0 = (phi_1 - phi_a) / (times_[k + 1] - times_[a]);
  const Eigen::Vector3d w1 = (phi_b - Eigen::Vector3d::Zero()) / (times_[b] - times_[k]);
  const Eigen::Vector3d phi = H.h10 * h * w0 + H.h01 * phi_1 + H.h11 * h * w1;
  X.linear() = R_[k] * Exp(phi);
  return X;
}

double PoseSpline::NoiseGain(double t) const {
  const size_t n = times_.size();
  if (t <= times_.front() || t >= times_.back()) return 1;
  const size_t k = std::upper_bound(times_.begin(), times_.end(), t) - times_.begin() - 1;
  const double h = times_[k + 1] - times_[k];
  const Hermite H((t - times_[k]) / h);
  // p(t) = h00 p_k + h10 h v_k + h01 p_k+1 + h11 h v_k+1 with the tangents' difference quotients.
  const size_t a0 = k == 0 ? 0 : k - 1, b0 = k + 1;            // v_k's samples
  const size_t a1 = k, b1 = k + 2 >= n ? n - 1 : k + 2;         // v_k+1's samples
  std::vector<std::pair<size_t, double>> w{{k, H.h00}, {k + 1, H.h01}};
  const double c0 = H.h10 * h / (times_[b0] - times_[a0]), c1 = H.h11 * h / (times_[b1] - times_[a1]);
  w.push_back({b0, c0});
  w.push_back({a0, -c0});
  w.push_back({b1, c1});
  w.push_back({a1, -c1});
  std::sort(w.begin(), w.end());
  double gain = 0, sum = 0;
  for (size_t i = 0; i < w.size(); ++i) {
    sum += w[i].second;
    if (i + 1 == w.size() || w[i + 1].first != w[i].first) gain += sum * sum, sum = 0;
  }
  return gain;
}

}  // namespace bifurc
