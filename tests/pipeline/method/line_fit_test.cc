#include "pipeline/method/line_fit.h"

#include <gtest/gtest.h>

#include <random>

namespace bifurc {
namespace {

Line3 L(Eigen::Vector3d s, Eigen::Vector3d v) { return {s, v.normalized()}; }

TEST(ClosestApproach, CrossingLinesMeetAtTheirIntersection) {
  const Eigen::Vector3d x(1, 2, 3);
  const Line3 a = L(x + 4 * Eigen::Vector3d(1, 1, 0).normalized(), Eigen::Vector3d(1, 1, 0));
  const Line3 b = L(x - 2 * Eigen::Vector3d(0, 1, 1).normalized(), Eigen::Vector3d(0, 1, 1));
  const auto c = ComputeClosestApproach(a, b, 1e-9);
  EXPECT_FALSE(c.parallel);
  EXPECT_NEAR(c.distance, 0, 1e-12);
  EXPECT_NEAR((c.midpoint - x).norm(), 0, 1e-12);
  EXPECT_NEAR(c.t1, -4, 1e-12);
  EXPECT_NEAR(c.t2, 2, 1e-12);
}

TEST(ClosestApproach, SkewLinesMatchConstructedClosestPoints) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> g(0, 1);
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d u = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    Eigen::Vector3d v = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    if (std::abs(u.dot(v)) > 0.95) continue;
    const Eigen::Vector3d n = u.cross(v).normalized();
    const Eigen::Vector3d p1(g(rng), g(rng), g(rng));
    const double gap = 0.5 + std::abs(g(rng));
    const Eigen::Vector3d p2 = p1 + gap * n;  // closest points by construction
    const double s1 = g(rng) * 3, s2 = g(rng) * 3;
    const auto c = ComputeClosestApproach(L(p1 - s1 * u, u), L(p2 - s2 * v, v), 1e-9);
    EXPECT_NEAR(c.distance, gap, 1e-9);
    EXPECT_NEAR((c.p1 - p1).norm(), 0, 1e-9);
    EXPECT_NEAR((c.p2 - p2).norm(), 0, 1e-9);
    EXPECT_NEAR(c.t1, s1, 1e-9);
    EXPECT_NEAR(c.t2, s2, 1e-9);
  }
}

TEST(ClosestApproach, ParallelLinesAreFlaggedWithTheirDistance) {
  const auto c = ComputeClosestApproach(L({0, 0, 0}, {0, 1, 0}), L({3, 5, 4}, {0, -1, 0}), 1e-9);
  EXPECT_TRUE(c.parallel);
  EXPECT_NEAR(c.denominator, 0, 1e-12);
  EXPECT_NEAR(c.distance, 5, 1e-12);
  // Nearly parallel below the tolerance: |D| = sin^2(angle).
  const double a = 1e-4;
  const auto d = ComputeClosestApproach(L({0, 0, 0}, {0, 1, 0}), L({1, 0, 0}, {std::sin(a), std::cos(a), 0}), 1e-6);
  EXPECT_TRUE(d.parallel);
  EXPECT_NEAR(-d.denominator, std::sin(a) * std::sin(a), 1e-15);
}

TEST(LineFit, RecoversDirectionAndCentroidForwardInTime) {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> noise(0, 1e-4);
  Track t;
  const Eigen::Vector3d dir = Eigen::Vector3d(0.2, -1, 0.1).normalized();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < 50; ++i) {
    TrackPoint p;
    p.frame_index = i;
    p.p_W = Eigen::Vector3d(1, 2, 3) + 0.002 * i * dir + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    mean += p.p_W / 50;
    t.points.push_back(p);
  }
  const Line3 line = FitLine(t);
  EXPECT_GT(line.V.dot(dir), 0.9999);
  EXPECT_NEAR((line.S - mean).norm(), 0, 1e-12);
  EXPECT_NEAR(LineAngleDeg(line, L({0, 0, 0}, -dir)), 0, 0.1);
}

TEST(LineFit, InterpolatesMissingFramesLinearlyInTime) {
  Track t;
  std::vector<double> times;
  for (int i = 0; i < 10; ++i) times.push_back(0.1 * i);
  for (int f : {2, 3, 7}) {
    TrackPoint p;
    p.frame_index = f;
    p.time_s = times[f];
    p.p_W = Eigen::Vector3d(0, f, 0);
    p.source_track = 4;
    t.points.push_back(p);
  }
  InterpolateGaps(&t, times);
  ASSERT_EQ(t.points.size(), 6u);  // frames 2..7
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(t.points[k].frame_index, 2 + k);
    EXPECT_NEAR(t.points[k].p_W.y(), 2 + k, 1e-12);
    EXPECT_EQ(t.points[k].interpolated, k >= 2 && k <= 4);
    EXPECT_EQ(t.points[k].source_track, 4);
  }
}

}  // namespace
}  // namespace bifurc
