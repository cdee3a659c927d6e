#include "pipeline/calibration/wire_echoes.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <unsupported/Eigen/LevenbergMarquardt>

#include "pipeline/core/check.h"

namespace bifurc {

namespace {

// Residuals of the Gaussian model over the window pixels. Parameters x: background b and its
// slopes (b_u, b_v) about the window centre, amplitude A, centre (u0, v0), and the precision
// Sigma^-1 = L L^T with L lower triangular, L = [[exp(x6), 0], [x7, exp(x8)]] (positive
// definite for every x).
struct GaussianFunctor : Eigen::DenseFunctor<double> {
  GaussianFunctor(const std::vector<Eigen::Vector3d>* pixels, double uc,
                  double vc)  // (u, v, value)
      : Eigen::DenseFunctor<double>(9, static_cast<int>(pixels->size())),
        px(pixels),
        uc_(uc),
        vc_(vc) {}

  int operator()(const InputType& x, ValueType& f) const {
    const double l11 = std::exp(x[6]), l21 = x[7], l22 = std::exp(x[8]);
    for (size_t i = 0; i < px->size(); ++i) {
      const Eigen::Vector3d& p = (*px)[i];
      const double du = p.x() - x[4], dv = p.y() - x[5];
      const double z1 = l11 * du + l21 * dv, z2 = l22 * dv;
      f[i] = x[0] + x[1] * (p.x() - uc_) + x[2] * (p.y() - vc_) +
             x[3] * std::exp(-0.5 * (z1 * z1 + z2 * z2)) - p.z();
    }
    return 0;
  }

  int df(const InputType& x, JacobianType& J) const {
    const double l11 = std::exp(x[6]), l21 = x[7], l22 = std::exp(x[8]);
    for (size_t i = 0; i < px->size(); ++i) {
      const Eigen::Vector3d& p = (*px)[i];
      const double du = p.x() - x[4], dv = p.y() - x[5];
      const double z1 = l11 * du + l21 * dv, z2 = l22 * dv;
      const double g = std::exp(-0.5 * (z1 * z1 + z2 * z2));
      const double ag = x[3] * g;
      J(i, 0) = 1;
      J(i, 1) = p.x() - uc_;
      J(i, 2) = p.y() - vc_;
      J(i, 3) = g;
      J(i, 4) = ag * z1 * l11;
      J(i, 5) = ag * (z1 * l21 + z2 * l22);
      J(i, 6) = -ag * z1 * du * l11;
      J(i, 7) = -ag * z1 * dv;
      J(i, 8) = -ag * z2 * dv * l22;
    }
    return 0;
  }

  const std::vector<Eigen::Vector3d>* px;
  double uc_, vc_;
};

double ValueAt(const cv::Mat& m, int v, int u) {
  switch (m.depth()) {
    case CV_8U:
      return m.at<uint8_t>(v, u);
    case CV_16U:
      return m.at<uint16_t>(v, u);
    case CV_32F:
      return m.at<float>(v, u);
  }
  BIFURC_CHECK_MSG(false, "unsupported image depth " << m.depth());
}

}  // namespace

GaussianFit2d FitGaussian2d(const cv::Mat& image, double u0, double v0, int half_u, int half_v) {
  BIFURC_CHECK(image.channels() == 1 && half_u >= 1 && half_v >= 1);
  GaussianFit2d fit;
  const int uc = static_cast<int>(std::lround(u0)), vc = static_cast<int>(std::lround(v0));
  const int u_lo = std::max(0, uc - half_u), u_hi = std::min(image.cols - 1, uc + half_u);
  const int v_lo = std::max(0, vc - half_v), v_hi = std::min(image.rows - 1, vc + half_v);
  std::vector<Eigen::Vector3d> pixels;
  for (int v = v_lo; v <= v_hi; ++v)
    for (int u = u_lo; u <= u_hi; ++u) pixels.emplace_back(u, v, ValueAt(image, v, u));
  if (pixels.size() < 12) return fit;

  // Start: background from the darkest fifth of the window, amplitude from the brightest pixel,
  // the centre given, a round blob of a quarter of the window.
  std::vector<double> values;
  for (const auto& p : pixels) values.push_back(p.z());
  std::nth_element(values.begin(), values.begin() + values.size() / 5, values.end());
  const double background = values[values.size() / 5];
  const double peak = *std::max_element(values.begin(), values.end());
  Eigen::VectorXd x(9);
  const double s0 = std::max(1.0, 0.5 * std::min(half_u, half_v));
  x << background, 0, 0, std::max(1e-6, peak - background), u0, v0, -std::log(s0), 0, -std::log(s0);

  GaussianFunctor functor(&pixels, uc, vc);
  Eigen::LevenbergMarquardt<GaussianFunctor> lm(functor);
  lm.setMaxfev(200);
  lm.setXtol(1e-10);
  lm.setFtol(1e-10);
  const auto status = lm.minimize(x);
  fit.iterations = static_cast<int>(lm.iterations());

  const double l11 = std::exp(x[6]), l21 = x[7], l22 = std::exp(x[8]);
  Eigen::Matrix2d L;
  L << l11, 0, l21, l22;
  const Eigen::Matrix2d precision = L * L.transpose();
  fit.u_px = x[4];
  fit.v_px = x[5];
  fit.background = x[0] + x[1] * (fit.u_px - uc) + x[2] * (fit.v_px - vc);
  fit.amplitude = x[3];
  fit.sigma_px2 = precision.inverse();
  Eigen::VectorXd f(pixels.size());
  functor(x, f);
  fit.rms = std::sqrt(f.squaredNorm() / f.size());
  const bool converged = status != Eigen::LevenbergMarquardtSpace::ImproperInputParameters &&
                         status != Eigen::LevenbergMarquardtSpace::TooManyFunctionEvaluation;
  fit.ok = converged && x.allFinite() && fit.amplitude > 0 && fit.u_px >= u_lo - 0.5 &&
           fit.u_px <= u_hi + 0.5 && fit.v_px >= v_lo - 0.5 && fit.v_px <= v_hi + 0.5;
  return fit;
}

std::vector<WireEcho> DetectWireEchoes(const cv::Mat& image,
                                       const std::array<double, 2>& spacing_mm,
                                       const WireDetectionConfig& c) {
  BIFURC_CHECK(image.channels() == 1 && spacing_mm[0] > 0 && spacing_mm[1] > 0);
  cv::Mat f;
  image.convertTo(f, CV_32F);
  cv::Mat smooth = f;
  if (c.smoothing_px > 0) cv::GaussianBlur(f, smooth, cv::Size(0, 0), c.smoothing_px);

  // Candidates: strict local maxima (3 x 3) of the smoothed image above the threshold.
  struct Peak {
    int u, v;
    float value;
  };
  std::vector<Peak> peaks;
  const bool roi = c.roi_px[2] > 0 && c.roi_px[3] > 0;
  const int u_lo = roi ? std::max(1, static_cast<int>(c.roi_px[0])) : 1;
  const int v_lo = roi ? std::max(1, static_cast<int>(c.roi_px[1])) : 1;
  const int u_hi = roi ? std::min(smooth.cols - 1, static_cast<int>(c.roi_px[0] + c.roi_px[2])) : smooth.cols - 1;
  const int v_hi = roi ? std::min(smooth.rows - 1, static_cast<int>(c.roi_px[1] + c.roi_px[3])) : smooth.rows - 1;
  for (int v = v_lo; v < v_hi; ++v) {
    const float* r0 = smooth.ptr<float>(v - 1);
    const float* r1 = smooth.ptr<float>(v);
    const float* r2 = smooth.ptr<float>(v + 1);
    for (int u = u_lo; u < u_hi; ++u) {
      const float x = r1[u];
      if (x < c.min_peak_grey) continue;
      if (x < r0[u - 1] || x < r0[u] || x < r0[u + 1] || x < r1[u - 1] || x <= r1[u + 1] ||
          x <= r2[u - 1] || x <= r2[u] || x <= r2[u + 1])
        continue;
      peaks.push_back({u, v, x});
    }
  }
  std::sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) {
    return a.value != b.value ? a.value > b.value : (a.v != b.v ? a.v < b.v : a.u < b.u);
  });

  // Non-maximum suppression in millimetres, then a Gaussian fit per kept candidate.
  const double sep2 = c.min_separation_mm * c.min_separation_mm;
  const int half_u = std::max(2, static_cast<int>(std::lround(c.window_half_mm / spacing_mm[0])));
  const int half_v = std::max(2, static_cast<int>(std::lround(c.window_half_mm / spacing_mm[1])));
  std::vector<Peak> kept;
  std::vector<WireEcho> echoes;
  for (const Peak& p : peaks) {
    if (static_cast<int>(kept.size()) >= c.max_echoes) break;
    bool near = false;
    for (const Peak& k : kept) {
      const double du = (p.u - k.u) * spacing_mm[0], dv = (p.v - k.v) * spacing_mm[1];
      if (du * du + dv * dv < sep2) {
        near = true;
        break;
      }
    }
    if (near) continue;
    kept.push_back(p);
    const GaussianFit2d fit = FitGaussian2d(f, p.u, p.v, half_u, half_v);
    if (!fit.ok || fit.amplitude < c.min_contrast_grey) continue;
    const double du = (fit.u_px - p.u) * spacing_mm[0], dv = (fit.v_px - p.v) * spacing_mm[1];
    if (du * du + dv * dv > c.window_half_mm * c.window_half_mm) continue;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(fit.sigma_px2);
    const double s_major = std::sqrt(std::max(0.0, eig.eigenvalues()[1]));
    const double s_minor = std::sqrt(std::max(0.0, eig.eigenvalues()[0]));
    // The widest extent in mm: sigma along the major axis, scaled by the pixel size there.
    const Eigen::Vector2d axis = eig.eigenvectors().col(1);
    const double major_mm =
        s_major * std::hypot(axis.x() * spacing_mm[0], axis.y() * spacing_mm[1]);
    if (!(major_mm <= c.max_sigma_mm)) continue;
    echoes.push_back({fit.u_px, fit.v_px, fit.amplitude, s_major, s_minor, fit.rms});
  }
  return echoes;
}

}  // namespace bifurc
