// A diagnosis as result.json's `diagnosis`, attribution.csv and a summary line.
#include <cmath>
#include <iomanip>
#include <sstream>

#include "pipeline/core/small_helpers.h"
#include "pipeline/diagnosis/diagnosis_internal.h"

namespace bifurc {

using json = nlohmann::json;
using internal::NumberOrNull;
using diagnosis_internal::Fixed;

namespace {

json VesselsJson(const VesselCatalogue& cat, const Attribution& a) {
  json v = json::array();
  for (const VesselShare& s : a.vessels) v.push_back({{"vessel", cat.Name(s.vessel)}, {"share", s.share}});
  return v;
}

json TrackJson(const VesselCatalogue& cat, const std::vector<int>& frames, const TrackAttribution& t) {
  auto number = [&frames](int k) { return k >= 0 && k < static_cast<int>(frames.size()) ? json(frames[k]) : json(nullptr); };
  return {{"track", t.track},
          {"points", t.of.pixels},
          {"vessel", cat.Name(t.of.vessel())},
          {"share", t.of.share()},
          {"vessels", VesselsJson(cat, t.of)},
          {"first_frame", number(t.first_frame)},
          {"last_frame", number(t.last_frame)}};
}

json ProbeJson(const Probe& p) {
  return {{"key", p.key},
          {"value", p.value},
          {"removes", p.removes},
          {"target_found", p.target_found},
          {"target_error_mm", NumberOrNull(p.target_error_mm)},
          {"false_positives", p.false_positives},
          {"relative_change", p.relative_change}};
}

json ErrorJson(const ErrorParts& e) {
  return {{"pair_time_mm", e.pair_time_mm},       {"segmentation_mm", e.segmentation_mm},
          {"erosion_mm", e.erosion_mm},           {"track_fit_mm", e.track_fit_mm},
          {"pose_mm", e.pose_mm},                 {"label_mm", e.label_mm}};
}

}  // namespace

json DiagnosisJson(const Diagnosis& d) {
  json j;
  j["diagnosed"] = d.diagnosed;
  if (!d.note.empty()) j["note"] = d.note;
  if (!d.diagnosed) return j;
  const VesselCatalogue& cat = d.catalogue;
  const std::vector<int>& fn = d.frame_numbers;
  auto frame = [&fn](int k) { return k >= 0 && k < static_cast<int>(fn.size()) ? json(fn[k]) : json(nullptr); };
  // The target.
  const TargetTrail& t = d.target;
  json target{{"stage", t.stage}, {"why", t.why}, {"tracks", t.tracks}, {"merged_tracks", t.merged},
              {"detection", t.bifurcation >= 0 ? json(t.bifurcation) : json(nullptr)},
              {"nearest_detection_mm", t.nearest_mm >= 0 ? json(t.nearest_mm) : json(nullptr)}};
  json frames = json::array();
  for (const TrailFrame& f : t.frames) {
    json branches = json::array();
    for (const BranchInFrame& b : f.branches)
      branches.push_back({{"vessel", cat.Name(b.vessel)}, {"state", b.state}, {"coverage", b.coverage},
                          {"region_iou", b.region_iou}, {"with", b.with ? json(cat.Name(b.with)) : json(nullptr)},
                          {"detections", b.detections}});
    frames.push_back({{"frame", frame(f.frame)}, {"distance_mm", f.distance_mm}, {"branches", branches},
                      {"lost_at", f.lost_at.empty() ? json(nullptr) : json(f.lost_at)}});
  }
  target["frames"] = frames;
  json fixes = json::array();
  for (const Probe& p : t.fixes) fixes.push_back(ProbeJson(p));
  target["fixes"] = fixes;
  if (t.error) target["error_parts"] = ErrorJson(*t.error);
  j["target"] = target;
  // The false positives.
  json fps = json::array();
  for (const FalsePositiveDiagnosis& f : d.false_positives) {
    json x{{"detection", f.detection},
           {"cause", f.cause},
           {"why", f.why},
           {"vessels", {cat.Name(f.vessels[0]), cat.Name(f.vessels[1])}},
           {"shares", {f.shares[0], f.shares[1]}},
           {"tracks", {f.tracks[0], f.tracks[1]}},
           {"track_vessels", {cat.Name(f.track_vessels[0].of.vessel()), cat.Name(f.track_vessels[1].of.vessel())}},
           {"frames", {frame(f.frames[0]), frame(f.frames[1])}},
           {"merged_track", f.merged_track},
           {"distance_mm", f.distance_mm},
           {"dt_s", f.dt_s}};
    if (!f.structure.empty()) x["structure"] = f.structure;
    if (f.truth >= 0) x["truth_distance_mm"] = f.truth_distance_mm;
    json changes = json::array();
    for (const Probe& p : f.changes) changes.push_back(ProbeJson(p));
    x["changes"] = changes;
    x["smallest_change"] = f.smallest >= 0 ? ProbeJson(f.changes[f.smallest]) : json(nullptr);
    fps.push_back(x);
  }
  j["false_positives"] = fps;
  // The tracks and bifurcations.
  json tracks{{"tracking", json::array()}, {"kept", json::array()}, {"merged", json::array()}};
  for (const TrackAttribution& x : d.tracking_tracks) tracks["tracking"].push_back(TrackJson(cat, fn, x));
  for (const TrackAttribution& x : d.tracks) tracks["kept"].push_back(TrackJson(cat, fn, x));
  for (const TrackAttribution& x : d.merged) tracks["merged"].push_back(TrackJson(cat, fn, x));
  j["tracks"] = tracks;
  json bifs = json::array();
  for (const auto& v : d.bifurcation_vessels) bifs.push_back({cat.Name(v[0]), cat.Name(v[1])});
  j["bifurcation_vessels"] = bifs;
  j["attribution"] = "attribution.csv";
  return j;
}

std::string AttributionCsv(const Diagnosis& d) {
  std::ostringstream os;
  os << std::setprecision(6);
  os << "frame,kind,index,fate,detection,u_px,v_px,radius_px,pixels,vessel,share,vessel2,share2\n";
  const char* fates[] = {"detected", "below_delta_n", "eroded_away"};
  auto tail = [&](const Attribution& a) {
    os << "," << a.pixels << "," << d.catalogue.Name(a.vessel()) << "," << a.share() << ",";
    if (a.vessels.size() > 1) os << d.catalogue.Name(a.vessels[1].vessel) << "," << a.vessels[1].share;
    else os << ",";
    os << "\n";
  };
  for (size_t k = 0; k < d.frames.size(); ++k) {
    const FrameAttribution& f = d.frames[k];
    for (size_t i = 0; i < f.regions.size(); ++i) {
      const cv::Rect& b = f.regions[i].box;
      os << d.frame_numbers[k] << ",region," << i << ",,," << b.x + 0.5 * (b.width - 1) << ","
         << b.y + 0.5 * (b.height - 1) << ",";
      tail(f.regions[i].of);
    }
    for (size_t i = 0; i < f.pieces.size(); ++i) {
      const PieceAttribution& p = f.pieces[i];
      os << d.frame_numbers[k] << ",piece," << i << "," << fates[static_cast<int>(p.fate)] << ","
         << (p.detection >= 0 ? std::to_string(p.detection) : std::string()) << "," << p.mec.u_px << "," << p.mec.v_px
         << "," << p.mec.radius_px;
      tail(p.of);
    }
  }
  return os.str();
}

std::string DiagnosisLine(const Diagnosis& d) {
  if (!d.diagnosed) return "diagnosis: none (" + d.note + ")";
  std::ostringstream os;
  os << "diagnosis: ";
  const TargetTrail& t = d.target;
  if (t.stage == "found") {
    os << "target " << t.why;
    if (t.error) {
      const ErrorParts& e = *t.error;
      os << "; its error from the pair's frames " << Fixed(e.pair_time_mm) << ", segmentation "
         << Fixed(e.segmentation_mm) << ", erosion " << Fixed(e.erosion_mm) << ", track fit " << Fixed(e.track_fit_mm)
         << ", pose " << Fixed(e.pose_mm);
      if (e.label_mm != 0) os << ", label " << Fixed(e.label_mm);
      os << " mm";
    }
  } else if (t.stage == "not_covered") {
    os << "target not covered";
  } else {
    os << "target lost at " << t.stage << ": " << t.why;
    for (const Probe& p : t.fixes)
      if (p.target_found) {
        os << " (found with " << p.key << "=" << p.value << ", " << p.false_positives << " false positive"
           << (p.false_positives == 1 ? "" : "s") << ")";
        break;
      }
  }
  if (!d.false_positives.empty()) {
    os << "; false positives:";
    for (const FalsePositiveDiagnosis& f : d.false_positives) {
      os << " " << f.detection << " " << f.cause << " (" << d.catalogue.Name(f.vessels[0]) << "-"
         << d.catalogue.Name(f.vessels[1]);
      if (f.smallest >= 0) os << "; " << f.changes[f.smallest].key << " " << f.changes[f.smallest].value;
      os << ")";
    }
  }
  return os.str();
}

}  // namespace bifurc
