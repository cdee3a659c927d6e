#include "phantoms/ground_truth.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <queue>
#include <unordered_map>
#include <vector>

#include "phantoms/vessel_tree.h"
#include "pipeline/core/check.h"

namespace bifurc {
namespace {

const Vessel& FindVessel(const VesselTree& tree, int id) {
  for (const Vessel& v : tree.vessels)
    if (v.id == id) return v;
  BIFURC_CHECK_MSG(false, "tree '" << tree.name << "' has no vessel " << id);
}

// Cell states of a PlaneSlice: a dense square window of cells around the plane's origin,
// reused from slice to slice (only the touched cells are reset), and a hash map beyond it.
class SliceCells {
 public:
  explicit SliceCells(int half_width) : w_(half_width), dense_(size_t(2 * w_ + 1) * (2 * w_ + 1), 0) {}
  uint8_t& operator()(int i, int j) {
    if (std::abs(i) <= w_ && std::abs(j) <= w_) {
      const size_t k = size_t(i + w_) * (2 * w_ + 1) + size_t(j + w_);
      if (dense_[k] == 0) touched_.push_back(k);
      return dense_[k];
    }
    return far_[(uint64_t(uint32_t(i)) << 32) | uint32_t(j)];
  }
  void Clear() {
    for (size_t k : touched_) dense_[k] = 0;
    touched_.clear();
    far_.clear();
  }

 private:
  int w_;
  std::vector<uint8_t> dense_;
  std::vector<size_t> touched_;
  std::unordered_map<uint64_t, uint8_t> far_;
};

// The lumen of a tree cut by a plane, sampled lazily on a grid and flood-filled (the flood
// fill visits each cell once). `cells` must be clear; it is cleared again when the slice ends.
class PlaneSlice {
 public:
  PlaneSlice(const TreeField& field, const Eigen::Vector3d& origin, const Eigen::Vector3d& e1,
             const Eigen::Vector3d& e2, double h, SliceCells* cells)
      : field_(field), origin_(origin), e1_(e1), e2_(e2), h_(h), state_(*cells) {}
  ~PlaneSlice() { state_.Clear(); }
  PlaneSlice(const PlaneSlice&) = delete;
  PlaneSlice& operator=(const PlaneSlice&) = delete;

  Eigen::Vector3d Point(int i, int j) const { return origin_ + (i * h_) * e1_ + (j * h_) * e2_; }
  std::pair<int, int> Cell(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d q = p - origin_;
    return {static_cast<int>(std::lround(q.dot(e1_) / h_)),
            static_cast<int>(std::lround(q.dot(e2_) / h_))};
  }
  bool Inside(int i, int j) { return (Lookup(i, j) & kInside) != 0; }
  // The inside cells 4-connected to `start` (empty if start is outside), in breadth-first order
  // (neighbours +i, -i, +j, -j); bounded for safety. If `stop` is given, the search ends (and
  // *reached is set) as soon as that cell is found.
  std::vector<std::pair<int, int>> Component(std::pair<int, int> start,
                                             const std::pair<int, int>* stop = nullptr,
                                             bool* reached = nullptr, size_t limit = 4000000) {
    std::vector<std::pair<int, int>> out;
    if (reached) *reached = false;
    if (!Inside(start.first, start.second)) return out;
    std::queue<std::pair<int, int>> q;
    q.push(start);
    Lookup(start.first, start.second) |= kSeen;
    while (!q.empty() && out.size() < limit) {
      const auto c = q.front();
      q.pop();
      out.push_back(c);
      if (stop && c == *stop) {
        *reached = true;
        return out;
      }
      const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        uint8_t& n = Lookup(c.first + di[k], c.second + dj[k]);
        if (n & kSeen) continue;
        n |= kSeen;
        if (n & kInside) q.push({c.first + di[k], c.second + dj[k]});
      }
    }
    return out;
  }
  // The cells of `component` with a 4-neighbour outside the lumen, in the component's order.
  std::vector<std::pair<int, int>> Border(const std::vector<std::pair<int, int>>& component) {
    std::vector<std::pair<int, int>> out;
    for (const auto& c : component)
      if (!Inside(c.first + 1, c.second) || !Inside(c.first - 1, c.second) ||
          !Inside(c.first, c.second + 1) || !Inside(c.first, c.second - 1))
        out.push_back(c);
    return out;
  }

 private:
  static constexpr uint8_t kKnown = 1, kInside = 2, kSeen = 4;
  // The state of cell (i, j), evaluating the field the first time.
  uint8_t& Lookup(int i, int j) {
    uint8_t& s = state_(i, j);
    if (!(s & kKnown)) s = kKnown | (field_.IsInside(Point(i, j)) ? kInside : 0);
    return s;
  }

  const TreeField& field_;
  Eigen::Vector3d origin_, e1_, e2_;
  double h_;
  SliceCells& state_;
};

}  // namespace

Eigen::Vector3d FindCarina(const VesselTree& tree, const Junction& junction, double resolution_m,
                           double* offset_m) {
  const TreeField field(tree);
  const Vessel& parent = FindVessel(tree, junction.parent_id);
  const Vessel& b0 = FindVessel(tree, junction.branch_ids[0]);
  const Vessel& b1 = FindVessel(tree, junction.branch_ids[1]);
  const Eigen::Vector3d J = parent.nodes.back().p_L;
  const Eigen::Vector3d t =
      (parent.nodes.back().p_L - parent.nodes[parent.nodes.size() - 2].p_L).normalized();
  const Eigen::Vector3d e1 = t.unitOrthogonal();
  const Eigen::Vector3d e2 = t.cross(e1);
  const double r = std::max(parent.nodes.back().semi_width_m, parent.nodes.back().semi_height_m);
  // Dense cell states over +-6 parent radii around the plane origin (the branch lumens just
  // after they separate lie there); farther cells, if any, go to the hash map.
  SliceCells cells(static_cast<int>(std::ceil(6 * r / resolution_m)));

  // Where branch b's centreline crosses the plane at offset s (walking its polyline).
  auto centre_at = [&](const Vessel& b, double s, Eigen::Vector3d* p) {
    for (size_t i = 0; i + 1 < b.nodes.size(); ++i) {
      const double sa = (b.nodes[i].p_L - J).dot(t), sb = (b.nodes[i + 1].p_L - J).dot(t);
      if ((sa - s) * (sb - s) <= 0 && sa != sb) {
        *p = b.nodes[i].p_L + (s - sa) / (sb - sa) * (b.nodes[i + 1].p_L - b.nodes[i].p_L);
        return true;
      }
    }
    return false;
  };
  // Separated at offset s: the branch centres lie in different lumen components.
  auto separated = [&](double s, std::vector<std::pair<int, int>>* ca,
                       std::vector<std::pair<int, int>>* cb, PlaneSlice** slice_out) {
    Eigen::Vector3d pa, pb;
    BIFURC_CHECK_MSG(centre_at(b0, s, &pa) && centre_at(b1, s, &pb),
                     "carina search: a branch of '" << junction.name << "' ends before the "
                                                    << "branches separate");
    auto* slice = new PlaneSlice(field, J + s * t, e1, e2, resolution_m, &cells);
    const auto cell_b = slice->Cell(pb);
    bool joined = false;
    *ca = slice->Component(slice->Cell(pa), &cell_b, &joined);
    const bool apart = !ca->empty() && !joined;
    if (apart && cb) *cb = slice->Component(cell_b);
    if (slice_out) *slice_out = slice; else delete slice;
    return apart;
  };

  // The last plane both branches cross (their centrelines run distal of J; a branch may end at
  // the scene's edge before the lumens part).
  auto reach = [&](const Vessel& b) {
    double m = -std::numeric_limits<double>::infinity();
    for (const auto& n : b.nodes) m = std::max(m, (n.p_L - J).dot(t));
    return m;
  };
  const double s_end = std::min(reach(b0), reach(b1));

  // Bracket the split, then bisect.
  std::vector<std::pair<int, int>> ca, cb;
  double lo = 0, hi = r;
  while (hi < s_end && !separated(hi, &ca, nullptr, nullptr)) {
    lo = hi;
    hi *= 1.5;
    BIFURC_CHECK_MSG(hi < 20 * r, "branches of '" << junction.name << "' never separate");
  }
  if (hi >= s_end) {
    hi = s_end;
    if (!separated(hi, &ca, nullptr, nullptr)) {
      // Still joined where a branch ends: the carina lies beyond the scene (see the header).
      Eigen::Vector3d pa, pb;
      BIFURC_CHECK(centre_at(b0, hi, &pa) && centre_at(b1, hi, &pb));
      if (offset_m) *offset_m = hi;
      return 0.5 * (pa + pb);
    }
  }
  while (hi - lo > 0.25 * resolution_m) {
    const double mid = 0.5 * (lo + hi);
    (separated(mid, &ca, nullptr, nullptr) ? hi : lo) = mid;
  }
  PlaneSlice* slice = nullptr;
  BIFURC_CHECK(separated(hi, &ca, &cb, &slice));
  // The carina: midway between the closest cells of the two lumens just after the split. The
  // closest pairs are border cells (an interior cell has a neighbour in its own component that
  // is closer to any cell outside it), so only those are compared, in component order: the
  // first closest pair is the same as over all cells.
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d carina = J + hi * t;
  const auto border_a = slice->Border(ca), border_b = slice->Border(cb);
  for (const auto& a : border_a) {
    for (const auto& b : border_b) {
      const double d2 = double(a.first - b.first) * (a.first - b.first) +
                        double(a.second - b.second) * (a.second - b.second);
      if (d2 < best) {
        best = d2;
        carina = 0.5 * (slice->Point(a.first, a.second) + slice->Point(b.first, b.second));
      }
    }
  }
  delete slice;
  if (offset_m) *offset_m = hi;
  return carina;
}

namespace {
// The parent centreline from its junction end toward its start, as arc length -> sample.
// Returns false once the centreline has ended or crossed cranial of the limit plane.
bool SampleAbove(const Vessel& parent, double arc_m, double cranial_limit_y_m, InsertionSample* out) {
  double walked = 0;
  for (int i = static_cast<int>(parent.nodes.size()) - 1; i > 0; --i) {
    const CentrelineNode& a = parent.nodes[i];
    const CentrelineNode& b = parent.nodes[i - 1];
    const double len = (b.p_L - a.p_L).norm();
    if (walked + len >= arc_m) {
      const double f = len > 0 ? (arc_m - walked) / len : 0.0;
      out->p_L = a.p_L + f * (b.p_L - a.p_L);
      if (out->p_L.y() < cranial_limit_y_m) return false;
      out->semi_width_m = a.semi_width_m + f * (b.semi_width_m - a.semi_width_m);
      out->semi_height_m = a.semi_height_m + f * (b.semi_height_m - a.semi_height_m);
      out->radius_m = std::sqrt(out->semi_width_m * out->semi_height_m);
      return true;
    }
    walked += len;
  }
  return false;
}

// Samples [near, far] cranial of a reference that lies `reference_offset_m` distal of the
// junction along the parent (0 for the junction itself), clipped at the artery's end.
InsertionRangeTruth SampleRange(const Vessel& parent, const std::string& reference,
                                double reference_offset_m, const std::array<double, 2>& range_m,
                                double step_m, double cranial_limit_y_m) {
  InsertionRangeTruth r;
  r.reference = reference;
  r.requested_m = range_m;
  r.far_m = range_m[1];
  const int n = static_cast<int>(std::floor((range_m[1] - range_m[0]) / step_m + 1e-9));
  for (int k = 0; k <= n + 1; ++k) {
    // Steps of step_m, and the far end itself when the range is not a multiple of the step.
    const double want = std::min(range_m[0] + k * step_m, range_m[1]);
    if (k == n + 1 && want - r.samples.back().cranial_distance_m < 1e-12) break;
    InsertionSample smp;
    smp.cranial_distance_m = want;
    if (!SampleAbove(parent, want - reference_offset_m, cranial_limit_y_m, &smp)) {
      r.clipped = true;
      break;
    }
    r.samples.push_back(smp);
  }
  if (r.clipped) {
    // The last reachable point: bisect between the last sample and the first one that failed.
    double lo = r.samples.empty() ? -1 : r.samples.back().cranial_distance_m;
    double hi = r.samples.empty() ? range_m[0] : std::min(lo + step_m, range_m[1]);
    InsertionSample end;
    if (lo >= 0) {
      for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (lo + hi);
        InsertionSample t;
        (SampleAbove(parent, mid - reference_offset_m, cranial_limit_y_m, &t) ? lo : hi) = mid;
      }
      end.cranial_distance_m = lo;
      SampleAbove(parent, lo - reference_offset_m, cranial_limit_y_m, &end);
      if (lo - r.samples.back().cranial_distance_m > 1e-6) r.samples.push_back(end);
      r.far_m = lo;
    }
    r.available = r.samples.size() >= 2;
    if (!r.available) r.far_m = std::max(0.0, lo);
  }
  return r;
}
}  // namespace

GroundTruth ComputeGroundTruth(const PhantomScene& scene, const std::array<double, 2>& range_m,
                               double step_m, double cranial_limit_y_m) {
  BIFURC_CHECK(step_m > 0 && range_m[0] < range_m[1]);
  GroundTruth gt;
  for (const VesselTree& tree : scene.trees) {
    for (const Junction& j : tree.junctions) {
      BifurcationTruth b;
      b.name = j.name;
      b.tree = tree.name;
      b.parent = FindVessel(tree, j.parent_id).name;
      b.branches = {FindVessel(tree, j.branch_ids[0]).name, FindVessel(tree, j.branch_ids[1]).name};
      b.junction_L = FindVessel(tree, j.parent_id).nodes.back().p_L;
      b.carina_L = FindCarina(tree, j, 0.05e-3, &b.carina_offset_m);
      gt.bifurcations.push_back(b);
    }
  }
  BIFURC_CHECK_MSG(!scene.trees.empty() && !scene.trees[0].junctions.empty(),
                   "ground truth needs a target junction in the first tree");
  const Vessel& parent = FindVessel(scene.trees[0], scene.trees[0].junctions[0].parent_id);
  gt.insertion_vessel = parent.name;
  gt.insertion = SampleRange(parent, "carina", gt.bifurcations[0].carina_offset_m, range_m, step_m,
                             cranial_limit_y_m);
  gt.insertion_from_junction = SampleRange(parent, "junction", 0, range_m, step_m, cranial_limit_y_m);
  return gt;
}

}  // namespace bifurc
