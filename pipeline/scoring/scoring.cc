#include "pipeline/scoring/scoring.h"

#include <algorithm>
#include <cmath>

#include "pipeline/core/check.h"
#include "pipeline/core/random.h"
#include "pipeline/method/hungarian.h"

namespace bifurc {

namespace {
using json = nlohmann::json;


// One-to-one matches (detection, truth) within `tol_m` of the carina.
std::vector<std::pair<int, int>> Match(const std::vector<Bifurcation>& found,
                                       const std::vector<TrueBifurcation>& truth, double tol_m,
                                       Matching rule) {
  const int nd = static_cast<int>(found.size()), nt = static_cast<int>(truth.size());
  Eigen::MatrixXd d(nd, nt);
  for (int i = 0; i < nd; ++i)
    for (int t = 0; t < nt; ++t) d(i, t) = (found[i].position_W - truth[t].carina_W).norm();
  std::vector<std::pair<int, int>> pairs;
  if (nd == 0 || nt == 0) return pairs;
  if (rule == Matching::kHungarian) {
    // Pairs beyond the tolerance cost more than any set of valid pairs can: the solution has
    // the most valid matches, then the least total distance among them.
    const double forbid = 1.0 + tol_m * (std::min(nd, nt) + 1);
    Eigen::MatrixXd cost = d;
    for (int i = 0; i < nd; ++i)
      for (int t = 0; t < nt; ++t)
        if (d(i, t) > tol_m) cost(i, t) = forbid;
    const std::vector<int> col = SolveAssignment(cost);
    for (int i = 0; i < nd; ++i)
      if (col[i] >= 0 && d(i, col[i]) <= tol_m) pairs.emplace_back(i, col[i]);
    return pairs;
  }
  // Nearest first.
  std::vector<std::tuple<double, int, int>> all;
  for (int i = 0; i < nd; ++i)
    for (int t = 0; t < nt; ++t)
      if (d(i, t) <= tol_m) all.emplace_back(d(i, t), i, t);
  std::sort(all.begin(), all.end());
  std::vector<bool> used_d(nd, false), used_t(nt, false);
  for (const auto& [dist, i, t] : all) {
    if (used_d[i] || used_t[t]) continue;
    used_d[i] = used_t[t] = true;
    pairs.emplace_back(i, t);
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}
}  // namespace

SweepTruth WithLabelNoise(const SweepTruth& truth, const Eigen::Vector3d& sweep_direction_W,
                          const ScoringConfig& config, uint64_t seed) {
  if (config.label_along_sweep_sd_mm <= 0 && config.label_in_plane_sd_mm <= 0) return truth;
  BIFURC_CHECK(sweep_direction_W.norm() > 0);
  const Eigen::Vector3d d = sweep_direction_W.normalized();
  // Two in-plane axes: perpendicular to d, the first as horizontal as d allows.
  Eigen::Vector3d a = d.cross(Eigen::Vector3d::UnitZ());
  if (a.norm() < 1e-6) a = d.cross(Eigen::Vector3d::UnitX());
  a.normalize();
  const Eigen::Vector3d b = d.cross(a).normalized();
  // SplitMix64 counters and Box-Muller (pipeline/core/random.h): portable, independent per
  // bifurcation and axis.
  auto uniform = [&](uint64_t k) { return UniformNonzero01(SplitMix64(SplitMix64(seed ^ 0x1abe15ULL) ^ k)); };
  auto normal = [&](uint64_t k) { return BoxMuller(uniform(2 * k), uniform(2 * k + 1)); };
  SweepTruth t = truth;
  for (size_t i = 0; i < t.bifurcations.size(); ++i) {
    // The experts labelled the target; the other true bifurcations only keep real ones from
    // counting as false positives, and stay exact (a moved venous junction would otherwise
    // capture the arterial detection in the one-to-one matching).
    if (t.bifurcations[i].name != t.target) continue;
    const Eigen::Vector3d offset = (config.label_along_sweep_sd_mm * normal(3 * i) * d +
                                    config.label_in_plane_sd_mm * normal(3 * i + 1) * a +
                                    config.label_in_plane_sd_mm * normal(3 * i + 2) * b) * 1e-3;
    t.bifurcations[i].labelled = true;
    t.bifurcations[i].label_W = t.bifurcations[i].carina_W + offset;
  }
  return t;
}

bool Covers(const SweepExtent& extent, const Eigen::Vector3d& p_W) {
  const size_t n = extent.X_WI.size();
  auto inside = [&](const Eigen::Vector3d& p_I) {
    return p_I.x() >= 0 && p_I.x() <= extent.width_m && p_I.y() >= 0 && p_I.y() <= extent.depth_m;
  };
  for (size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector3d a = extent.X_WI[i].inverse() * p_W;
    const Eigen::Vector3d b = extent.X_WI[i + 1].inverse() * p_W;
    if (a.z() * b.z() <= 0 && (inside(a) || inside(b))) return true;
  }
  return n == 1 && std::abs((extent.X_WI[0].inverse() * p_W).z()) < 1e-9 &&
         inside(extent.X_WI[0].inverse() * p_W);
}

InsertionRange ClipRangeToSweep(const InsertionRange& range, const SweepExtent& extent) {
  return ClipRange(range, [&extent](const Eigen::Vector3d& p_W) { return Covers(extent, p_W); }, "sweep");
}

InsertionScore ScoreInsertionPoint(const Eigen::Vector3d& p_W, const InsertionRange& range) {
  InsertionScore s;
  s.available = range.available && range.samples.size() >= 2;
  if (!s.available) return s;
  const auto& smp = range.samples;
  const size_t segments = smp.size() - 1;
  // The segment nearest to the point (clamped projection).
  double best = std::numeric_limits<double>::infinity(), best_t = 0;
  size_t best_k = 0;
  for (size_t k = 0; k < segments; ++k) {
    const Eigen::Vector3d a = smp[k].p_W, ab = smp[k + 1].p_W - a;
    const double t = ab.squaredNorm() > 0 ? (p_W - a).dot(ab) / ab.squaredNorm() : 0.0;
    const double d = (p_W - (a + std::clamp(t, 0.0, 1.0) * ab)).norm();
    if (d < best) best = d, best_t = t, best_k = k;
  }
  const Eigen::Vector3d a = smp[best_k].p_W, ab = smp[best_k + 1].p_W - a;
  const double len = ab.norm();
  // Beyond an end of the range: the overshoot along the axis (flat ends).
  double over = 0;
  if (best_k == 0 && best_t < 0) over = -best_t * len;
  if (best_k + 1 == segments && best_t > 1) over = (best_t - 1) * len;
  const double tc = std::clamp(best_t, 0.0, 1.0);
  const double radius = (1 - tc) * smp[best_k].radius_m + tc * smp[best_k + 1].radius_m;
  const double radial = over > 0 ? std::sqrt(std::max(0.0, best * best - over * over)) : best;
  const double outside = std::max(0.0, radial - radius);
  s.hit = over <= 0 && radial <= radius;
  s.distance_to_range_mm = std::hypot(over, outside) * 1e3;
  s.distance_to_centreline_mm = radial * 1e3;
  s.lumen_radius_mm = radius * 1e3;
  s.cranial_distance_mm =
      ((1 - best_t) * smp[best_k].cranial_distance_m + best_t * smp[best_k + 1].cranial_distance_m) * 1e3;
  return s;
}

Score ScoreDetections(const std::vector<Bifurcation>& found, const SweepTruth& truth,
                      const SweepExtent* extent, const ScoringConfig& config) {
  Score s;
  // The ranges as scored: an anatomy whose range is marked on the sweep keeps the imaged part.
  auto scored_range = [extent](const InsertionRange& r) {
    return extent && r.clip == InsertionClip::kScanned ? ClipRangeToSweep(r, *extent) : r;
  };
  s.insertion_range = scored_range(truth.insertion);
  const InsertionRange junction_range = scored_range(truth.insertion_from_junction);
  for (const TrueBifurcation& b : truth.bifurcations) {
    TruthOutcome o;
    o.name = b.name;
    o.target = b.name == truth.target;
    o.covered = extent == nullptr || Covers(*extent, b.carina_W);
    s.truth.push_back(o);
  }
  s.detections.resize(found.size());
  for (const auto& [i, t] : Match(found, truth.bifurcations, config.match_tolerance_mm * 1e-3, config.matching)) {
    s.detections[i].truth = t;
    s.truth[t].detection = i;
  }
  for (size_t i = 0; i < found.size(); ++i) {
    DetectionOutcome& d = s.detections[i];
    if (d.truth >= 0) {
      const TrueBifurcation& b = truth.bifurcations[d.truth];
      d.error_to_carina_mm = (found[i].position_W - b.ErrorReference()).norm() * 1e3;
      d.error_to_junction_mm = (found[i].position_W - b.junction_W).norm() * 1e3;
    }
    if (found[i].insertion) d.insertion = ScoreInsertionPoint(found[i].insertion->point.p_W, s.insertion_range);
    if (d.truth >= 0) ++s.true_positives; else ++s.false_positives;
  }
  for (const TruthOutcome& o : s.truth) {
    if (o.covered && o.detection < 0) ++s.false_negatives;
    if (!o.target) continue;
    s.target_covered = o.covered;
    s.target_found = o.detection >= 0;
    if (s.target_found) {
      s.target_error_mm = s.detections[o.detection].error_to_carina_mm;
      s.junction_error_mm = s.detections[o.detection].error_to_junction_mm;
    }
  }
  s.success = s.false_positives == 0 && (s.target_found || !s.target_covered);
  s.insertion_range_available = s.insertion_range.available;
  if (!found.empty() && found[0].insertion) {
    s.insertion = ScoreInsertionPoint(found[0].insertion->point.p_W, s.insertion_range);
    s.insertion_vs_junction_range = ScoreInsertionPoint(found[0].insertion->point.p_W, junction_range);
  }
  return s;
}

}  // namespace bifurc
