#include "pipeline/method/result_io.h"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/file_io.h"
#include "pipeline/core/small_helpers.h"

namespace bifurc {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
using internal::PointMmJson;

void WriteText(const fs::path& path, const std::string& text) { WriteFileAtomic(path.string(), text); }

// Fixed-precision CSV cells.
struct Csv {
  std::ostringstream os;
  Csv() { os << std::setprecision(10); }
  template <typename T>
  Csv& operator<<(const T& v) {
    os << v;
    return *this;
  }
};

std::string DetectionsCsv(const RecordedSweep& sweep, const PipelineResult& r) {
  Csv c;
  c << "frame,time_s,u_px,v_px,radius_px,label,erosion_iterations,converged,x_mm,y_mm,z_mm\n";
  for (size_t i = 0; i < r.detections.size(); ++i) {
    const auto& dets = r.detections[i].detections;
    for (size_t k = 0; k < dets.size(); ++k) {
      const Detection& d = dets[k];
      const Eigen::Vector3d p = r.lifted[i][k].p_W * 1e3;
      c << sweep.frames[i].frame << "," << sweep.frames[i].time_s << "," << d.u_px << "," << d.v_px
        << "," << d.radius_px << "," << d.label << "," << d.erosion_iterations << ","
        << (d.converged ? 1 : 0) << "," << p.x() << "," << p.y() << "," << p.z() << "\n";
    }
  }
  return c.os.str();
}

std::string TracksCsv(const RecordedSweep& sweep, const PipelineResult& r) {
  Csv c;
  c << "track,source_track,frame,time_s,x_mm,y_mm,z_mm,depth_mm,interpolated\n";
  for (const MergedTrack& m : r.merging.merged) {
    for (const TrackPoint& p : m.points) {
      const Eigen::Vector3d x = p.p_W * 1e3;
      c << m.id << "," << p.source_track << "," << sweep.frames[p.frame_index].frame
        << "," << p.time_s << "," << x.x() << "," << x.y() << "," << x.z() << "," << p.depth_mm
        << "," << (p.interpolated ? 1 : 0) << "\n";
    }
  }
  return c.os.str();
}

std::string MergesCsv(const PipelineResult& r) {
  Csv c;
  c << "track_a,track_b,height_diff_mm,height_ok,angle_deg,angle_ok,denominator,parallel,t1_mm,"
       "t2_mm,intersection_x_mm,intersection_y_mm,intersection_z_mm,in_bbox,closest_distance_mm,"
       "closest_value,distance_ok,merged\n";
  for (const MergeTest& t : r.merging.tests) {
    const Eigen::Vector3d m = t.approach.midpoint * 1e3;
    c << t.track_a << "," << t.track_b << "," << t.height_diff_mm << "," << int(t.height_ok) << ","
      << t.angle_deg << "," << int(t.angle_ok) << "," << t.approach.denominator << ","
      << int(t.approach.parallel) << "," << t.approach.t1 * 1e3 << "," << t.approach.t2 * 1e3
      << "," << m.x() << "," << m.y() << "," << m.z() << "," << int(t.in_bbox) << ","
      << t.approach.distance * 1e3 << "," << t.closest_value << "," << int(t.distance_ok) << ","
      << int(t.merged) << "\n";
  }
  return c.os.str();
}

std::string BifurcationsCsv(const RecordedSweep& sweep, const PipelineResult& r) {
  Csv c;
  c << "bifurcation,merged_track,source_a,frame_a,time_a_s,x_a_mm,y_a_mm,z_a_mm,source_b,frame_b,"
       "time_b_s,x_b_mm,y_b_mm,z_b_mm,distance_mm,mid_x_mm,mid_y_mm,mid_z_mm\n";
  for (const BifurcationPair& p : r.bifurcations.pairs) {
    const Eigen::Vector3d a = p.a.p_W * 1e3, b = p.b.p_W * 1e3, m = p.midpoint_W * 1e3;
    c << p.group << "," << p.merged_track << "," << p.a.source_track << ","
      << sweep.frames[p.a.frame_index].frame << "," << p.a.time_s << "," << a.x() << "," << a.y()
      << "," << a.z() << "," << p.b.source_track << "," << sweep.frames[p.b.frame_index].frame
      << "," << p.b.time_s << "," << b.x() << "," << b.y() << "," << b.z() << "," << p.distance_mm
      << "," << m.x() << "," << m.y() << "," << m.z() << "\n";
  }
  return c.os.str();
}
}  // namespace

std::string PipelineResultJson(const RecordedSweep& sweep, const PipelineConfig& config,
                               const PipelineResult& r, const RunInfo& info) {
  return PipelineResultJsonObject(sweep, config, r, info).dump(2) + "\n";
}

json PipelineResultJsonObject(const RecordedSweep& sweep, const PipelineConfig& config,
                              const PipelineResult& r, const RunInfo& info) {
  json j;
  j["bifurc_version"] = info.version;
  j["sweep"] = info.sweep_dir;
  j["preset"] = config.preset;
  j["frames"] = sweep.frames.size();
  json bifs = json::array();
  for (size_t i = 0; i < r.bifurcations.bifurcations.size(); ++i) {
    const Bifurcation& b = r.bifurcations.bifurcations[i];
    json e;
    e["index"] = i;
    e["position_mm"] = PointMmJson(b.position_W);
    e["time_s"] = b.time_s;
    e["merged_track"] = b.merged_track;
    e["source_tracks"] = {b.source_track_a, b.source_track_b};
    e["pair_count"] = b.pair_count;
    if (b.insertion) {
      e["insertion_point"] = {{"position_mm", PointMmJson(b.insertion->point.p_W)},
                              {"time_s", b.insertion->point.time_s},
                              {"frame", sweep.frames[b.insertion->point.frame_index].frame},
                              {"source_track", b.insertion->point.source_track},
                              {"distance_to_bifurcation_mm", b.insertion->distance_to_bifurcation_mm}};
    } else {
      e["insertion_point"] = nullptr;
    }
    bifs.push_back(e);
  }
  j["bifurcations"] = bifs;
  // The primary bifurcation is the earliest (most proximal in a proximal-to-distal scan).
  j["insertion_point"] = bifs.empty() ? json(nullptr) : bifs[0]["insertion_point"];

  int detections = 0, not_converged = 0, noise = 0, segments = 0;
  for (const auto& f : r.detections) {
    detections += static_cast<int>(f.detections.size());
    noise += f.dropped_as_noise;
    segments += f.segments_before_erosion;
    for (const auto& d : f.detections) not_converged += d.converged ? 0 : 1;
  }
  int interpolated = 0;
  for (const auto& t : r.tracks)
    for (const auto& p : t.points) interpolated += p.interpolated ? 1 : 0;
  int merges = 0;
  for (const auto& t : r.merging.tests) merges += t.merged ? 1 : 0;
  j["counts"] = {{"segments", segments},
                 {"detections", detections},
                 {"dropped_as_noise", noise},
                 {"erosion_not_converged", not_converged},
                 {"frames_pose_clamped", r.frames_pose_clamped},
                 {"tracks_started", r.tracking.tracks_started},
                 {"tracks_discarded_short", r.tracking.tracks_discarded_short},
                 {"tracks_discarded_after_denoising", r.tracking.tracks_discarded_denoised},
                 {"tracks_kept", r.tracks.size()},
                 {"gated_assignments", r.tracking.gated_assignments},
                 {"dbscan_outliers_removed", r.tracking.outliers_removed},
                 {"interpolated_points", interpolated},
                 {"merge_edges", merges},
                 {"merged_tracks", r.merging.merged.size()},
                 {"bifurcation_pairs", r.bifurcations.pairs.size()},
                 {"bifurcations", r.bifurcations.bifurcations.size()}};
  // Vessel typing: only when it is on, so that `none` (the paper) writes what it did.
  if (config.vessel_typing != VesselTypingMode::kNone) {
    json tracks = json::array();
    for (const TrackTyping& ty : r.typing)
      tracks.push_back({{"track", ty.track_id},
                        {"type", EnumName(ty.type)},
                        {"truth", EnumName(ty.truth)},
                        {"confidence", ty.confidence},
                        {"frames_with_colour", ty.frames_with_colour},
                        {"colour_fraction", ty.colour_fraction},
                        {"downstream_velocity_m_s", ty.downstream_velocity_m_s},
                        {"pulsation_m_s", ty.pulsation_m_s},
                        {"pulsatility", ty.pulsatility},
                        {"doppler", EnumName(ty.doppler)},
                        {"compression_ratio", ty.compression_ratio},
                        {"force_swing_n", ty.force_swing_n},
                        {"compression", EnumName(ty.compression)},
                        {"split_from", ty.split_from < 0 ? json(nullptr) : json(ty.split_from)}});
    const TypingScore& ts = r.typing_score;
    j["vessel_typing"] = {{"mode", EnumName(config.vessel_typing)},
                          {"tracks_with_truth", ts.tracks},
                          {"typed", ts.typed},
                          {"correct", ts.correct},
                          {"accuracy", ts.accuracy},
                          {"coverage", ts.coverage},
                          {"vein_tracks_left_out", r.vein_tracks.size()},
                          {"tracks", tracks}};
  }
  const StageTimings& t = r.timings;
  j["timings_ms"] = {{"load", info.load_ms},         {"detection", t.detection_ms},
                     {"lifting", t.lifting_ms},       {"tracking", t.tracking_ms},
                     {"denoising", t.denoising_ms},   {"interpolation", t.line_fit_ms},
                     {"merging", t.merging_ms},       {"bifurcation", t.bifurcation_ms},
                     {"pipeline_total", t.total_ms}};
  if (!info.score_json.empty()) j["score"] = json::parse(info.score_json);
  return j;
}

void WritePipelineOutputs(const std::string& dir, const RecordedSweep& sweep,
                          const PipelineConfig& config, const PipelineResult& r,
                          const RunInfo& info) {
  WritePipelineIntermediates(dir, sweep, config, r);
  WriteText(fs::path(dir) / "result.json", PipelineResultJson(sweep, config, r, info));  // last
}

void WritePipelineIntermediates(const std::string& dir, const RecordedSweep& sweep,
                                const PipelineConfig& config, const PipelineResult& r) {
  const fs::path d(dir);
  YAML::Node resolved;
  resolved["pipeline"] = YamlWriter::Write(config);
  WriteText(d / "config.resolved.yaml", EmitYaml(resolved) + "\n");
  WriteText(d / "detections.csv", DetectionsCsv(sweep, r));
  WriteText(d / "tracks.csv", TracksCsv(sweep, r));
  WriteText(d / "merges.csv", MergesCsv(r));
  WriteText(d / "bifurcations.csv", BifurcationsCsv(sweep, r));
}

}  // namespace bifurc
