#include "pipeline/method/bifurcation.h"
#include "pipeline/core/small_helpers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

namespace bifurc {

namespace {
using internal::FindRoot;

bool WithinAll(const std::vector<BifurcationPair>& pairs, const std::vector<size_t>& group,
               size_t k, double group_m) {
  for (size_t g : group)
    if ((pairs[g].midpoint_W - pairs[k].midpoint_W).norm() >= group_m) return false;
  return true;
}

// Single linkage over pairs [first, end): pairs closer than group_m join, transitively (so
// groups can chain along vessels that run close together).
std::vector<std::vector<size_t>> SingleLinkage(const std::vector<BifurcationPair>& pairs,
                                               size_t first, double group_m) {
  const size_t n = pairs.size() - first;
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if ((pairs[first + i].midpoint_W - pairs[first + j].midpoint_W).norm() < group_m)
        parent[FindRoot(parent, i)] = FindRoot(parent, j);
  std::vector<int> group_of_root(n, -1);
  std::vector<std::vector<size_t>> groups;
  for (size_t i = 0; i < n; ++i) {  // pairs are in time order of their first point
    const int root = FindRoot(parent, i);
    if (group_of_root[root] < 0) {
      group_of_root[root] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[group_of_root[root]].push_back(first + i);
  }
  return groups;
}

// Complete linkage in time order: each pair joins the earliest group whose every pair is
// within group_m, else starts a group.
std::vector<std::vector<size_t>> CompleteLinkage(const std::vector<BifurcationPair>& pairs,
                                                 size_t first, double group_m) {
  std::vector<std::vector<size_t>> groups;
  for (size_t k = first; k < pairs.size(); ++k) {
    bool placed = false;
    for (auto& g : groups)
      if (WithinAll(pairs, g, k, group_m)) {
        g.push_back(k);
        placed = true;
        break;
      }
    if (!placed) groups.push_back({k});
  }
  return groups;
}

// Runs of consecutive frames per pair of source tracks; one group per run: its earliest pair
// and the later pairs of the run within group_m of every pair taken so far.
std::vector<std::vector<size_t>> SourcePairRuns(const std::vector<BifurcationPair>& pairs,
                                                size_t first, double group_m) {
  std::vector<size_t> order(pairs.size() - first);
  std::iota(order.begin(), order.end(), first);
  auto key = [&](size_t k) {
    const int a = pairs[k].a.source_track, b = pairs[k].b.source_track;
    return std::make_pair(std::min(a, b), std::max(a, b));
  };
  // Pairs are in time order of their first point; a stable sort keeps it within each key.
  std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return key(x) < key(y); });
  std::vector<std::vector<size_t>> groups;
  size_t i = 0;
  while (i < order.size()) {
    // One run: same source pair, each pair's first frame at most one after the run's last.
    size_t j = i + 1;
    int last_frame = pairs[order[i]].b.frame_index;
    while (j < order.size() && key(order[j]) == key(order[i]) &&
           pairs[order[j]].a.frame_index <= last_frame + 1) {
      last_frame = std::max(last_frame, pairs[order[j]].b.frame_index);
      ++j;
    }
    std::vector<size_t> g = {order[i]};
    for (size_t k = i + 1; k < j; ++k)
      if (WithinAll(pairs, g, order[k], group_m)) g.push_back(order[k]);
    groups.push_back(std::move(g));
    i = j;
  }
  // In time order of each group's first pair, as the other rules give them.
  std::stable_sort(groups.begin(), groups.end(), [&](const auto& x, const auto& y) {
    return pairs[x.front()].a.time_s < pairs[y.front()].a.time_s;
  });
  return groups;
}

// The groups of pairs [first, end) under the configured rule; pairs in no group (the tail of
// a source-pair run) keep group -1.
std::vector<std::vector<size_t>> GroupPairs(const std::vector<BifurcationPair>& pairs, size_t first,
                                            const PipelineConfig& config) {
  const double group_m = config.bifurcation_group_mm * 1e-3;
  switch (config.bifurcation_grouping) {
    case BifurcationGrouping::kSingleLinkage:
      return SingleLinkage(pairs, first, group_m);
    case BifurcationGrouping::kCompleteLinkage:
      return CompleteLinkage(pairs, first, group_m);
    case BifurcationGrouping::kSourcePairRuns:
      break;
  }
  return SourcePairRuns(pairs, first, group_m);
}

std::optional<InsertionPoint> FindInsertion(const MergedTrack& m, const Bifurcation& b,
                                            const PipelineConfig& cfg) {
  std::optional<InsertionPoint> best;
  double best_err = 0;
  for (const TrackPoint& p : m.points) {
    if (p.interpolated) continue;
    if (p.source_track != b.source_track_a && p.source_track != b.source_track_b) continue;
    const bool cranial = cfg.cranial == CranialDirection::kEarlier ? p.time_s < b.time_s
                                                                   : p.time_s > b.time_s;
    if (!cranial) continue;
    const double d_mm = (p.p_W - b.position_W).norm() * 1e3;
    const double err = std::abs(d_mm - cfg.insertion_offset_mm);
    if (!best || err < best_err) {
      best = InsertionPoint{p, d_mm};
      best_err = err;
    }
  }
  return best;
}

// bifurcation_pairs: branch_start. Keeps the groups whose earliest pair holds the first
// (measured) point of one of its two tracks, outside the sweep's first frame; of the groups
// sharing one branch start, the one with the nearest partner.
std::vector<std::vector<size_t>> BranchStartGroups(const std::vector<BifurcationPair>& pairs,
                                                   std::vector<std::vector<size_t>> groups,
                                                   const std::map<int, int>& first_frame, int sweep_first) {
  struct Start {
    size_t group;
    double distance_mm;
  };
  std::map<std::pair<int, int>, Start> best;  // (track, frame) of the branch start -> group
  for (size_t gi = 0; gi < groups.size(); ++gi) {
    const auto& g = groups[gi];
    const size_t e = *std::min_element(g.begin(), g.end(), [&](size_t x, size_t y) {
      return pairs[x].a.time_s + pairs[x].b.time_s < pairs[y].a.time_s + pairs[y].b.time_s;
    });
    const BifurcationPair& p = pairs[e];
    for (const TrackPoint* q : {&p.a, &p.b}) {
      const auto it = first_frame.find(q->source_track);
      if (q->interpolated || it == first_frame.end() || it->second != q->frame_index) continue;
      if (q->frame_index == sweep_first) continue;
      const auto key = std::make_pair(q->source_track, q->frame_index);
      const auto b = best.find(key);
      if (b == best.end() || p.distance_mm < b->second.distance_mm) best[key] = {gi, p.distance_mm};
    }
  }
  std::vector<bool> keep(groups.size(), false);
  for (const auto& [key, start] : best) keep[start.group] = true;
  std::vector<std::vector<size_t>> kept;
  for (size_t gi = 0; gi < groups.size(); ++gi)
    if (keep[gi]) kept.push_back(std::move(groups[gi]));
  return kept;
}
}  // namespace

BifurcationResult FindBifurcations(const std::vector<MergedTrack>& merged,
                                   const PipelineConfig& config) {
  BifurcationResult r;
  const double dbd_m = config.delta_bd_mm * 1e-3;
  // First measured frame of every source track, and of the sweep (branch_start).
  std::map<int, int> first_frame;
  int sweep_first = std::numeric_limits<int>::max();
  for (const MergedTrack& m : merged)
    for (const TrackPoint& p : m.points) {
      if (p.interpolated) continue;
      auto it = first_frame.find(p.source_track);
      if (it == first_frame.end()) first_frame[p.source_track] = p.frame_index;
      else it->second = std::min(it->second, p.frame_index);
      sweep_first = std::min(sweep_first, p.frame_index);
    }
  for (const MergedTrack& m : merged) {
    if (m.source_tracks.size() < 2) continue;
    // Qualifying pairs; points are time-sorted, so scan a window of delta_t.
    const size_t first_pair = r.pairs.size();
    const auto& pts = m.points;
    for (size_t i = 0; i < pts.size(); ++i) {
      for (size_t j = i + 1; j < pts.size() && pts[j].time_s - pts[i].time_s < config.delta_t_s;
           ++j) {
        if (pts[i].source_track == pts[j].source_track) continue;
        const double d = (pts[i].p_W - pts[j].p_W).norm();
        if (d >= dbd_m) continue;
        BifurcationPair p;
        p.merged_track = m.id;
        p.a = pts[i];
        p.b = pts[j];
        p.distance_mm = d * 1e3;
        p.midpoint_W = 0.5 * (pts[i].p_W + pts[j].p_W);
        r.pairs.push_back(p);
      }
    }
    // Group this track's pairs into bifurcations.
    std::vector<std::vector<size_t>> groups = GroupPairs(r.pairs, first_pair, config);
    if (config.bifurcation_pairs == BifurcationPairs::kBranchStart)
      groups = BranchStartGroups(r.pairs, std::move(groups), first_frame, sweep_first);
    for (const auto& g : groups) {
      const size_t earliest = *std::min_element(g.begin(), g.end(), [&](size_t x, size_t y) {
        const double tx = r.pairs[x].a.time_s + r.pairs[x].b.time_s;
        const double ty = r.pairs[y].a.time_s + r.pairs[y].b.time_s;
        return tx < ty;
      });
      const BifurcationPair& e = r.pairs[earliest];
      Bifurcation b;
      b.merged_track = m.id;
      b.time_s = 0.5 * (e.a.time_s + e.b.time_s);
      b.source_track_a = e.a.source_track;
      b.source_track_b = e.b.source_track;
      b.pair_count = static_cast<int>(g.size());
      if (config.bifurcation_point == BifurcationPoint::kEarliestPair) {
        b.position_W = e.midpoint_W;
      } else {
        for (size_t k : g) b.position_W += r.pairs[k].midpoint_W;
        b.position_W /= static_cast<double>(g.size());
      }
      const int index = static_cast<int>(r.bifurcations.size());
      for (size_t k : g) r.pairs[k].group = index;
      b.insertion = FindInsertion(m, b, config);
      r.bifurcations.push_back(b);
    }
  }
  std::vector<size_t> order(r.bifurcations.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) {
    return r.bifurcations[x].time_s < r.bifurcations[y].time_s;
  });
  std::vector<Bifurcation> sorted;
  std::vector<int> new_index(order.size());
  for (size_t k = 0; k < order.size(); ++k) {
    new_index[order[k]] = static_cast<int>(k);
    sorted.push_back(r.bifurcations[order[k]]);
  }
  for (auto& p : r.pairs)
    if (p.group >= 0) p.group = new_index[p.group];
  r.bifurcations = std::move(sorted);
  return r;
}

}  // namespace bifurc
