// One false positive's cause (diagnosis.h): the vessels its pair joined, what let the pair
// through, and the smallest change of each responsible threshold that removes it.
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "pipeline/diagnosis/diagnosis_internal.h"

namespace bifurc::diagnosis_internal {

namespace {

constexpr double kSamePlaceMm = 3;  // a rerun's false positive this close is the same one

// The earliest pair of bifurcation `g`.
const BifurcationPair* EarliestOf(const BifurcationResult& r, int g) {
  const BifurcationPair* best = nullptr;
  for (const BifurcationPair& q : r.pairs)
    if (q.group == g && (!best || q.a.time_s + q.b.time_s < best->a.time_s + best->b.time_s)) best = &q;
  return best;
}

// Whether a rerun still has this false positive: a false positive of the same source pair
// (`by_tracks`: the tracks did not change), or one within kSamePlaceMm of it.
bool StillThere(const Rerun& r, const Bifurcation& fp, bool by_tracks) {
  for (size_t i = 0; i < r.bifurcations.size(); ++i) {
    if (r.score.detections[i].truth >= 0) continue;
    const Bifurcation& b = r.bifurcations[i];
    if (by_tracks) {
      const bool same = (b.source_track_a == fp.source_track_a && b.source_track_b == fp.source_track_b) ||
                        (b.source_track_a == fp.source_track_b && b.source_track_b == fp.source_track_a);
      if (same) return true;
    } else if ((b.position_W - fp.position_W).norm() * 1e3 <= kSamePlaceMm) {
      return true;
    }
  }
  return false;
}

// The cause from the two points' vessels.
void Classify(const Context& c, FalsePositiveDiagnosis* f) {
  const VesselCatalogue& cat = c.d->catalogue;
  const int va = f->vessels[0], vb = f->vessels[1];
  if (va == 0 || vb == 0) {
    f->cause = f->structure.empty() ? "spurious" : "lookalike";
    return;
  }
  if (va == vb) {
    f->cause = "split";
    return;
  }
  for (size_t t = 0; t < c.in.truth->bifurcations.size(); ++t) {
    const std::vector<int> v = c.TruthVessels(static_cast<int>(t));
    if (std::count(v.begin(), v.end(), va) && std::count(v.begin(), v.end(), vb)) {
      f->cause = "duplicate";
      f->truth = static_cast<int>(t);
      return;
    }
  }
  const VesselType ka = cat.Kind(va), kb = cat.Kind(vb);
  if (ka != VesselType::kUnknown && kb != VesselType::kUnknown && ka != kb) f->cause = "artery_vein";
  else if (ka != VesselType::kUnknown && ka == kb) f->cause = "parallel";
  else f->cause = "unknown";
}

// The vessels near a point an outside method reported: the two with the most label pixels
// within 3 mm of it in the nearest frame.
void VesselsNear(const Context& c, const Eigen::Vector3d& p_W, FalsePositiveDiagnosis* f) {
  const int k = c.NearestFrame(p_W);
  const Eigen::Vector3d p_I = c.X_WI[k].inverse() * p_W;
  const double u0 = p_I.x() / c.sx_m, v0 = p_I.y() / c.sy_m;
  const double r_u = 3e-3 / c.sx_m, r_v = 3e-3 / c.sy_m;
  const cv::Mat& labels = (*c.in.labels)[k];
  std::map<int, int> counts;
  for (int y = std::max(0, int(v0 - r_v)); y <= std::min(labels.rows - 1, int(v0 + r_v)); ++y)
    for (int u = std::max(0, int(u0 - r_u)); u <= std::min(labels.cols - 1, int(u0 + r_u)); ++u) {
      const double du = (u - u0) / r_u, dv = (y - v0) / r_v;
      if (du * du + dv * dv <= 1)
        if (const int l = labels.at<uint16_t>(y, u)) ++counts[l];
    }
  std::vector<std::pair<int, int>> v(counts.begin(), counts.end());
  std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  f->frames = {k, k};
  f->vessels = {v.size() > 0 ? v[0].first : 0, v.size() > 1 ? v[1].first : v.size() > 0 ? v[0].first : 0};
  if (v.size() == 1) f->vessels[1] = 0;  // one vessel and no second: a point beside one vessel
  if (c.in.structure_at && (f->vessels[0] == 0 || f->vessels[1] == 0))
    f->structure = c.in.structure_at(k, u0, v0);
}

// The changes of the thresholds that let it through, each tried.
void TryChanges(const Context& c, const Bifurcation& fp, const BifurcationPair& e, FalsePositiveDiagnosis* f) {
  const PipelineConfig& base = c.in.config;
  auto add = [&](const std::string& key, double from, double to, const Rerun& r, bool by_tracks) {
    Probe p = c.ProbeOf(key, Number(to), r, from, to);
    p.removes = !StillThere(r, fp, by_tracks);
    f->changes.push_back(p);
    return p.removes;
  };
  const int sa = fp.source_track_a, sb = fp.source_track_b;
  auto same_sources = [&](const BifurcationPair& q) {
    return q.merged_track == fp.merged_track &&
           ((q.a.source_track == sa && q.b.source_track == sb) || (q.a.source_track == sb && q.b.source_track == sa));
  };
  // delta_bd_mm: just below each of the source pair's pair distances, largest first.
  std::set<double, std::greater<double>> distances;
  for (const BifurcationPair& q : c.p.bifurcations.pairs)
    if (same_sources(q)) distances.insert(std::floor(q.distance_mm * 100) / 100);
  int tries = 0;
  for (double dbd : distances) {
    if (dbd <= 0 || dbd >= base.delta_bd_mm || ++tries > 60) continue;
    PipelineConfig k = base;
    k.delta_bd_mm = dbd;
    if (add("pipeline.delta_bd_mm", base.delta_bd_mm, dbd, c.FromBifurcations(k), true)) break;
  }
  // delta_t_s: below each time difference of its pairs that spans frames.
  std::set<double, std::greater<double>> dts;
  for (const BifurcationPair& q : c.p.bifurcations.pairs)
    if (same_sources(q) && q.b.time_s - q.a.time_s > 1e-9) dts.insert(q.b.time_s - q.a.time_s);
  for (double dt : dts) {
    PipelineConfig k = base;
    k.delta_t_s = dt;
    if (add("pipeline.delta_t_s", base.delta_t_s, dt, c.FromBifurcations(k), true)) break;
  }
  // The merge thresholds of the edges that joined its merged track.
  std::set<int> members;
  for (const MergedTrack& m : c.p.merging.merged)
    if (m.id == fp.merged_track) members.insert(m.source_tracks.begin(), m.source_tracks.end());
  std::set<double, std::greater<double>> sds;
  std::set<double> angles;
  for (const MergeTest& m : c.p.merging.tests)
    if (m.merged && members.count(m.track_a) && members.count(m.track_b)) {
      sds.insert(std::floor(m.closest_value * 100) / 100);
      angles.insert(std::ceil(m.angle_deg * 100 + 1e-9) / 100);
    }
  for (double sd : sds) {
    if (sd <= 0 || sd >= base.delta_sd_mm) continue;
    PipelineConfig k = base;
    k.delta_sd_mm = sd;
    if (add("pipeline.delta_sd_mm", base.delta_sd_mm, sd, c.FromMerging(k), true)) break;
  }
  for (double a : angles) {
    if (a <= base.delta_theta_deg || a > 90) continue;
    PipelineConfig k = base;
    k.delta_theta_deg = a;
    if (add("pipeline.delta_theta_deg", base.delta_theta_deg, a, c.FromMerging(k), true)) break;
  }
  // min_track_points: one more than the shorter source track's points.
  int shortest = std::numeric_limits<int>::max();
  for (const Track& t : c.p.raw_tracks)
    if (t.id == sa || t.id == sb) shortest = std::min(shortest, static_cast<int>(t.points.size()));
  if (shortest < std::numeric_limits<int>::max() && shortest + 1 <= 1000) {
    PipelineConfig k = base;
    k.min_track_points = shortest + 1;
    add("pipeline.min_track_points", base.min_track_points, shortest + 1, c.FromDetections(k, c.p.detections), false);
  }
  // delta_n_px: above the smaller radius of its pair's detections (a small piece).
  double radius = std::numeric_limits<double>::infinity();
  for (const TrackPoint* q : {&e.a, &e.b})
    if (!q->interpolated && q->detection_index >= 0)
      radius = std::min(radius, c.p.detections[q->frame_index].detections[q->detection_index].radius_px);
  if (std::isfinite(radius) && radius < base.delta_s_px) {
    PipelineConfig k = base;
    k.delta_n_px = std::ceil(radius * 100 + 1e-9) / 100;
    if (k.delta_n_px <= radius) k.delta_n_px += 0.01;
    std::vector<FrameDetections> dets = c.p.detections;
    for (FrameDetections& fd : dets) {
      std::vector<Detection> keep;
      for (const Detection& x : fd.detections)
        if (x.radius_px >= k.delta_n_px) keep.push_back(x);
        else ++fd.dropped_as_noise;
      fd.detections = std::move(keep);
    }
    add("pipeline.delta_n_px", base.delta_n_px, k.delta_n_px, c.FromDetections(k, dets), false);
  }
  for (size_t i = 0; i < f->changes.size(); ++i)
    if (f->changes[i].removes &&
        (f->smallest < 0 || f->changes[i].relative_change < f->changes[f->smallest].relative_change))
      f->smallest = static_cast<int>(i);
}

}  // namespace

FalsePositiveDiagnosis FalsePositiveOf(const Context& c, int detection) {
  FalsePositiveDiagnosis f;
  f.detection = detection;
  const Bifurcation& fp = c.p.bifurcations.bifurcations[detection];
  f.merged_track = fp.merged_track;
  const VesselCatalogue& cat = c.d->catalogue;
  if (!c.in.method_stages) {
    VesselsNear(c, fp.position_W, &f);
    Classify(c, &f);
    f.why = "an outside method's bifurcation near the " + cat.Name(f.vessels[0]) +
            (f.vessels[1] ? " and the " + cat.Name(f.vessels[1]) : std::string(" alone"));
    return f;
  }
  const BifurcationPair* e = EarliestOf(c.p.bifurcations, detection);
  if (!e) {
    f.cause = "unknown";
    f.why = "its pairs are not in the run's pairs";
    return f;
  }
  f.distance_mm = e->distance_mm;
  f.dt_s = e->b.time_s - e->a.time_s;
  f.frames = {e->a.frame_index, e->b.frame_index};
  f.tracks = {e->a.source_track, e->b.source_track};
  const TrackPoint* pts[2] = {&e->a, &e->b};
  for (int j = 0; j < 2; ++j) {
    f.vessels[j] = c.VesselOf(*pts[j]);
    const TrackPoint& q = *pts[j];
    if (!q.interpolated && q.detection_index >= 0)
      f.shares[j] = c.d->frames[q.frame_index].OfDetection(q.detection_index).share();
    for (const TrackAttribution& t : c.d->tracking_tracks)
      if (t.track == q.source_track) f.track_vessels[j] = t;
    if (f.vessels[j] == 0 && f.structure.empty() && c.in.structure_at && !q.interpolated && q.detection_index >= 0) {
      const Detection& det = c.p.detections[q.frame_index].detections[q.detection_index];
      f.structure = c.in.structure_at(q.frame_index, det.u_px, det.v_px);
    }
  }
  Classify(c, &f);
  if (f.truth >= 0) f.truth_distance_mm = (fp.position_W - c.in.truth->bifurcations[f.truth].carina_W).norm() * 1e3;
  // What let it through.
  std::ostringstream os;
  const std::string a = cat.Name(f.vessels[0]), b = cat.Name(f.vessels[1]);
  if (f.cause == "split")
    os << "two pieces of the " << a << " (tracks " << f.tracks[0] << " and " << f.tracks[1] << ")";
  else if ((f.cause == "spurious" || f.cause == "lookalike") && !f.vessels[0] && !f.vessels[1])
    os << "two regions of no vessel" << (f.structure.empty() ? std::string() : " (one a " + f.structure + ")")
       << " paired (tracks " << f.tracks[0] << " and " << f.tracks[1] << ")";
  else if (f.cause == "spurious" || f.cause == "lookalike")
    os << "the " << (f.vessels[0] ? a : b) << " paired with "
       << (f.structure.empty() ? std::string("a region of no vessel") : "a " + f.structure) << " (tracks "
       << f.tracks[0] << " and " << f.tracks[1] << ")";
  else if (f.cause == "duplicate")
    os << "the " << a << " and the " << b << " of " << c.in.truth->bifurcations[f.truth].name << " paired again "
       << Fixed(f.truth_distance_mm) << " mm from its carina (tracks " << f.tracks[0] << " and " << f.tracks[1] << ")";
  else
    os << "the " << a << " (track " << f.tracks[0] << ") and the " << b << " (track " << f.tracks[1] << ")";
  os << ": their pair was " << Fixed(f.distance_mm, 2) << " mm apart (delta_bd_mm " << Number(c.in.config.delta_bd_mm)
     << ")";
  if (f.dt_s > 0) os << ", " << Fixed(f.dt_s, 3) << " s apart (delta_t_s " << Number(c.in.config.delta_t_s) << ")";
  TryChanges(c, fp, *e, &f);
  if (f.smallest >= 0) {
    const Probe& p = f.changes[f.smallest];
    os << "; removed by " << p.key << " " << p.value;
    if (!p.target_found && c.in.score->target_found) os << " (which loses the target)";
  }
  f.why = os.str();
  return f;
}

}  // namespace bifurc::diagnosis_internal
