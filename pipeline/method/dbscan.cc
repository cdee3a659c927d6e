#include "pipeline/method/dbscan.h"

#include "pipeline/core/check.h"

namespace bifurc {

std::vector<int> Dbscan(const std::vector<Eigen::Vector3d>& points, double eps, int min_points) {
  BIFURC_CHECK(eps >= 0 && min_points >= 1);
  const int n = static_cast<int>(points.size());
  const double eps2 = eps * eps;
  // Neighbourhoods (brute force: tracks hold at most a few thousand points).
  std::vector<std::vector<int>> nbrs(n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if ((points[i] - points[j]).squaredNorm() <= eps2) nbrs[i].push_back(j);
  constexpr int kUnvisited = -2, kNoise = -1;
  std::vector<int> label(n, kUnvisited);
  int cluster = 0;
  for (int i = 0; i < n; ++i) {
    if (label[i] != kUnvisited) continue;
    if (static_cast<int>(nbrs[i].size()) < min_points) {
      label[i] = kNoise;  // may become a border point of a later cluster
      continue;
    }
    // Expand a new cluster from core point i.
    label[i] = cluster;
    std::vector<int> frontier(nbrs[i].begin(), nbrs[i].end());
    for (size_t k = 0; k < frontier.size(); ++k) {
      const int q = frontier[k];
      if (label[q] == kNoise) label[q] = cluster;  // border point
      if (label[q] != kUnvisited) continue;
      label[q] = cluster;
      if (static_cast<int>(nbrs[q].size()) >= min_points)
        frontier.insert(frontier.end(), nbrs[q].begin(), nbrs[q].end());
    }
    ++cluster;
  }
  return label;
}

}  // namespace bifurc
