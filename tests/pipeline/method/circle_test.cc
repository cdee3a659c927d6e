#include "pipeline/method/circle.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

namespace bifurc {
namespace {

// Brute force MEC: the smallest circle through 2 or 3 points that contains all points.
double BruteForceRadius(const std::vector<cv::Point>& p) {
  auto contains_all = [&](double cx, double cy, double r) {
    for (const auto& q : p)
      if (std::hypot(q.x - cx, q.y - cy) > r + 1e-9) return false;
    return true;
  };
  double best = std::numeric_limits<double>::infinity();
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i; j < n; ++j) {
      const double cx = 0.5 * (p[i].x + p[j].x), cy = 0.5 * (p[i].y + p[j].y);
      const double r = std::hypot(p[i].x - cx, p[i].y - cy);
      if (r < best && contains_all(cx, cy, r)) best = r;
      for (size_t k = j + 1; k < n; ++k) {
        const double ax = p[i].x, ay = p[i].y, bx = p[j].x, by = p[j].y, qx = p[k].x, qy = p[k].y;
        const double d = 2 * (ax * (by - qy) + bx * (qy - ay) + qx * (ay - by));
        if (std::abs(d) < 1e-12) continue;
        const double ux = ((ax * ax + ay * ay) * (by - qy) + (bx * bx + by * by) * (qy - ay) +
                           (qx * qx + qy * qy) * (ay - by)) / d;
        const double uy = ((ax * ax + ay * ay) * (qx - bx) + (bx * bx + by * by) * (ax - qx) +
                           (qx * qx + qy * qy) * (bx - ax)) / d;
        const double rr = std::hypot(ax - ux, ay - uy);
        if (rr < best && contains_all(ux, uy, rr)) best = rr;
      }
    }
  return best;
}

TEST(Circle, MinEnclosingCircleMatchesBruteForce) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> coord(0, 60), count(1, 25);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<cv::Point> pts(count(rng));
    for (auto& q : pts) q = {coord(rng), coord(rng)};
    const Circle c = MinEnclosingCircle(pts);
    const double ref = BruteForceRadius(pts);
    EXPECT_NEAR(c.radius_px, ref, 1e-3 * std::max(1.0, ref)) << "trial " << trial;
    for (const auto& q : pts) EXPECT_LE(std::hypot(q.x - c.u_px, q.y - c.v_px), c.radius_px + 1e-9);
  }
}

TEST(Circle, MaskMecEqualsMecOfAllPixels) {
  cv::Mat m = cv::Mat::zeros(40, 50, CV_8U);
  cv::ellipse(m, {25, 20}, {15, 8}, 20, 0, 360, 255, -1);
  std::vector<cv::Point> all;
  cv::findNonZero(m, all);
  const Circle a = MinEnclosingCircleOfMask(m, {3, 4});
  const Circle b = MinEnclosingCircle(all);
  EXPECT_NEAR(a.radius_px, b.radius_px, 1e-3);
  EXPECT_NEAR(a.u_px, b.u_px + 3, 1e-3);
  EXPECT_NEAR(a.v_px, b.v_px + 4, 1e-3);
}

}  // namespace
}  // namespace bifurc
