// The target's trail (diagnosis.h): the first stage at which a missed target is no longer
// represented, with its evidence and the fixes tried; a found target's error by part.
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "pipeline/diagnosis/diagnosis_internal.h"

namespace bifurc::diagnosis_internal {

namespace {

constexpr double kMissingCoverage = 0.5;  // below: the branch is missing from the mask
constexpr double kJoinedShare = 0.05;     // a piece holding this share of a vessel's pixels holds it

// One detection of each branch in one frame.
struct Combo {
  int frame;
  std::array<int, 2> det;
};

// What happened to vessel v in a frame without a detection of it.
BranchInFrame BranchState(const Context& c, int k, int v) {
  const FrameAttribution& f = c.d->frames[k];
  BranchInFrame b;
  b.vessel = v;
  const VesselInFrame* vi = f.Vessel(v);
  if (vi) {
    b.coverage = vi->Coverage();
    b.region_iou = vi->region_iou;
  }
  for (size_t i = 0; i < f.detection_piece.size(); ++i)
    if (f.OfDetection(static_cast<int>(i)).vessel() == v) b.detections.push_back(static_cast<int>(i));
  if (!b.detections.empty()) {
    b.state = "detected";
    return b;
  }
  if (!vi || b.coverage < kMissingCoverage) {
    b.state = "missing";
    return b;
  }
  // The segmentation joined it with a vessel the exact mask keeps apart.
  for (const VesselInFrame& w : f.vessels)
    if (w.vessel != v && w.region >= 0 && w.region == vi->region && w.covered >= 0.25 * w.true_pixels &&
        w.exact_component != vi->exact_component) {
      b.state = "merged";
      b.with = w.vessel;
      return b;
    }
  // Erosion: its own pieces vanished or fell below delta_n, or it sits in another vessel's piece.
  for (PieceFate fate : {PieceFate::kVanished, PieceFate::kBelowNoise})
    for (const PieceAttribution& q : f.pieces)
      if (q.fate == fate && q.of.vessel() == v) {
        b.state = fate == PieceFate::kVanished ? "eroded_away" : "below_delta_n";
        return b;
      }
  double best = 0;
  for (const PieceAttribution& q : f.pieces)
    if (q.of.vessel() != v && q.of.ShareOf(v) * q.of.pixels > best) {
      best = q.of.ShareOf(v) * q.of.pixels;
      b.with = q.of.vessel();
    }
  b.state = best >= kJoinedShare * std::max(1, vi->covered) ? "not_separated" : "eroded_away";
  if (b.state == "eroded_away") b.with = 0;
  return b;
}

// The frames that show the target's branches apart within the tolerance, nearest first.
std::vector<TrailFrame> WindowOf(const Context& c, int a, int b) {
  const Eigen::Vector3d C = c.in.truth->bifurcations[c.target].carina_W;
  std::vector<TrailFrame> out;
  for (size_t k = 0; k < c.d->frames.size(); ++k) {
    const double z = c.PlaneDistanceMm(static_cast<int>(k), C);
    if (std::abs(z) > c.in.scoring.match_tolerance_mm) continue;
    const FrameAttribution& f = c.d->frames[k];
    const VesselInFrame* va = f.Vessel(a);
    const VesselInFrame* vb = f.Vessel(b);
    if (!va || !vb || va->true_pixels == 0 || vb->true_pixels == 0 || va->exact_component < 0 ||
        va->exact_component == vb->exact_component)
      continue;
    TrailFrame t;
    t.frame = static_cast<int>(k);
    t.distance_mm = z;
    t.branches = {BranchState(c, t.frame, a), BranchState(c, t.frame, b)};
    const bool both = t.branches[0].state == "detected" && t.branches[1].state == "detected";
    if (!both) {
      bool seg = false;
      for (const BranchInFrame& x : t.branches) seg = seg || x.state == "missing" || x.state == "merged";
      t.lost_at = seg ? "segmentation" : "erosion";
    }
    out.push_back(t);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const TrailFrame& x, const TrailFrame& y) { return std::abs(x.distance_mm) < std::abs(y.distance_mm); });
  return out;
}

// "PFA missing in 5 (coverage 0.10-0.40), eroded away in 2" for the frames lost at `stage`.
std::string StatesText(const Context& c, const std::vector<TrailFrame>& frames, const std::string& stage) {
  std::map<std::string, std::map<std::string, int>> counts;  // vessel -> state -> frames
  std::map<std::string, std::pair<double, double>> coverage;
  for (const TrailFrame& t : frames) {
    if (t.lost_at != stage) continue;
    for (const BranchInFrame& b : t.branches) {
      if (b.state == "detected") continue;
      const std::string name = c.d->catalogue.Name(b.vessel);
      std::string s = b.state;
      if (b.with) s += (b.state == "merged" ? " with the " : " from the ") + c.d->catalogue.Name(b.with);
      ++counts[name][s];
      auto [it, fresh] = coverage.emplace(name, std::make_pair(b.coverage, b.coverage));
      if (!fresh) it->second = {std::min(it->second.first, b.coverage), std::max(it->second.second, b.coverage)};
    }
  }
  std::string out;
  for (const auto& [name, states] : counts) {
    out += (out.empty() ? "" : "; ") + std::string("the ") + name + " (coverage " + Fixed(coverage[name].first, 2) +
           (coverage[name].first != coverage[name].second ? "-" + Fixed(coverage[name].second, 2) : "") + ")";
    std::string list;
    for (const auto& [s, n] : states) list += (list.empty() ? " " : ", ") + s + " in " + std::to_string(n);
    out += list;
  }
  return out;
}

// Target pairs: qualifying pairs of two different target vessels, at least one a branch, near the carina.
std::vector<size_t> TargetPairs(const Context& c, const BifurcationResult& r, const std::vector<int>& vessels,
                                const std::array<int, 2>& branches) {
  const Eigen::Vector3d C = c.in.truth->bifurcations[c.target].carina_W;
  const double tol = c.in.scoring.match_tolerance_mm * 1e-3;
  std::vector<size_t> out;
  auto in = [&](int v) { return std::find(vessels.begin(), vessels.end(), v) != vessels.end(); };
  for (size_t i = 0; i < r.pairs.size(); ++i) {
    const int va = c.VesselOf(r.pairs[i].a), vb = c.VesselOf(r.pairs[i].b);
    if (va == vb || !in(va) || !in(vb)) continue;
    if (va != branches[0] && va != branches[1] && vb != branches[0] && vb != branches[1]) continue;
    if ((r.pairs[i].midpoint_W - C).norm() > tol) continue;
    out.push_back(i);
  }
  return out;
}

// The earliest pair of bifurcation `g` (as FindBifurcations picks it).
int EarliestPair(const BifurcationResult& r, int g) {
  int best = -1;
  for (size_t i = 0; i < r.pairs.size(); ++i)
    if (r.pairs[i].group == g &&
        (best < 0 || r.pairs[i].a.time_s + r.pairs[i].b.time_s < r.pairs[best].a.time_s + r.pairs[best].b.time_s))
      best = static_cast<int>(i);
  return best;
}

void AddFix(const Context& c, TargetTrail* t, const std::string& key, const std::string& value, const Rerun& r,
            double from = std::numeric_limits<double>::quiet_NaN(), double to = std::numeric_limits<double>::quiet_NaN()) {
  Probe p = c.ProbeOf(key, value, r, from, to);
  p.removes = p.target_found;
  t->fixes.push_back(p);
}

// Erosion lost it: erosion_vanishing keep_last, and delta_s_px a little either way.
void ErosionFixes(const Context& c, TargetTrail* t) {
  auto detect = [&](const PipelineConfig& cfg) {
    if (c.in.trees && c.in.trees->size() == c.in.sweep->frames.size()) return DetectAllFrames(*c.in.trees, cfg);
    return DetectAllFrames(*c.in.sweep, *c.in.masks, cfg);
  };
  if (!c.in.masks) return;
  const PipelineConfig& base = c.in.config;
  if (base.erosion_vanishing == ErosionVanishing::kDrop && base.erosion_rule == ErosionRule::kErode &&
      base.erosion_stop == ErosionStop::kPerSegment) {
    PipelineConfig k = base;
    k.erosion_vanishing = ErosionVanishing::kKeepLast;
    AddFix(c, t, "pipeline.erosion_vanishing", "keep_last", c.FromDetections(k, detect(k)));
  }
  for (double ds : {base.delta_s_px - 2, base.delta_s_px - 1, base.delta_s_px + 2}) {
    if (ds <= base.delta_n_px || ds <= 0) continue;
    PipelineConfig k = base;
    k.delta_s_px = ds;
    AddFix(c, t, "pipeline.delta_s_px", Number(ds), c.FromDetections(k, detect(k)), base.delta_s_px, ds);
  }
}

}  // namespace

TargetTrail TrailOf(const Context& c) {
  TargetTrail t;
  const Score& s = *c.in.score;
  if (c.target < 0) {
    t.stage = "not_covered";
    t.why = "the truth has no target bifurcation";
    return t;
  }
  const Eigen::Vector3d C = c.in.truth->bifurcations[c.target].carina_W;
  const auto& found = c.p.bifurcations.bifurcations;
  for (size_t i = 0; i < found.size(); ++i) {
    const double dist = (found[i].position_W - C).norm() * 1e3;
    if (t.nearest_mm < 0 || dist < t.nearest_mm) t.nearest_mm = dist;
  }
  const TruthOutcome& outcome = s.truth[c.target];
  if (!outcome.covered) {
    t.stage = "not_covered";
    t.why = "the sweep does not cover the target's carina";
    return t;
  }
  if (outcome.detection >= 0) {
    t.stage = "found";
    t.bifurcation = outcome.detection;
    t.error = ErrorPartsOf(c, outcome.detection);
    t.why = "found by detection " + std::to_string(outcome.detection);
    if (outcome.detection < static_cast<int>(c.d->bifurcation_vessels.size())) {
      const auto& v = c.d->bifurcation_vessels[outcome.detection];
      t.why += " (a pair of the " + c.d->catalogue.Name(v[0]) + " and the " + c.d->catalogue.Name(v[1]) + ")";
    }
    return t;
  }
  const double tol = c.in.scoring.match_tolerance_mm;
  const std::vector<int> vessels = c.TruthVessels(c.target);
  const BifurcationVessels bv =
      c.target < static_cast<int>(c.in.truth_vessels.size()) ? c.in.truth_vessels[c.target] : BifurcationVessels{};
  const std::array<int, 2> br = bv.branches;
  const std::string na = c.d->catalogue.Name(br[0]), nb = c.d->catalogue.Name(br[1]);
  // An outside method: only the matching can be judged.
  if (!c.in.method_stages) {
    if (t.nearest_mm >= 0 && t.nearest_mm <= 2 * tol) {
      t.stage = "matching";
      t.why = "the nearest reported bifurcation is " + Fixed(t.nearest_mm) + " mm from the carina (match tolerance " +
              Fixed(tol, 0) + " mm)";
    } else {
      t.stage = "method";
      t.why = "the bifurcations came from an outside method, whose own stages cannot be seen; " +
              (t.nearest_mm < 0 ? std::string("it reported none") :
                                  "its nearest is " + Fixed(t.nearest_mm) + " mm from the carina");
    }
    return t;
  }
  if (br[0] == 0 || br[1] == 0) {
    t.stage = "unknown";
    t.why = "the labels name no vessel for the target's branches";
    return t;
  }
  // Segmentation and erosion, frame by frame.
  t.frames = WindowOf(c, br[0], br[1]);
  if (t.frames.empty()) {
    t.stage = "unknown";
    t.why = "no frame within " + Fixed(tol, 0) + " mm of the carina shows the " + na + " and the " + nb +
            " apart in the exact labels";
    return t;
  }
  std::vector<Combo> combos;
  for (const TrailFrame& f : t.frames)
    for (int da : f.branches[0].detections)
      for (int db : f.branches[1].detections) combos.push_back({f.frame, {da, db}});
  const std::string window = std::to_string(t.frames.size()) + " frames within " + Fixed(tol, 0) +
                             " mm of the carina that show the " + na + " and the " + nb + " apart";
  if (combos.empty()) {
    bool erosion = false;
    for (const TrailFrame& f : t.frames) erosion = erosion || f.lost_at == "erosion";
    t.stage = erosion ? "erosion" : "segmentation";
    int n = 0;
    for (const TrailFrame& f : t.frames) n += f.lost_at == t.stage;
    t.why = "no frame of the " + window + " has a detection of both; lost at " + t.stage + " in " +
            std::to_string(n) + ": " + StatesText(c, t.frames, t.stage);
    if (erosion) ErosionFixes(c, &t);
    return t;
  }
  auto tracks_of = [&](const std::vector<Combo>& list) {
    std::set<int> ids;
    for (const Combo& x : list)
      for (int i : x.det) ids.insert(c.Fate(x.frame, i) ? c.Fate(x.frame, i)->raw_track : -1);
    ids.erase(-1);
    t.tracks.assign(ids.begin(), ids.end());
  };
  tracks_of(combos);
  // Tracking: tracks of at least min_track_points points.
  const int min_points = c.in.config.min_track_points;
  std::vector<Combo> long_enough;
  int longest = 0;
  for (const Combo& x : combos) {
    const PointFate* fa = c.Fate(x.frame, x.det[0]);
    const PointFate* fb = c.Fate(x.frame, x.det[1]);
    if (!fa || !fb) continue;
    longest = std::max(longest, std::min(fa->raw_points, fb->raw_points));
    if (fa->raw_points >= min_points && fb->raw_points >= min_points) long_enough.push_back(x);
  }
  if (long_enough.empty()) {
    t.stage = "tracking";
    std::ostringstream os;
    std::map<int, int> lengths;
    for (const Combo& x : combos)
      for (int i : x.det)
        if (const PointFate* f = c.Fate(x.frame, i)) lengths[f->raw_track] = f->raw_points;
    os << "both branches are detected in " << combos.size() << " frame pair(s) of the " << window
       << ", but one of them always sits on a tracking track shorter than min_track_points " << min_points
       << " (tracks:";
    for (const auto& [id, n] : lengths) os << " " << id << " (" << c.d->catalogue.Name(c.d->tracking_tracks[id].of.vessel()) << ", " << n << " points)";
    os << ")";
    t.why = os.str();
    if (longest >= 2 && longest < min_points) {
      PipelineConfig k = c.in.config;
      k.min_track_points = longest;
      AddFix(c, &t, "pipeline.min_track_points", std::to_string(longest), c.FromDetections(k, c.p.detections),
             min_points, longest);
    }
    return t;
  }
  tracks_of(long_enough);
  // Denoising: both kept after DBSCAN.
  std::vector<Combo> kept;
  for (const Combo& x : long_enough)
    if (c.Fate(x.frame, x.det[0])->kept && c.Fate(x.frame, x.det[1])->kept) kept.push_back(x);
  if (kept.empty()) {
    t.stage = "denoising";
    t.why = "the branches' tracks are long enough in the " + window +
            ", but DBSCAN (dbscan_eps_mm " + Number(c.in.config.dbscan_eps_mm) +
            ") removed one of their points in every frame, or left its track too short";
    PipelineConfig k = c.in.config;
    k.dbscan_eps_mm = 2 * c.in.config.dbscan_eps_mm;
    AddFix(c, &t, "pipeline.dbscan_eps_mm", Number(k.dbscan_eps_mm), c.FromDetections(k, c.p.detections),
           c.in.config.dbscan_eps_mm, k.dbscan_eps_mm);
    return t;
  }
  // Typing: neither track typed vein.
  std::vector<Combo> arterial;
  for (const Combo& x : kept)
    if (!c.Fate(x.frame, x.det[0])->vein && !c.Fate(x.frame, x.det[1])->vein) arterial.push_back(x);
  if (arterial.empty()) {
    t.stage = "typing";
    std::set<int> veins;
    for (const Combo& x : kept)
      for (int i : x.det)
        if (c.Fate(x.frame, i)->vein) veins.insert(c.Fate(x.frame, i)->track);
    std::string list;
    for (int id : veins) list += (list.empty() ? "" : ", ") + std::to_string(id);
    t.why = "vessel typing typed the track of a branch vein (tracks " + list + "), which left it out of merging";
    PipelineConfig k = c.in.config;
    k.vessel_typing = VesselTypingMode::kNone;
    AddFix(c, &t, "pipeline.vessel_typing", "none", c.FromDetections(k, c.p.detections));
    return t;
  }
  // Merging: both in one merged track.
  std::vector<Combo> together;
  for (const Combo& x : arterial) {
    const int ma = c.Fate(x.frame, x.det[0])->merged, mb = c.Fate(x.frame, x.det[1])->merged;
    if (ma >= 0 && ma == mb) together.push_back(x);
  }
  if (together.empty()) {
    t.stage = "merging";
    const Combo& x = arterial.front();
    const int ta = c.Fate(x.frame, x.det[0])->track, tb = c.Fate(x.frame, x.det[1])->track;
    t.merged = {c.Fate(x.frame, x.det[0])->merged, c.Fate(x.frame, x.det[1])->merged};
    std::ostringstream os;
    os << "the " << na << " and the " << nb << " have tracks (" << ta << ", " << tb
       << ") but no merged track holds both";
    const PipelineConfig& cfg = c.in.config;
    for (const MergeTest& m : c.p.merging.tests) {
      if (!((m.track_a == ta && m.track_b == tb) || (m.track_a == tb && m.track_b == ta))) continue;
      std::vector<std::string> failed;
      if (!m.height_ok) failed.push_back("height difference " + Fixed(m.height_diff_mm) + " mm >= delta_h_mm " + Number(cfg.delta_h_mm));
      if (!m.angle_ok) failed.push_back("angle " + Fixed(m.angle_deg) + " deg < delta_theta_deg " + Number(cfg.delta_theta_deg));
      if (!m.in_bbox) failed.push_back(m.approach.parallel ? std::string("lines parallel") : "closest approach outside the tracks' bounding box");
      if (!m.distance_ok && !m.approach.parallel)
        failed.push_back("closest distance " + Fixed(m.closest_value, 2) + " >= delta_sd_mm " + Number(cfg.delta_sd_mm));
      std::string list;
      for (const std::string& f : failed) list += (list.empty() ? "" : "; ") + f;
      os << "; their merge test failed: " << (list.empty() ? "none (joined elsewhere)" : list);
      if (!m.angle_ok) {
        PipelineConfig k = cfg;
        k.delta_theta_deg = std::floor(m.angle_deg * 100) / 100;
        AddFix(c, &t, "pipeline.delta_theta_deg", Number(k.delta_theta_deg), c.FromMerging(k), cfg.delta_theta_deg, k.delta_theta_deg);
      }
      if (!m.distance_ok && !m.approach.parallel) {
        PipelineConfig k = cfg;
        k.delta_sd_mm = std::ceil(m.closest_value * 100 + 1) / 100;
        AddFix(c, &t, "pipeline.delta_sd_mm", Number(k.delta_sd_mm), c.FromMerging(k), cfg.delta_sd_mm, k.delta_sd_mm);
      }
      if (!m.in_bbox && !m.approach.parallel) {
        PipelineConfig k = cfg;
        k.bbox_margin_mm = 2 * cfg.bbox_margin_mm + 10;
        AddFix(c, &t, "pipeline.bbox_margin_mm", Number(k.bbox_margin_mm), c.FromMerging(k), cfg.bbox_margin_mm, k.bbox_margin_mm);
      }
    }
    t.why = os.str();
    return t;
  }
  // Pairing: a qualifying pair of two target vessels near the carina.
  std::set<int> merged_ids;
  for (const Combo& x : together) merged_ids.insert(c.Fate(x.frame, x.det[0])->merged);
  t.merged.assign(merged_ids.begin(), merged_ids.end());
  const std::vector<size_t> pairs = TargetPairs(c, c.p.bifurcations, vessels, br);
  if (pairs.empty()) {
    t.stage = "pairing";
    double closest = std::numeric_limits<double>::infinity();
    for (const Combo& x : together) {
      const auto& la = c.p.lifted[x.frame][x.det[0]];
      const auto& lb = c.p.lifted[x.frame][x.det[1]];
      closest = std::min(closest, (la.p_W - lb.p_W).norm() * 1e3);
    }
    t.why = "the " + na + " and the " + nb + " share merged track " + std::to_string(*merged_ids.begin()) +
            ", but no pair of their points near the carina meets delta_bd_mm " + Number(c.in.config.delta_bd_mm) +
            " (closest same-frame pair " + Fixed(closest, 2) + " mm)";
    if (std::isfinite(closest)) {
      PipelineConfig k = c.in.config;
      k.delta_bd_mm = std::ceil(closest * 100 + 1) / 100;
      AddFix(c, &t, "pipeline.delta_bd_mm", Number(k.delta_bd_mm), c.FromBifurcations(k), c.in.config.delta_bd_mm,
             k.delta_bd_mm);
    }
    return t;
  }
  // The pair rule and the grouping: a bifurcation made of the target's pairs.
  int group = -1;
  for (size_t i : pairs)
    if (c.p.bifurcations.pairs[i].group >= 0) {
      const int g = c.p.bifurcations.pairs[i].group;
      if (group < 0 || (found[g].position_W - C).norm() < (found[group].position_W - C).norm()) group = g;
    }
  if (group < 0) {
    // Would the paper's rule group them?
    PipelineConfig any = c.in.config;
    any.bifurcation_pairs = BifurcationPairs::kAny;
    const Rerun r = c.FromBifurcations(any);
    bool grouped = false;
    for (size_t i : TargetPairs(c, r.pairs, vessels, br)) grouped = grouped || r.pairs.pairs[i].group >= 0;
    if (c.in.config.bifurcation_pairs == BifurcationPairs::kBranchStart && grouped) {
      t.stage = "pairing";
      t.why = "pairs of the " + na + " and the " + nb + " near the carina qualify, but the pair rule branch_start "
              "rejects their group: its earliest pair holds no track's first measured point outside the first "
              "frame, or the branch start went to a nearer partner";
      AddFix(c, &t, "pipeline.bifurcation_pairs", "any", r);
    } else {
      t.stage = "grouping";
      t.why = "pairs of the " + na + " and the " + nb + " near the carina qualify, but belong to no bifurcation "
              "(the tail of a run of pairs whose earliest pairs lie elsewhere, beyond bifurcation_group_mm " +
              Number(c.in.config.bifurcation_group_mm) + ")";
      PipelineConfig k = c.in.config;
      k.bifurcation_group_mm = 2 * c.in.config.bifurcation_group_mm;
      AddFix(c, &t, "pipeline.bifurcation_group_mm", Number(k.bifurcation_group_mm), c.FromBifurcations(k),
             c.in.config.bifurcation_group_mm, k.bifurcation_group_mm);
    }
    return t;
  }
  t.bifurcation = group;
  const double dist = (found[group].position_W - C).norm() * 1e3;
  const int e = EarliestPair(c.p.bifurcations, group);
  const bool starts_here = std::find(pairs.begin(), pairs.end(), static_cast<size_t>(e)) != pairs.end();
  if (!starts_here && dist > tol) {
    t.stage = "grouping";
    const BifurcationPair& q = c.p.bifurcations.pairs[e];
    t.why = "pairs of the " + na + " and the " + nb + " near the carina belong to bifurcation " +
            std::to_string(group) + ", whose earliest pair (the " + c.d->catalogue.Name(c.VesselOf(q.a)) +
            " and the " + c.d->catalogue.Name(c.VesselOf(q.b)) + ", frame " +
            std::to_string(c.d->frame_numbers[q.a.frame_index]) + ") puts it " + Fixed(dist) + " mm from the carina";
    return t;
  }
  t.stage = "matching";
  if (dist > tol) {
    t.why = "bifurcation " + std::to_string(group) + " of the " + na + " and the " + nb + " lies " + Fixed(dist) +
            " mm from the carina, beyond the match tolerance " + Fixed(tol, 0) + " mm";
  } else {
    const int other = s.detections[group].truth;
    t.why = "bifurcation " + std::to_string(group) + " of the " + na + " and the " + nb + " lies " + Fixed(dist) +
            " mm from the carina, but the one-to-one matching gave it to " +
            (other >= 0 ? c.in.truth->bifurcations[other].name : std::string("no truth"));
  }
  return t;
}

std::optional<ErrorParts> ErrorPartsOf(const Context& c, int detection) {
  if (c.d->frames.empty() || !c.in.method_stages || c.target < 0) return std::nullopt;
  const BifurcationResult& r = c.p.bifurcations;
  std::vector<int> used;
  if (c.in.config.bifurcation_point == BifurcationPoint::kEarliestPair) {
    const int e = EarliestPair(r, detection);
    if (e >= 0) used.push_back(e);
  } else {
    for (size_t i = 0; i < r.pairs.size(); ++i)
      if (r.pairs[i].group == detection) used.push_back(static_cast<int>(i));
  }
  if (used.empty()) return std::nullopt;
  const TrueBifurcation& truth = c.in.truth->bifurcations[c.target];
  // Parts of one point: where its vessel truly is, and what moved it from there.
  struct PointParts {
    Eigen::Vector3d centre, seg, ero, fit, pose;
  };
  auto parts_of = [&](const TrackPoint& q) {
    PointParts x{q.p_W, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                 Eigen::Vector3d::Zero()};
    const int k = q.frame_index;
    const int v = c.VesselOf(q);
    const cv::Mat& labels = (*c.in.labels)[k];
    // Centroid of the pixels where `take` holds.
    auto centroid = [&](const std::function<bool(int, int)>& take, const cv::Rect& box, Eigen::Vector2d* out) {
      double su = 0, sv = 0;
      int n = 0;
      const cv::Rect b = box & cv::Rect(0, 0, labels.cols, labels.rows);
      for (int y = b.y; y < b.y + b.height; ++y)
        for (int u = b.x; u < b.x + b.width; ++u)
          if (take(u, y)) su += u, sv += y, ++n;
      if (n == 0) return false;
      *out = {su / n, sv / n};
      return true;
    };
    const cv::Rect all = c.d->frames[k].box;  // every vessel pixel lies inside it
    Eigen::Vector2d c_true;
    const bool has_true = v != 0 && centroid([&](int u, int y) { return labels.at<uint16_t>(y, u) == v; }, all, &c_true);
    if (q.interpolated || q.detection_index < 0) {
      if (has_true) {
        x.centre = c.Lift(k, c_true.x(), c_true.y());
        x.fit = q.p_W - x.centre;
      }
      return x;
    }
    const FrameAttribution& f = c.d->frames[k];
    const PieceAttribution& piece = f.pieces[f.detection_piece[q.detection_index]];
    const Eigen::Vector2d c_ero(piece.mec.u_px, piece.mec.v_px);
    // The segmented lumen of the vessel: its region's mask pixels that are not another vessel's.
    Eigen::Vector2d c_seg = c_ero;
    if (c.in.masks && piece.region >= 0) {
      // The same components AttributeFrame numbered the regions by.
      cv::Mat comps;
      MaskRegions((*c.in.masks)[k], f.box, &comps, nullptr);
      const int want = piece.region + 1;
      centroid([&](int u, int y) {
        if (comps.at<int>(y - f.box.y, u - f.box.x) != want) return false;
        const int l = labels.at<uint16_t>(y, u);
        return l == v || l == 0;
      }, f.regions[piece.region].box, &c_seg);
    }
    const Eigen::Vector3d p_ero = c.Lift(k, c_ero.x(), c_ero.y());
    const Eigen::Vector3d p_seg = c.Lift(k, c_seg.x(), c_seg.y());
    x.centre = has_true ? c.Lift(k, c_true.x(), c_true.y()) : p_seg;
    x.seg = p_seg - x.centre;
    x.ero = p_ero - p_seg;
    x.pose = q.p_W - p_ero;
    return x;
  };
  Eigen::Vector3d centre = Eigen::Vector3d::Zero(), seg = centre, ero = centre, fit = centre, pose = centre;
  for (int i : used)
    for (const TrackPoint* q : {&r.pairs[i].a, &r.pairs[i].b}) {
      const PointParts x = parts_of(*q);
      centre += x.centre;
      seg += x.seg;
      ero += x.ero;
      fit += x.fit;
      pose += x.pose;
    }
  const double n = 2.0 * used.size();
  centre /= n, seg /= n, ero /= n, fit /= n, pose /= n;
  const Eigen::Vector3d position = c.p.bifurcations.bifurcations[detection].position_W;
  const Eigen::Vector3d E = position - truth.ErrorReference();
  const double norm = E.norm();
  ErrorParts parts;
  if (norm <= 0) return parts;
  auto along = [&](const Eigen::Vector3d& v) { return v.dot(E) / norm * 1e3; };
  parts.pair_time_mm = along(centre - truth.carina_W);
  parts.segmentation_mm = along(seg);
  parts.erosion_mm = along(ero);
  parts.track_fit_mm = along(fit);
  parts.pose_mm = along(pose);
  parts.label_mm = along(truth.carina_W - truth.ErrorReference());
  return parts;
}

}  // namespace bifurc::diagnosis_internal
