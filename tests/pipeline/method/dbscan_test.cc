#include "pipeline/method/dbscan.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

namespace bifurc {
namespace {

// The definition, computed independently: core points, clusters as connected components of
// the core graph (BFS), border points within eps of some core, noise otherwise.
struct Reference {
  std::vector<bool> core;
  std::vector<int> core_component;  // -1 for non-core
};

Reference ComputeReference(const std::vector<Eigen::Vector3d>& p, double eps, int min_pts) {
  const int n = p.size();
  Reference r;
  r.core.assign(n, false);
  for (int i = 0; i < n; ++i) {
    int cnt = 0;
    for (int j = 0; j < n; ++j) cnt += (p[i] - p[j]).norm() <= eps;
    r.core[i] = cnt >= min_pts;
  }
  r.core_component.assign(n, -1);
  int comp = 0;
  for (int i = 0; i < n; ++i) {
    if (!r.core[i] || r.core_component[i] >= 0) continue;
    std::vector<int> stack{i};
    r.core_component[i] = comp;
    while (!stack.empty()) {
      const int q = stack.back();
      stack.pop_back();
      for (int j = 0; j < n; ++j)
        if (r.core[j] && r.core_component[j] < 0 && (p[q] - p[j]).norm() <= eps) {
          r.core_component[j] = comp;
          stack.push_back(j);
        }
    }
    ++comp;
  }
  return r;
}

TEST(Dbscan, AgreesWithTheDefinitionOnRandomClouds) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Eigen::Vector3d> pts;
    const int clusters = 1 + trial % 4;
    for (int c = 0; c < clusters; ++c) {
      const Eigen::Vector3d centre(u(rng), u(rng), u(rng));
      for (int k = 0; k < 15; ++k) pts.push_back(centre + 0.6 * Eigen::Vector3d(g(rng), g(rng), g(rng)));
    }
    for (int k = 0; k < 10; ++k) pts.push_back(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    const double eps = 0.8 + 0.1 * (trial % 5);
    const int min_pts = 3 + trial % 3;
    const auto label = Dbscan(pts, eps, min_pts);
    const Reference ref = ComputeReference(pts, eps, min_pts);

    std::map<int, int> comp_to_label;  // the labelling must be a bijection on core components
    std::set<int> labels_used;
    for (size_t i = 0; i < pts.size(); ++i) {
      if (!ref.core[i]) continue;
      ASSERT_GE(label[i], 0);
      auto [it, inserted] = comp_to_label.emplace(ref.core_component[i], label[i]);
      if (inserted) {
        EXPECT_TRUE(labels_used.insert(label[i]).second) << "two components share a label";
      } else {
        EXPECT_EQ(it->second, label[i]);
      }
    }
    for (size_t i = 0; i < pts.size(); ++i) {
      if (ref.core[i]) continue;
      // Border iff within eps of a core point; then its label is one of those cores' clusters.
      std::set<int> allowed;
      for (size_t j = 0; j < pts.size(); ++j)
        if (ref.core[j] && (pts[i] - pts[j]).norm() <= eps) allowed.insert(comp_to_label[ref.core_component[j]]);
      if (allowed.empty()) {
        EXPECT_EQ(label[i], -1) << "point " << i << " should be noise";
      } else {
        EXPECT_TRUE(allowed.count(label[i])) << "border point " << i << " got " << label[i];
      }
    }
  }
}

TEST(Dbscan, IsolatedOutlierOfALineIsNoise) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 20; ++i) pts.push_back(Eigen::Vector3d(0, i * 1.0, 0));
  pts.push_back(Eigen::Vector3d(8, 10, 0));
  const auto label = Dbscan(pts, 2.0, 3);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(label[i], 0);
  EXPECT_EQ(label[20], -1);
}

}  // namespace
}  // namespace bifurc
