#include "pipeline/calibration/wire_echoes.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

namespace bifurc {
namespace {

// An 8-bit image of Gaussian blobs (centre, covariance in px^2, peak) on a background, with
// additive noise, rounded and clipped like a B-mode image.
cv::Mat Blobs(int w, int h,
              const std::vector<std::tuple<Eigen::Vector2d, Eigen::Matrix2d, double>>& blobs,
              double background, double noise_sigma, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0, noise_sigma);
  cv::Mat img(h, w, CV_8UC1);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      double x = background + n(rng);
      for (const auto& [c, S, a] : blobs) {
        const Eigen::Vector2d d(u - c.x(), v - c.y());
        x += a * std::exp(-0.5 * d.dot(S.inverse() * d));
      }
      img.at<uint8_t>(v, u) = static_cast<uint8_t>(std::clamp(std::lround(x), 0L, 255L));
    }
  return img;
}

Eigen::Matrix2d Cov(double s_major, double s_minor, double angle_deg) {
  const double a = angle_deg * M_PI / 180;
  Eigen::Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return R * Eigen::Vector2d(s_major * s_major, s_minor * s_minor).asDiagonal() * R.transpose();
}

// Done-means: Gaussian fitting recovers a synthetic wire centre within 0.1 px, for round and
// elongated tilted echoes at arbitrary sub-pixel positions, with 8-bit quantisation and noise.
TEST(FitGaussian2d, RecoversSubPixelCentreWithinATenthOfAPixel) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> frac(-0.5, 0.5);
  double worst = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Vector2d c(20 + frac(rng), 18 + frac(rng));
    const Eigen::Matrix2d S = trial % 2 ? Cov(1.6, 1.0, 0) : Cov(2.5, 1.1, 35 + 3 * trial);
    const cv::Mat img = Blobs(40, 36, {{c, S, 180}}, 10, 3, 100 + trial);
    const GaussianFit2d fit = FitGaussian2d(img, std::round(c.x()), std::round(c.y()), 7, 7);
    ASSERT_TRUE(fit.ok) << "trial " << trial;
    const double err = std::hypot(fit.u_px - c.x(), fit.v_px - c.y());
    worst = std::max(worst, err);
    EXPECT_LT(err, 0.1) << "trial " << trial << " centre " << c.transpose();
    EXPECT_NEAR(fit.amplitude, 180, 12) << "trial " << trial;
    EXPECT_NEAR(fit.background, 10, 3) << "trial " << trial;
    EXPECT_NEAR(std::sqrt(fit.sigma_px2.determinant()), std::sqrt(S.determinant()),
                0.1 * std::sqrt(S.determinant()));
  }
  RecordProperty("worst_centre_error_px", std::to_string(worst));
}

TEST(FitGaussian2d, TooSmallAWindowIsNotOk) {
  const cv::Mat img = Blobs(3, 3, {{Eigen::Vector2d(1, 1), Cov(1, 1, 0), 100}}, 0, 0, 1);
  EXPECT_FALSE(FitGaussian2d(img, 1, 1, 1, 1).ok);
}

// DetectWireEchoes finds every separated blob once, at its centre, and rejects a wide one.
TEST(DetectWireEchoes, FindsEachWireOnceAndRejectsWideBlobs) {
  const std::array<double, 2> spacing{0.15, 0.2};
  const std::vector<Eigen::Vector2d> wires = {
      {30.3, 40.7}, {80.6, 42.2}, {55.1, 90.4}, {20.8, 110.5}};
  std::vector<std::tuple<Eigen::Vector2d, Eigen::Matrix2d, double>> blobs;
  for (const auto& c : wires) blobs.emplace_back(c, Cov(1.5, 1.0, 10), 200);
  // A wide blob (sigma 3 mm): a floor or wall, not a wire.
  blobs.emplace_back(Eigen::Vector2d(100, 100), Cov(20, 15, 0), 200);
  const cv::Mat img = Blobs(128, 128, blobs, 0, 2, 9);
  const std::vector<WireEcho> echoes = DetectWireEchoes(img, spacing, WireDetectionConfig{});
  ASSERT_EQ(echoes.size(), wires.size());
  for (const auto& c : wires) {
    double best = 1e9;
    for (const auto& e : echoes) best = std::min(best, std::hypot(e.u_px - c.x(), e.v_px - c.y()));
    EXPECT_LT(best, 0.1) << c.transpose();
  }
}

TEST(DetectWireEchoes, DarkImageHasNoEchoes) {
  const cv::Mat img = Blobs(64, 64, {}, 5, 3, 2);
  EXPECT_TRUE(DetectWireEchoes(img, {0.15, 0.2}, WireDetectionConfig{}).empty());
}

}  // namespace
}  // namespace bifurc
