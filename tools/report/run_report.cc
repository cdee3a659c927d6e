#include "pipeline/scoring/metrics.h"
#include "pipeline/scoring/score_json.h"
#include "tools/report/run_report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/file_io.h"
#include "sim/ultrasound/doppler.h"
#include "pipeline/core/small_helpers.h"
#include "pipeline/segmentation/backends.h"
#include "pipeline/core/pose.h"
#include "pipeline/method/result_io.h"
#include "pipeline/core/command.h"
#include "pipeline/method/outside_method.h"
#include "tools/report/needle_files.h"
#include "tools/runner/anatomy_truth.h"
#include "tools/runner/image_files.h"
#include "tools/runner/stage_make.h"
#include "tools/report/run_figures.h"
#include "tools/report/run_formats.h"

namespace bifurc {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {
std::string FrameName(int k, const char* ext) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%05d.%s", k, ext);
  return buf;
}

using internal::PointMmJson;

using internal::Fixed;

// Robot sweeps: the UR3e at the insertion pose (result.json `needle.robot`; docs/needle.md).
json RobotReachJson(const InsertionReachResult& r) {
  json q = json::array();
  for (double v : r.q_rad) q.push_back(v * 180 / M_PI);
  return {{"checked", r.checked},
          {"reachable", r.reachable},
          {"position_error_mm", r.position_error_mm},
          {"orientation_error_deg", r.orientation_error_deg},
          {"contacts", r.contacts},
          {"joints_at_limit", r.joints_at_limit},
          {"probe_on_skin", r.probe_on_skin},
          {"joints_deg", q}};
}

// Its summary line.
std::string RobotReachSummary(const InsertionReachResult& r) {
  std::ostringstream os;
  os << (r.reachable ? "insertion pose reached within " : "insertion pose NOT REACHABLE: the flange stays ")
     << Fixed(r.position_error_mm, 3) << " mm / " << Fixed(r.orientation_error_deg, 3) << " deg";
  if (r.joints_at_limit.empty()) {
    os << ", joints within limits";
  } else {
    os << ", at a joint limit:";
    for (const std::string& j : r.joints_at_limit) os << " " << j;
  }
  if (r.contacts.empty()) {
    os << ", no contact with the leg";
  } else {
    os << ", CONTACT:";
    for (const std::string& c : r.contacts) os << " " << c;
  }
  if (!r.probe_on_skin) os << ", the probe OFF the skin";
  return os.str();
}

// The needle in result.json (docs/needle.md): the plan as the robot believed it, the needle as
// executed, and its outcome.
json NeedleJson(const NeedleStage& n, const NeedleOutcome& o) {
  json plan = {{"sent", n.plan.sent}};
  if (!n.plan.sent) plan["not_sent"] = n.plan.not_sent;
  if (n.plan.sent) {
    plan["bifurcation"] = n.plan.bifurcation;
    plan["insertion_point_mm"] = internal::PointMmJson(n.plan.insertion_W);
    plan["target_mm"] = internal::PointMmJson(n.plan.target_W);
    plan["entry_mm"] = internal::PointMmJson(n.plan.entry_W);
    plan["target_depth_mm"] = n.plan.target_depth_m * 1e3;
    plan["advance_mm"] = n.plan.advance_m * 1e3;
    plan["artery_area_px"] = n.plan.artery_area_px;
    plan["moved_lateral_mm"] = n.plan.moved_lateral_mm;
  }
  json j = {{"plan", plan}, {"sent", o.sent}};
  if (n.robot.checked) j["robot"] = RobotReachJson(n.robot);
  if (!o.sent) return j;
  auto mm_or_null = [](double m) { return std::isfinite(m) ? json(m * 1e3) : json(nullptr); };
  j["executed"] = {{"entry_mm", internal::PointMmJson(o.entry_W)},
                   {"direction", json::array({o.direction_W.x(), o.direction_W.y(), o.direction_W.z()})},
                   {"advance_mm", o.advance_m * 1e3},
                   {"depth_error_mm", n.depth_error_m * 1e3},
                   {"tip_mm", internal::PointMmJson(o.tip_W)},
                   {"hit_bone", o.hit_bone}};
  j["lumens_entered"] = o.lumens_entered;
  j["grazed"] = o.grazed;
  j["artery_punctured"] = o.artery_punctured;
  if (o.artery_punctured) {
    j["punctured_artery"] = o.punctured_artery;
    j["puncture_mm"] = internal::PointMmJson(o.puncture_W);
    j["puncture_to_carina_mm"] = mm_or_null(o.puncture_to_carina_m);
    j["puncture_to_cranial_limit_mm"] = mm_or_null(o.puncture_to_cranial_limit_m);
  }
  j["cranial_limit"] = {{"kind", o.cranial_limit}, {"cranial_of_carina_mm", o.cranial_limit_m * 1e3}};
  j["over_femoral_head"] = o.over_femoral_head ? json(*o.over_femoral_head) : json(nullptr);
  j["tip_in_lumen"] = o.tip_in_lumen;
  j["back_wall_crossed"] = o.back_wall_crossed;
  j["back_wall_overshoot_mm"] = o.back_wall_overshoot_m * 1e3;
  j["vein_crossed"] = o.vein_crossed;
  j["other_vessel_crossed"] = o.other_vessel_crossed;
  j["outcome"] = {{"cannulation_success", o.cannulation_success}, {"low_stick", o.low_stick},
                  {"high_stick", o.high_stick}, {"needle_miss", o.needle_miss}};
  return j;
}

// The needle's summary line.
std::string NeedleSummary(const NeedleOutcome& o) {
  if (!o.sent) return "not sent (" + o.not_sent + ")";
  std::ostringstream os;
  os << (o.cannulation_success ? o.punctured_artery + " cannulated" : o.low_stick ? "LOW STICK" : o.high_stick ? "HIGH STICK"
                                                   : o.needle_miss ? "MISSED the artery" : "NOT a clean cannulation");
  if (o.artery_punctured) {
    os << ": " << o.punctured_artery << " punctured ";
    if (std::isfinite(o.puncture_to_carina_m))
      os << Fixed(std::abs(o.puncture_to_carina_m) * 1e3) << " mm "
         << (o.puncture_to_carina_m >= 0 ? "cranial of" : "below") << " the carina";
    if (o.over_femoral_head) os << (*o.over_femoral_head ? ", over the femoral head" : ", NOT over the femoral head");
  }
  if (!o.lumens_entered.empty()) {
    os << "; lumens entered:";
    for (const std::string& l : o.lumens_entered) os << " " << l;
  }
  if (o.vein_crossed) os << "; VEIN crossed";
  if (o.back_wall_crossed) os << "; BACK WALL crossed by " << Fixed(o.back_wall_overshoot_m * 1e3) << " mm";
  if (o.hit_bone) os << "; stopped on bone";
  os << "; advance " << Fixed(o.advance_m * 1e3) << " mm";
  return os.str();
}


std::string SegmentationCsv(const RunResult& r) {
  std::ostringstream os;
  os << "frame,time_s,iou,dice\n";
  const SegmentationQuality& q = r.segmentation->quality;
  for (size_t k = 0; k < q.iou.size(); ++k)
    os << r.poses->sweep.frames[k].frame << "," << r.poses->sweep.frames[k].time_s << "," << q.iou[k] << ","
       << q.dice[k] << "\n";
  return os.str();
}
}  // namespace


void WriteRunSweep(const std::string& dir, const RunResult& r, const SweepFiles& files) {
  BIFURC_CHECK(r.frames != nullptr);
  BIFURC_CHECK(!files.segmentation || r.segmentation != nullptr);
  const fs::path d(dir);
  std::error_code ec;
  for (const auto& [on, sub] : {std::pair<bool, const char*>{files.images, "images"}, {files.masks, "masks"},
                                {files.segmentation, "segmentation"}, {files.envelope, "envelope"},
                                {files.native, "native"}, {files.doppler && !r.frames->doppler.empty(), "doppler"}})
    if (on) {
      fs::create_directories(d / sub, ec);
      if (ec) throw InputError((d / sub).string() + ": cannot create directory: " + ec.message());
    }
  RecordedSweep sweep = r.poses->sweep;
  sweep.dir = dir;
  std::vector<SweepFrame> true_rows;
  const FrameStage& fr = *r.frames;
  const std::vector<double> forces = RecordedForces(r.scenario, *r.poses);
  for (size_t k = 0; k < sweep.frames.size(); ++k) {
    SweepFrame& row = sweep.frames[k];
    if (k < forces.size()) row.force_n = forces[k];
    const int n = row.frame;
    if (files.images) {
      row.image = "images/" + FrameName(n, "png");
      WritePng8((d / row.image).string(), fr.bmode[k]);
    }
    if (files.masks) {
      row.mask = "masks/" + FrameName(n, "png");
      WritePng16((d / row.mask).string(), fr.labels[k]);
    }
    if (files.segmentation) {
      row.mask = "segmentation/" + FrameName(n, "png");
      WritePng8((d / row.mask).string(), r.segmentation->output.masks[k]);
    }
    if (files.envelope && !fr.envelope.empty())
      WriteTiffFloat((d / "envelope" / FrameName(n, "tiff")).string(), fr.envelope[k]);
    if (files.native && !fr.native.empty()) WritePng8((d / "native" / FrameName(n, "png")).string(), fr.native[k]);
    if (files.doppler && !fr.doppler.empty()) {
      row.doppler = "doppler/" + FrameName(n, "tiff");
      WriteTiffFloat((d / row.doppler).string(), fr.doppler[k]);
      const ProbeGeometry g = MakeProbeGeometry(r.scenario.probe);
      WritePng8((d / "doppler" / (FrameName(n, "") + "overlay.png")).string(),
                DopplerOverlay(fr.bmode[k], fr.doppler[k], NyquistVelocity(r.scenario.ultrasound.doppler, g)));
    }
    SweepFrame truth = row;
    truth.X_WP = r.poses->X_WI[k];
    true_rows.push_back(truth);
  }
  WriteSweep(dir, sweep);
  WriteFramesCsv((d / "true_poses.csv").string(), true_rows);
  if (!r.poses->leg_rows.empty()) {
    std::vector<SweepFrame> legs = r.poses->leg_rows;
    for (size_t k = 0; k < legs.size() && k < sweep.frames.size(); ++k) {
      legs[k].image = sweep.frames[k].image;
      legs[k].mask = sweep.frames[k].mask;
    }
    WriteFramesCsv((d / "leg_poses.csv").string(), legs);
  }
  WriteFileAtomic((d / "ground_truth.json").string(), RunGroundTruthJson(r).dump(2) + "\n");
  if (files.plus || files.slicer)
    WriteRunFormats(dir, r, SequenceContent{files.images, files.masks, files.segmentation},
                    SequenceFormats{files.plus, files.slicer});
}

json MethodJson(const RunResult& r) {
  const MethodConfig& m = r.scenario.method;
  json j = {{"backend", EnumName(m.backend)}, {"predictions", "predictions.json"}};
  if (m.backend == MethodBackendKind::kBifurc) j["preset"] = r.scenario.pipeline.preset;
  if (m.backend == MethodBackendKind::kCommand) j["command"] = m.command;
  if (r.method != nullptr) {
    if (!r.method->function.empty()) j["function"] = r.method->function;
    j["name"] = r.method->predictions.method;
  }
  return j;
}

Predictions RunPredictions(const RunResult& r) {
  if (r.method != nullptr) return r.method->predictions;
  Predictions p;
  p.method = "BIFURC (pipeline preset " + r.scenario.pipeline.preset + ")";
  p.bifurcations = r.pipeline.bifurcations.bifurcations;
  return p;
}

json RunResultJson(const RunResult& r, const std::string& scenario_file) {
  const Scenario& s = r.scenario;
  json j;
  j["command"] = "run";
  j["bifurc_version"] = "0.1.0";
  j["scenario_file"] = scenario_file;
  j["metrics"] = RunMetricsJson(r.score, &r.segmentation->quality);
  json timing;
  json cached = json::array();
  for (const StageTime& t : r.timing) {
    timing[t.stage] = t.seconds;
    if (t.cached) cached.push_back(t.stage);
  }
  timing["total"] = r.total_seconds;
  j["timing_s"] = timing;
  j["cached_stages"] = cached;
  // Detections: where BIFURC put them, and how they were scored.
  const json score = ScoreJson(r.score, r.truth, s.scoring);
  json dets = json::array();
  const auto& found = r.pipeline.bifurcations.bifurcations;
  for (size_t i = 0; i < found.size(); ++i) {
    json d = score["detections"][i];
    d["position_mm"] = PointMmJson(found[i].position_W);
    d["time_s"] = found[i].time_s;
    d["insertion_point_mm"] = found[i].insertion ? PointMmJson(found[i].insertion->point.p_W) : json(nullptr);
    if (found[i].confidence) d["confidence"] = *found[i].confidence;
    dets.push_back(d);
  }
  j["detections"] = dets;
  j["score"] = score;
  j["ground_truth"] = TruthToJson(r.truth);
  j["segmentation"] = {{"backend", EnumName(s.segmentation.backend)},
                       {"classes", EnumName(s.segmentation.classes)},
                       {"target_iou", nullptr},
                       {"degraded_strength", r.segmentation->output.degraded_strength},
                       {"mean_iou", r.segmentation->quality.mean_iou},
                       {"mean_dice", r.segmentation->quality.mean_dice},
                       {"per_frame", "segmentation.csv"}};
  // What the backend adds (its target IoU, its model): pipeline/segmentation/backends.h.
  const SegmentationBackend& backend = SegmentationBackendOf(s.segmentation.backend);
  if (backend.describe) backend.describe(s.segmentation, r.segmentation->output, &j["segmentation"]);
  j["method"] = MethodJson(r);
  if (r.method == nullptr) {  // BIFURC's pipeline; an outside method's is its predictions
    RunInfo info;
    info.sweep_dir = "(in memory)";
    json pipeline = PipelineResultJsonObject(r.poses->sweep, s.pipeline, r.pipeline, info);
    j["pipeline"] = {{"preset", pipeline["preset"]}, {"counts", pipeline["counts"]},
                     {"timings_ms", pipeline["timings_ms"]}, {"bifurcations", pipeline["bifurcations"]}};
    // Vessel typing: only when pipeline.vessel_typing is on.
    if (pipeline.contains("vessel_typing")) {
      j["pipeline"]["vessel_typing"] = pipeline["vessel_typing"];
    }
  }
  // Why it failed (docs/diagnosis.md).
  if (r.diagnosis) j["diagnosis"] = DiagnosisJson(*r.diagnosis);
  j["frames"] = r.poses->sweep.frames.size();
  if (!r.poses->scan_stats.is_null()) j["scan"] = r.poses->scan_stats;
  if (r.needle && r.score.needle) j["needle"] = NeedleJson(*r.needle, *r.score.needle);
  const StageKeys keys = KeysOf(s);
  j["stage_keys"] = {{"anatomy", HashHex(keys[Stage::kAnatomy])}, {"poses", HashHex(r.poses->key)},
                     {"frames", HashHex(r.frames->key)}, {"segmentation", HashHex(r.segmentation->key)}};
  if (r.detection) j["stage_keys"]["detection"] = HashHex(r.detection->key);
  if (r.method) j["stage_keys"]["method"] = HashHex(r.method->key);
  if (r.needle) j["stage_keys"]["needle"] = HashHex(r.needle->key);
  j["resolved_scenario"] = ScenarioToYaml(s);
  return j;
}

namespace {
// Why an insertion range is empty, for the summary.
std::string EmptyRangeReason(const InsertionRange& range) {
  const std::string near = Fixed(range.requested_m[0] * 1e3, 0) + " mm";
  if (range.clipped_by == "ligament")
    return "the " + range.vessel + " reaches the inguinal ligament less than " + near + " above the carina";
  if (range.clipped_by == "sweep")
    return "the sweep does not image the " + range.vessel + " " + near + " above the carina (the range is " +
           "marked on the sweep: scoring.insertion_clip scanned)";
  return "the " + range.vessel + " ends less than " + near + " above the carina";
}

// What shortened a range, for the summary ("" when nothing did).
std::string ClippedNote(const InsertionRange& range) {
  if (!range.clipped) return "";
  if (range.clipped_by == "ligament") return " (clipped at the inguinal ligament)";
  if (range.clipped_by == "sweep") return " (clipped where the sweep begins)";
  return " (clipped where the " + range.vessel + " ends)";
}
}  // namespace

std::string RunSummary(const RunResult& r, const std::string& scenario_file) {
  const Scenario& s = r.scenario;
  const Score& sc = r.score;
  std::ostringstream os;
  os << "bifurc run " << scenario_file << ": " << EnumName(s.phantom.preset) << " anatomy, seed " << s.seed
     << "; " << EnumName(s.scan.poses) << " sweep, " << r.poses->sweep.frames.size() << " frames; "
     << EnumName(s.segmentation.backend) << " segmentation; ";
  if (r.method == nullptr) {
    os << "pipeline " << s.pipeline.preset << "\n";
  } else {
    os << "method " << EnumName(s.method.backend);
    if (s.method.backend == MethodBackendKind::kCommand) os << " " << CommandText(s.method.command);
    if (!r.method->function.empty()) os << " " << r.method->function;
    if (!r.method->predictions.method.empty()) os << " (" << Printable(r.method->predictions.method, 60) << ")";
    os << "\n";
  }
  // The target.
  os << "  target " << r.truth.target << ": ";
  if (!sc.target_covered) {
    os << "not covered by the sweep";
  } else if (sc.target_found) {
    os << "found, " << Fixed(sc.target_error_mm) << " mm from the carina (" << Fixed(sc.junction_error_mm)
       << " mm from the centreline junction)";
  } else {
    os << "MISSED";
  }
  os << "\n";
  // Detections.
  os << "  detections: " << sc.detections.size() << " (" << sc.true_positives << " true, "
     << sc.false_positives << " false positive" << (sc.false_positives == 1 ? "" : "s") << "); missed:";
  std::string missed, uncovered;
  for (const TruthOutcome& t : sc.truth) {
    if (!t.covered) uncovered += " " + t.name;
    else if (t.detection < 0) missed += " " + t.name;
  }
  os << (missed.empty() ? " none" : missed);
  if (!uncovered.empty()) os << "; not covered by the sweep:" << uncovered;
  os << "\n";
  const auto& found = r.pipeline.bifurcations.bifurcations;
  for (size_t i = 0; i < found.size(); ++i) {
    const Eigen::Vector3d p = found[i].position_W * 1e3;
    os << "    " << i << ": (" << Fixed(p.x()) << ", " << Fixed(p.y()) << ", " << Fixed(p.z()) << ") mm, t = "
       << Fixed(found[i].time_s, 2) << " s: ";
    const DetectionOutcome& d = sc.detections[i];
    if (d.truth >= 0)
      os << r.truth.bifurcations[d.truth].name << ", " << Fixed(d.error_to_carina_mm) << " mm from its carina";
    else
      os << "false positive (no true carina within " << Fixed(s.scoring.match_tolerance_mm, 0) << " mm)";
    os << "\n";
  }
  // The insertion point.
  const InsertionRange& range = sc.insertion_range;
  os << "  insertion point: ";
  if (!range.available) {
    os << "the insertion range is empty (insertion_range_empty): " << EmptyRangeReason(range);
    if (sc.insertion) os << "; the point lies " << Fixed(sc.insertion->cranial_distance_mm) << " mm cranial";
  } else if (!sc.insertion) {
    os << "none (no detection with a cranial track point)";
  } else {
    os << (sc.insertion->hit ? "inside" : "OUTSIDE") << " the range " << Fixed(range.requested_m[0] * 1e3, 0)
       << "-" << Fixed(range.far_m * 1e3, 0) << " mm cranial of the carina" << ClippedNote(range) << "; "
       << Fixed(sc.insertion->distance_to_centreline_mm) << " mm from its centreline (lumen radius "
       << Fixed(sc.insertion->lumen_radius_mm) << " mm), " << Fixed(sc.insertion->cranial_distance_mm)
       << " mm cranial";
    if (!sc.insertion->hit) os << ", " << Fixed(sc.insertion->distance_to_range_mm) << " mm from the range";
  }
  os << "\n";
  os << "  segmentation: mean IoU " << Fixed(r.segmentation->quality.mean_iou, 3) << ", Dice "
     << Fixed(r.segmentation->quality.mean_dice, 3);
  if (s.segmentation.backend == SegmentationBackendKind::kDegraded)  // the backend's own target
    os << " (target " << Fixed(s.segmentation.target_iou, 3) << ", strength "
       << Fixed(r.segmentation->output.degraded_strength, 3) << ")";
  os << "\n";
  os << "  success (target found, no false positive): " << (sc.success ? "yes" : "NO") << "\n";
  if (sc.needle) os << "  needle: " << NeedleSummary(*sc.needle) << "\n";
  if (sc.needle && sc.needle->robot.checked) os << "  robot: " << RobotReachSummary(sc.needle->robot) << "\n";
  if (r.diagnosis) os << "  " << DiagnosisLine(*r.diagnosis) << "\n";
  os << "  time:";
  for (const StageTime& t : r.timing)
    os << " " << t.stage << " " << (t.cached ? std::string("cached") : Fixed(t.seconds, 3) + " s") << ",";
  os << " total " << Fixed(r.total_seconds, 2) << " s\n";
  return os.str();
}

ReportFigures WriteRunReport(const std::string& dir, const RunResult& r, const std::string& scenario_file,
                             const ReportOptions& options, TracksFigure* tracks) {
  PrepareOutputDir(dir);
  const fs::path d(dir);
  WriteFileAtomic((d / "scenario.resolved.yaml").string(), ScenarioToYaml(r.scenario));
  WriteFileAtomic((d / "ground_truth.json").string(), RunGroundTruthJson(r).dump(2) + "\n");
  WritePipelineIntermediates(dir, r.poses->sweep, r.scenario.pipeline, r.pipeline);
  WriteFileAtomic((d / "segmentation.csv").string(), SegmentationCsv(r));
  // The method's predictions in the form of an outside method's (bifurc score reads them).
  WriteFileAtomic((d / "predictions.json").string(), PredictionsJson(RunPredictions(r), &r.poses->sweep).dump(2) + "\n");
  if (r.diagnosis && r.diagnosis->diagnosed)
    WriteFileAtomic((d / "attribution.csv").string(), AttributionCsv(*r.diagnosis));
  if (options.save_sweep) WriteRunSweep((d / "sweep").string(), r, options.files);
  ReportFigures figures;
  if (options.figures) figures = WriteRunFigures(dir, r, tracks);
  json result = RunResultJson(r, scenario_file);
  if (options.save_needle && result.contains("needle")) result["needle"]["frames"] = report::WriteNeedleFrames(dir, r);
  result["figures"] = {{"tracks", figures.tracks.empty() ? json(nullptr) : json(figures.tracks)},
                       {"frames", figures.frames.empty() ? json(nullptr) : json(figures.frames)}};
  if (!figures.note.empty()) result["figures"]["note"] = figures.note;
  std::string summary = RunSummary(r, scenario_file);
  if (!figures.tracks.empty()) summary += "  figures: " + figures.tracks + ", " + figures.frames + "\n";
  if (!figures.note.empty()) summary += "  figures: " + figures.note + "\n";
  WriteFileAtomic((d / "summary.txt").string(), summary);
  WriteFileAtomic((d / "result.json").string(), result.dump(2) + "\n");  // last
  return figures;
}

}  // namespace bifurc
