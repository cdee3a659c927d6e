#include "pipeline/method/outside_method.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "pipeline/core/check.h"
#include "pipeline/core/command.h"
#include "pipeline/core/file_io.h"
#include "pipeline/core/image_io.h"
#include "pipeline/core/small_helpers.h"
#include "pipeline/core/strict_json.h"
#include "pipeline/method/lifting.h"

namespace bifurc {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr const char* kKey = "method.command";

// A value as messages show it (NaN and infinities by name: JSON text would say null).
std::string Short(const json& j) {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    return std::isnan(j.get<double>()) ? "NaN" : j.get<double>() > 0 ? "Infinity" : "-Infinity";
  if (j.is_array()) {
    std::string t = "[";
    for (size_t i = 0; i < j.size(); ++i) t += (i ? ", " : "") + Short(j[i]);
    return Printable(t + "]", 60);
  }
  return Printable(j.dump(), 60);
}

// The image planes of a sweep as recorded: X_WP * X_PI per frame.
std::vector<Eigen::Isometry3d> ImagePlanes(const RecordedSweep& sweep) {
  std::vector<Eigen::Isometry3d> planes;
  const Eigen::Isometry3d X_PI = sweep.header.X_PI.ToPose();
  for (const SweepFrame& f : sweep.frames) planes.push_back(f.X_WP * X_PI);
  return planes;
}

// What a predicted point is checked against and placed in: the sweep's image planes and the box
// of their corners.
struct Scene {
  std::vector<Eigen::Isometry3d> planes;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  double width_m = 0, depth_m = 0;

  explicit Scene(const RecordedSweep& sweep) : planes(ImagePlanes(sweep)) {
    width_m = (sweep.header.image_width_px - 1) * sweep.header.pixel_spacing_mm[0] * 1e-3;
    depth_m = (sweep.header.image_height_px - 1) * sweep.header.pixel_spacing_mm[1] * 1e-3;
    for (const Eigen::Isometry3d& X : planes)
      for (double u : {0.0, width_m})
        for (double v : {0.0, depth_m}) {
          const Eigen::Vector3d p = X * Eigen::Vector3d(u, v, 0);
          lo = lo.cwiseMin(p);
          hi = hi.cwiseMax(p);
        }
  }
  bool Contains(const Eigen::Vector3d& p) const {
    const double m = kSceneMarginMm * 1e-3;
    return (p.array() >= lo.array() - m).all() && (p.array() <= hi.array() + m).all();
  }
  // The frame whose image plane passes closest to p.
  size_t Nearest(const Eigen::Vector3d& p) const {
    size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < planes.size(); ++k) {
      const double d = std::abs((planes[k].inverse() * p).z());
      if (d < best_d) best_d = d, best = k;
    }
    return best;
  }
};

// Reads the fields of predictions.json with messages naming the file and the field.
class PredictionsReader {
 public:
  PredictionsReader(std::string name, const RecordedSweep* sweep) : name_(std::move(name)), sweep_(sweep) {
    if (sweep_ != nullptr && !sweep_->frames.empty()) scene_.emplace(*sweep_);
  }

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw InputError(name_ + ": " + key + ": " + what);
  }

  void OnlyFields(const json& obj, const std::string& key, const std::set<std::string>& known) const {
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    for (auto it = obj.begin(); it != obj.end(); ++it)
      if (!known.count(it.key()))
        Fail((key.empty() ? "" : key + ".") + Printable(it.key(), 60),
             "unknown field (" + (key.empty() ? std::string("predictions.json") : key) + " has " + list + ")");
  }

  double Number(const json& j, const std::string& key) const {
    if (j.is_number()) {
      const double v = j.get<double>();
      if (!std::isfinite(v)) Fail(key, "must be a finite number (got " + Short(j) + ")");
      return v;
    }
    Fail(key, "must be a finite number (got " + Short(j) + ")");
  }

  Eigen::Vector3d Point(const json& j, const std::string& key) const {
    if (!j.is_array() || j.size() != 3) Fail(key, "must be a list of 3 numbers, mm in frame W (got " + Short(j) + ")");
    const Eigen::Vector3d p_W =
        Eigen::Vector3d(Number(j[0], key + "[0]"), Number(j[1], key + "[1]"), Number(j[2], key + "[2]")) * 1e-3;
    if (scene_ && !scene_->Contains(p_W)) {
      std::ostringstream os;
      os.precision(4);
      os << "lies outside the scene: more than " << kSceneMarginMm << " mm outside the box of the sweep's image planes ("
         << scene_->lo.x() * 1e3 << ".." << scene_->hi.x() * 1e3 << ", " << scene_->lo.y() * 1e3 << ".."
         << scene_->hi.y() * 1e3 << ", " << scene_->lo.z() * 1e3 << ".." << scene_->hi.z() * 1e3
         << " mm in W; got " << Short(j) << "): positions are millimetres in the frame of frames.csv's poses";
      Fail(key, os.str());
    }
    return p_W;
  }

  Predictions Read(const json& j) const {
    if (!j.is_object()) Fail("(top level)", "must be a JSON object {bifurcations, insertion_point_mm, ...}");
    OnlyFields(j, "", {"method", "bifurcations", "insertion_point_mm", "vessel_centres"});
    Predictions p;
    if (j.contains("method")) {
      if (!j["method"].is_string()) Fail("method", "must be a string (got " + Short(j["method"]) + ")");
      p.method = j["method"].get<std::string>();
    }
    if (!j.contains("bifurcations") || !j["bifurcations"].is_array())
      Fail("bifurcations", "missing or not a list (expected [{position_mm, time_s, confidence}, ...], [] for none)");
    for (size_t i = 0; i < j["bifurcations"].size(); ++i) p.bifurcations.push_back(ReadBifurcation(j["bifurcations"][i], i));
    if (j.contains("insertion_point_mm") && !j["insertion_point_mm"].is_null()) {
      if (p.bifurcations.empty())
        Fail("insertion_point_mm", "given without a bifurcation (it is the insertion point of bifurcations[0], the "
                                   "method's choice)");
      const Eigen::Vector3d q_W = Point(j["insertion_point_mm"], "insertion_point_mm");
      InsertionPoint ins;
      ins.point.p_W = q_W;
      ins.distance_to_bifurcation_mm = (q_W - p.bifurcations[0].position_W).norm() * 1e3;
      if (scene_) {
        const size_t k = scene_->Nearest(q_W);
        ins.point.frame_index = static_cast<int>(k);
        ins.point.time_s = sweep_->frames[k].time_s;
        ins.point.depth_mm = (scene_->planes[k].inverse() * q_W).y() * 1e3;
      }
      p.bifurcations[0].insertion = ins;
    }
    if (j.contains("vessel_centres")) ReadCentres(j["vessel_centres"], &p);
    return p;
  }

 private:
  Bifurcation ReadBifurcation(const json& b, size_t i) const {
    const std::string key = "bifurcations[" + std::to_string(i) + "]";
    if (!b.is_object()) Fail(key, "must be an object {position_mm, time_s, confidence} (got " + Short(b) + ")");
    OnlyFields(b, key, {"position_mm", "time_s", "confidence"});
    if (!b.contains("position_mm")) Fail(key + ".position_mm", "missing (a list of 3 numbers, mm in frame W)");
    Bifurcation x;
    x.merged_track = -1;
    x.source_track_a = x.source_track_b = -1;
    x.position_W = Point(b["position_mm"], key + ".position_mm");
    if (b.contains("time_s")) {
      x.time_s = Number(b["time_s"], key + ".time_s");
    } else if (scene_) {
      x.time_s = sweep_->frames[scene_->Nearest(x.position_W)].time_s;
    } else {
      x.time_s = std::numeric_limits<double>::quiet_NaN();
    }
    if (b.contains("confidence")) x.confidence = Number(b["confidence"], key + ".confidence");
    return x;
  }

  void ReadCentres(const json& c, Predictions* p) const {
    if (!c.is_array()) Fail("vessel_centres", "must be a list of {frame, u_px, v_px, radius_px} (got " + Short(c) + ")");
    std::map<int, size_t> index;  // frame number -> frame index
    if (sweep_ != nullptr) {
      for (size_t k = 0; k < sweep_->frames.size(); ++k) index[sweep_->frames[k].frame] = k;
      p->centres.resize(sweep_->frames.size());
    }
    for (size_t i = 0; i < c.size(); ++i) {
      const std::string key = "vessel_centres[" + std::to_string(i) + "]";
      const json& e = c[i];
      if (!e.is_object()) Fail(key, "must be an object {frame, u_px, v_px, radius_px} (got " + Short(e) + ")");
      OnlyFields(e, key, {"frame", "u_px", "v_px", "radius_px"});
      for (const char* f : {"frame", "u_px", "v_px"})
        if (!e.contains(f)) Fail(key + "." + f, "missing");
      if (!e["frame"].is_number_integer()) Fail(key + ".frame", "must be a frame number of frames.csv (got " + Short(e["frame"]) + ")");
      const int frame = e["frame"].get<int>();
      Detection d;
      d.u_px = Number(e["u_px"], key + ".u_px");
      d.v_px = Number(e["v_px"], key + ".v_px");
      if (e.contains("radius_px")) {
        d.radius_px = Number(e["radius_px"], key + ".radius_px");
        if (!(d.radius_px >= 0)) Fail(key + ".radius_px", "must be >= 0 (got " + Short(e["radius_px"]) + ")");
      }
      if (sweep_ == nullptr) continue;  // scored without the sweep: centres are not scored
      auto it = index.find(frame);
      if (it == index.end()) Fail(key + ".frame", "is not a frame of the sweep (got " + std::to_string(frame) + ")");
      const double w = sweep_->header.image_width_px - 1, h = sweep_->header.image_height_px - 1;
      if (!(d.u_px >= 0 && d.u_px <= w) || !(d.v_px >= 0 && d.v_px <= h))
        Fail(key, "(u_px, v_px) must lie in the " + std::to_string(sweep_->header.image_width_px) + "x" +
                      std::to_string(sweep_->header.image_height_px) + " image (got " + Short(e) + ")");
      p->centres[it->second].detections.push_back(d);
    }
  }

  std::string name_;
  const RecordedSweep* sweep_;
  std::optional<Scene> scene_;
};

std::string FrameName(int frame, const char* ext) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%05d.%s", frame, ext);
  return buf;
}

Predictions RunMethodCommand(const MethodConfig& c, const MethodInput& in) {
  CheckCommandTemplate(c.command, kKey, MethodCommandPlaceholders(), {"IN", "OUT"});
  // The folders go when the method ends, however it ends: messages name the file as
  // $OUT/predictions.json (the folder differs at every run).
  const TempFolder temp("method");
  const std::string& work = temp.path();
  const std::string sweep_dir = work + "/sweep", out_dir = work + "/out";
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw InputError(work + ": cannot make the command's folders: " + ec.message());
  WriteMethodSweep(sweep_dir, in);
  RunCommandOrThrow(c.command, {{"IN", sweep_dir}, {"OUT", out_dir}}, c.command_timeout_s, work, kKey, in.cancel);
  const std::string file = out_dir + "/predictions.json";
  const std::string name = std::string(kKey) + ": $OUT/predictions.json";
  if (const FileProblem problem = CheckRegularFile(file))
    throw InputError(std::string(kKey) + ": " + CommandText(c.command) + " wrote no predictions.json ($OUT/predictions.json: " +
                     problem.reason + ")");
  const std::string text = ReadTextFile(file);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(name + ": empty file (expected predictions: {\"bifurcations\": [...], ...})");
  return ParsePredictions(text, name, &in.sweep);
}

Predictions RunMethodFunction(const MethodConfig&, const MethodInput& in) {
  if (in.external == nullptr || !in.external->run)
    throw InputError("method.backend: python runs a Python function: bifurc.run(..., method=fn) or "
                     "bifurc.suite(..., method=fn); on the command line use method.backend: command");
  return PredictionsFromJson(in.external->run(in), "method " + in.external->name, &in.sweep);
}

std::vector<MethodBackend> MakeMethodBackends() {
  std::vector<MethodBackend> list;
  list.push_back({MethodBackendKind::kBifurc, "bifurc", "BIFURC, this library (docs/pipeline.md)", {}, {}, {}, {}});
  list.push_back({MethodBackendKind::kCommand, "command",
                  "an outside program on the recorded sweep folder $IN, writing $OUT/predictions.json",
                  // Not command_timeout_s: a command that ends in time predicts the same for any timeout.
                  {"command"},
                  [](const MethodConfig& c) {
                    CheckCommandTemplate(c.command, kKey, MethodCommandPlaceholders(), {"IN", "OUT"});
                  },
                  [](const MethodConfig& c) { return CommandInputsText(c.command); }, RunMethodCommand});
  list.push_back({MethodBackendKind::kPython, "python", "a Python function given to bifurc.run(..., method=fn)", {},
                  {}, {}, RunMethodFunction});
  return list;
}

}  // namespace

Predictions ParsePredictions(const std::string& text, const std::string& name, const RecordedSweep* sweep) {
  return PredictionsFromJson(ParseJsonStrict(text, name), name, sweep);
}

Predictions PredictionsFromJson(const json& document, const std::string& name, const RecordedSweep* sweep) {
  return PredictionsReader(name, sweep).Read(document);
}

Predictions ReadPredictions(const std::string& path, const RecordedSweep* sweep) {
  const std::string text = ReadTextFile(path);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(path + ": empty file (expected predictions: {\"bifurcations\": [...], ...})");
  return ParsePredictions(text, path, sweep);
}

json PredictionsJson(const Predictions& p, const RecordedSweep* sweep) {
  json j;
  if (!p.method.empty()) j["method"] = p.method;
  j["bifurcations"] = json::array();
  for (const Bifurcation& b : p.bifurcations) {
    json x = {{"position_mm", internal::PointMmJson(b.position_W)}};
    if (std::isfinite(b.time_s)) x["time_s"] = b.time_s;
    if (b.confidence) x["confidence"] = *b.confidence;
    j["bifurcations"].push_back(x);
  }
  if (!p.bifurcations.empty() && p.bifurcations[0].insertion)
    j["insertion_point_mm"] = internal::PointMmJson(p.bifurcations[0].insertion->point.p_W);
  if (!p.centres.empty() && sweep != nullptr) {
    j["vessel_centres"] = json::array();
    for (size_t k = 0; k < p.centres.size() && k < sweep->frames.size(); ++k)
      for (const Detection& d : p.centres[k].detections)
        j["vessel_centres"].push_back(
            {{"frame", sweep->frames[k].frame}, {"u_px", d.u_px}, {"v_px", d.v_px}, {"radius_px", d.radius_px}});
  }
  return j;
}

const std::vector<MethodBackend>& MethodBackends() {
  static const std::vector<MethodBackend> k = MakeMethodBackends();
  return k;
}

const MethodBackend& MethodBackendOf(MethodBackendKind kind) {
  for (const MethodBackend& m : MethodBackends())
    if (m.kind == kind) return m;
  BIFURC_CHECK_MSG(false, "a method without an entry in MethodBackends()");
}

const std::vector<std::string>& MethodCommandPlaceholders() {
  static const std::vector<std::string> k = {"IN", "OUT"};
  return k;
}

void WriteMethodSweep(const std::string& dir, const MethodInput& in) {
  const fs::path d(dir);
  std::error_code ec;
  fs::create_directories(d / "masks", ec);
  if (!ec && !in.bmode.empty()) fs::create_directories(d / "images", ec);
  if (!ec && !in.doppler.empty()) fs::create_directories(d / "doppler", ec);
  if (ec) throw InputError(dir + ": cannot create the sweep's folders: " + ec.message());
  RecordedSweep sweep = in.sweep;
  sweep.dir = dir;
  for (size_t k = 0; k < sweep.frames.size(); ++k) {
    SweepFrame& row = sweep.frames[k];
    row.mask = "masks/" + FrameName(row.frame, "png");
    WritePng((d / row.mask).string(), in.masks[k]);
    row.image.clear();
    if (k < in.bmode.size()) {
      row.image = "images/" + FrameName(row.frame, "png");
      WritePng((d / row.image).string(), in.bmode[k]);
    }
    row.doppler.clear();
    if (k < in.doppler.size() && !in.doppler[k].empty()) {
      row.doppler = "doppler/" + FrameName(row.frame, "tiff");
      WriteFloatTiff((d / row.doppler).string(), in.doppler[k]);
    }
  }
  WriteSweep(dir, sweep);
}

PipelineResult PipelineResultOf(const RecordedSweep& sweep, const Predictions& p) {
  PipelineResult r;
  r.detections = p.centres;
  r.detections.resize(sweep.frames.size());
  r.lifted = LiftDetections(sweep, r.detections, &r.frames_pose_clamped);
  r.bifurcations.bifurcations = p.bifurcations;
  return r;
}

Predictions RunOutsideMethod(const MethodConfig& c, const MethodInput& in) {
  const MethodBackend& m = MethodBackendOf(c.backend);
  BIFURC_CHECK_MSG(m.run, "RunOutsideMethod: " << m.name << " runs through the runner's own stages");
  return m.run(c, in);
}

const std::vector<std::pair<MethodBackendKind, const char*>>& EnumNames<MethodBackendKind>::Get() {
  static const std::vector<std::pair<MethodBackendKind, const char*>> kNames = [] {
    std::vector<std::pair<MethodBackendKind, const char*>> names;
    for (const MethodBackend& m : MethodBackends()) names.emplace_back(m.kind, m.name.c_str());
    return names;
  }();
  return kNames;
}

}  // namespace bifurc
