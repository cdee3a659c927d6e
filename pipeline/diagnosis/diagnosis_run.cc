// Diagnose (diagnosis.h): the frames attributed, the target's trail and every false positive, from
// the pieces of diagnosis_internal.h; the vessel catalogue.
#include "pipeline/diagnosis/diagnosis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "pipeline/core/check.h"
#include "pipeline/diagnosis/diagnosis_internal.h"

namespace bifurc {

using json = nlohmann::json;

// --- The catalogue ---------------------------------------------------------------------------

const VesselInfo* VesselCatalogue::Find(int id) const {
  for (const VesselInfo& v : vessels)
    if (v.id == id) return &v;
  return nullptr;
}

std::string VesselCatalogue::Name(int id) const {
  if (id == 0) return "none";
  const VesselInfo* v = Find(id);
  return v ? v->name : "label " + std::to_string(id);
}

VesselType VesselCatalogue::Kind(int id) const {
  const VesselInfo* v = Find(id);
  return v ? v->kind : VesselType::kUnknown;
}

int VesselCatalogue::IdOf(const std::string& name) const {
  for (const VesselInfo& v : vessels)
    if (v.name == name) return v.id;
  return 0;
}

VesselCatalogue VesselCatalogueFromLabels(const json& labels) {
  VesselCatalogue c;
  if (!labels.is_array()) return c;
  for (const json& l : labels) {
    if (!l.is_object() || l.value("kind", "") != "vessel" || !l.contains("id")) continue;
    VesselInfo v;
    v.id = l["id"].get<int>();
    v.name = l.value("name", "");
    v.tree = l.value("tree", "");
    const std::string kind = l.value("vessel_kind", "");
    v.kind = kind == "artery" ? VesselType::kArtery : kind == "vein" ? VesselType::kVein : VesselType::kUnknown;
    c.vessels.push_back(v);
  }
  return c;
}

namespace diagnosis_internal {

std::string Number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}


// --- The shared context ----------------------------------------------------------------------

Context::Context(const DiagnosisInput& input, Diagnosis* diagnosis)
    : in(input), d(diagnosis), p(*input.pipeline) {
  const RecordedSweep& sweep = *in.sweep;
  sx_m = sweep.header.pixel_spacing_mm[0] * 1e-3;
  sy_m = sweep.header.pixel_spacing_mm[1] * 1e-3;
  X_WI = in.X_WI;
  if (X_WI.size() != sweep.frames.size()) {
    X_WI.clear();
    const Eigen::Isometry3d X_PI = sweep.header.X_PI.ToPose();
    for (const SweepFrame& f : sweep.frames) X_WI.push_back(f.X_WP * X_PI);
  }
  for (size_t t = 0; t < in.truth->bifurcations.size(); ++t)
    if (in.truth->bifurcations[t].name == in.truth->target) target = static_cast<int>(t);
  // Where every detection went.
  for (const Track& t : p.raw_tracks)
    for (const TrackPoint& q : t.points) {
      PointFate& f = fates_[{q.frame_index, q.detection_index}];
      f.raw_track = t.id;
      f.raw_points = static_cast<int>(t.points.size());
    }
  for (const auto* list : {&p.tracks, &p.vein_tracks})
    for (const Track& t : *list)
      for (const TrackPoint& q : t.points) {
        if (q.interpolated) continue;
        PointFate& f = fates_[{q.frame_index, q.detection_index}];
        f.kept = true;
        f.track = t.id;
        f.vein = list == &p.vein_tracks;
      }
  for (const MergedTrack& m : p.merging.merged)
    for (const TrackPoint& q : m.points)
      if (!q.interpolated) fates_[{q.frame_index, q.detection_index}].merged = m.id;
  if (!d->frames.empty())
    for (const Track& t : p.raw_tracks)
      for (const TrackPoint& q : t.points)
        source_points_[t.id].emplace_back(q.frame_index, VesselOf(q));
}

const PointFate* Context::Fate(int k, int i) const {
  const auto it = fates_.find({k, i});
  return it == fates_.end() ? nullptr : &it->second;
}

int Context::VesselOf(const TrackPoint& q) const {
  if (d->frames.empty()) return 0;
  if (!q.interpolated && q.detection_index >= 0) {
    const FrameAttribution& f = d->frames[q.frame_index];
    if (q.detection_index < static_cast<int>(f.detection_piece.size())) return f.OfDetection(q.detection_index).vessel();
    return 0;
  }
  const auto it = source_points_.find(q.source_track);
  if (it == source_points_.end() || it->second.empty()) return 0;
  int best = 0, best_gap = std::numeric_limits<int>::max();
  for (const auto& [frame, vessel] : it->second)
    if (std::abs(frame - q.frame_index) < best_gap) best_gap = std::abs(frame - q.frame_index), best = vessel;
  return best;
}

Eigen::Vector3d Context::Lift(int k, double u, double v) const {
  return X_WI[k] * Eigen::Vector3d(u * sx_m, v * sy_m, 0);
}

double Context::PlaneDistanceMm(int k, const Eigen::Vector3d& p_W) const {
  return (X_WI[k].inverse() * p_W).z() * 1e3;
}

int Context::NearestFrame(const Eigen::Vector3d& p_W) const {
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < X_WI.size(); ++k) {
    const double dz = std::abs(PlaneDistanceMm(static_cast<int>(k), p_W));
    if (dz < best_d) best_d = dz, best = static_cast<int>(k);
  }
  return best;
}

Score Context::ScoreOf(const std::vector<Bifurcation>& found) const {
  return ScoreDetections(found, *in.truth, in.extent, in.scoring);
}

Rerun Context::FromDetections(const PipelineConfig& config, const std::vector<FrameDetections>& detections) const {
  const TypingEvidence evidence = in.evidence_for ? in.evidence_for(detections) : TypingEvidence{};
  const PipelineResult r = RunPipelineOnDetections(*in.sweep, detections, config, evidence);
  return {r.bifurcations.bifurcations, r.bifurcations, ScoreOf(r.bifurcations.bifurcations)};
}

Rerun Context::FromMerging(const PipelineConfig& config) const {
  const MergeResult m = MergeTracks(p.tracks, config);
  const BifurcationResult b = FindBifurcations(m.merged, config);
  return {b.bifurcations, b, ScoreOf(b.bifurcations)};
}

Rerun Context::FromBifurcations(const PipelineConfig& config) const {
  const BifurcationResult b = FindBifurcations(p.merging.merged, config);
  return {b.bifurcations, b, ScoreOf(b.bifurcations)};
}

Probe Context::ProbeOf(const std::string& key, const std::string& value, const Rerun& r, double from, double to) const {
  Probe x;
  x.key = key;
  x.value = value;
  x.target_found = r.score.target_found;
  x.target_error_mm = r.score.target_error_mm;
  x.false_positives = r.score.false_positives;
  x.relative_change = std::isfinite(from) && std::isfinite(to) && from != 0 ? std::abs(to - from) / std::abs(from) : 0;
  return x;
}

std::vector<int> Context::TruthVessels(int t) const {
  std::vector<int> v;
  if (t < 0 || t >= static_cast<int>(in.truth_vessels.size())) return v;
  const BifurcationVessels& b = in.truth_vessels[t];
  for (int id : {b.parent, b.branches[0], b.branches[1]})
    if (id != 0) v.push_back(id);
  return v;
}

namespace {

// The majority of the points' vessels.
TrackAttribution VesselsOf(const Context& c, int id, const std::vector<TrackPoint>& points) {
  TrackAttribution t;
  t.track = id;
  std::map<int, int> counts;
  t.first_frame = std::numeric_limits<int>::max();
  t.last_frame = -1;
  for (const TrackPoint& q : points) {
    if (q.interpolated) continue;
    ++counts[c.VesselOf(q)];
    t.first_frame = std::min(t.first_frame, q.frame_index);
    t.last_frame = std::max(t.last_frame, q.frame_index);
  }
  if (t.last_frame < 0) t.first_frame = -1;
  std::vector<std::pair<int, int>> v(counts.begin(), counts.end());
  std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  for (const auto& [vessel, n] : v) t.of.pixels += n;
  for (size_t i = 0; i < v.size() && i < 3; ++i)
    t.of.vessels.push_back({v[i].first, v[i].second, double(v[i].second) / t.of.pixels});
  return t;
}

}  // namespace
}  // namespace diagnosis_internal

Diagnosis Diagnose(const DiagnosisInput& in) {
  using namespace diagnosis_internal;
  BIFURC_CHECK(in.sweep != nullptr && in.pipeline != nullptr && in.truth != nullptr && in.score != nullptr);
  Diagnosis d;
  d.catalogue = in.catalogue;
  for (const SweepFrame& f : in.sweep->frames) d.frame_numbers.push_back(f.frame);
  const size_t n = in.sweep->frames.size();
  if (!in.labels || in.labels->size() != n) {
    d.note = "no exact labels: nothing can be attributed";
    return d;
  }
  d.diagnosed = true;
  // Attribution of every frame: regions, pieces, detections.
  const bool pieces = in.method_stages && in.masks != nullptr;
  d.frames.reserve(n);
  for (size_t k = 0; k < n; ++k) {
    const cv::Mat mask = in.masks ? (*in.masks)[k] : cv::Mat::zeros((*in.labels)[k].size(), CV_8UC1);
    const ErosionTree* tree = in.trees && in.trees->size() == n ? &(*in.trees)[k] : nullptr;
    const FrameDetections none;
    const FrameDetections& dets =
        in.method_stages && k < in.pipeline->detections.size() ? in.pipeline->detections[k] : none;
    d.frames.push_back(AttributeFrame((*in.labels)[k], mask, tree, dets, in.config, pieces));
  }
  const Context c(in, &d);
  // Tracks at every stage.
  for (const Track& t : c.p.raw_tracks) d.tracking_tracks.push_back(VesselsOf(c, t.id, t.points));
  for (const Track& t : c.p.tracks) d.tracks.push_back(VesselsOf(c, t.id, t.points));
  for (const MergedTrack& m : c.p.merging.merged) d.merged.push_back(VesselsOf(c, m.id, m.points));
  // Each bifurcation's earliest pair.
  const auto& found = c.p.bifurcations.bifurcations;
  for (size_t i = 0; i < found.size(); ++i) {
    std::array<int, 2> v{0, 0};
    double best = std::numeric_limits<double>::infinity();
    for (const BifurcationPair& q : c.p.bifurcations.pairs)
      if (q.group == static_cast<int>(i) && q.a.time_s + q.b.time_s < best) {
        best = q.a.time_s + q.b.time_s;
        v = {c.VesselOf(q.a), c.VesselOf(q.b)};
      }
    d.bifurcation_vessels.push_back(v);
  }
  // The target and every false positive.
  d.target = TrailOf(c);
  for (size_t i = 0; i < in.score->detections.size(); ++i)
    if (in.score->detections[i].truth < 0) d.false_positives.push_back(FalsePositiveOf(c, static_cast<int>(i)));
  // The causes the metrics read.
  for (const std::string& s : TargetStages())
    if (d.target.stage == s) d.causes.target = s;
  for (const FalsePositiveDiagnosis& f : d.false_positives) ++d.causes.false_positives[f.cause];
  d.causes.error = d.target.error;
  return d;
}

}  // namespace bifurc
