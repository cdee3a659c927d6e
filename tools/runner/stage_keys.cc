#include "tools/runner/stage_keys.h"

#include <fstream>
#include <iterator>

#include "pipeline/core/check.h"
#include "pipeline/core/hash.h"
#include "pipeline/method/outside_method.h"
#include "pipeline/segmentation/backends.h"
#include "tools/runner/run_options.h"

namespace bifurc {

namespace {

bool RobotPoses(const Scenario& s) { return s.scan.poses == ScanPoses::kRobot; }
bool OutsideMethod(const Scenario& s) { return s.method.backend != MethodBackendKind::kBifurc; }
bool EstimatedCalibration(const Scenario& s) { return s.calibration.scan_calibration != ScanCalibration::kAssumed; }
// An estimated calibration made by a calibration scan run inline (no estimate file).
bool InlineCalibration(const Scenario& s) { return EstimatedCalibration(s) && s.calibration.estimate_file.empty(); }

std::string Exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

// The declarations. Each stage lists what its Make function in runner.cc reads of the
// scenario; the runner passes it nothing else of the scenario that could change its output
// unnoticed (the test StageKeys.* recomputes every stage for every key to check this).
std::vector<StageDeclaration> MakeDeclarations() {
  std::vector<StageDeclaration> d;
  // Anatomy: the drawn trees (seed, phantom), meshed where the scan can image them, and the
  // acoustic scene over them (the wall thickness).
  // v4 (issue 45): the meshes enclose the lumens (coarser away from junctions and thin
  // lumens) and every crossing lies on the implicit surface (docs/phantoms.md).
  d.push_back({Stage::kAnatomy, "anatomy", "v4", {},
               {{"seed", nullptr}, {"phantom", nullptr}, {"ultrasound.vessel_wall_mm", nullptr}},
               {{"mesh_extent",
                 {"scan", "probe"},
                 [](const Scenario& s, const RunOptions&) {
                   const MeshExtent e = ScanMeshExtent(s);
                   return Exact(e.y_min_m) + "," + Exact(e.y_max_m);
                 }}}});
  // Poses: the straight sweep or the MuJoCo scan (robot), on the probe's image grid; with an
  // estimated calibration, the X_PI sweep.yaml declares (from a file, or from a calibration
  // scan of the same robot, faults, probe and synthesizer).
  d.push_back({Stage::kPoses, "poses", "v3", {},
               {{"seed", nullptr},
                {"scan", nullptr},
                {"probe", nullptr},
                {"robot", [](const Scenario& s) { return RobotPoses(s) || InlineCalibration(s); }},
                {"calibration", EstimatedCalibration},
                {"ultrasound", InlineCalibration}},
               {{"calibration_estimate_file",
                 {"calibration.estimate_file"},
                 [](const Scenario& s, const RunOptions&) -> std::string {
                   if (!EstimatedCalibration(s) || s.calibration.estimate_file.empty()) return "";
                   std::ifstream in(s.calibration.estimate_file, std::ios::binary);
                   return std::string(std::istreambuf_iterator<char>(in), {});
                 }}}});
  // Frames: the synthesizer over the anatomy at the poses; which extra images a run keeps.
  // v4 (issue 45): the scatterer table's layout, the attenuation's products, the colour
  // Doppler's per-pixel draws (docs/benchmarks.md, "Third round").
  d.push_back({Stage::kFrames, "frames", "v4", {Stage::kAnatomy, Stage::kPoses},
               {{"seed", nullptr}, {"probe", nullptr}, {"ultrasound", nullptr}},
               {{"kept_images",
                 {},
                 [](const Scenario&, const RunOptions& o) {
                   return std::string(o.keep_envelope ? "e" : "") + (o.keep_native ? "n" : "");
                 }}}});
  // Segmentation: the backend and the keys of its own (pipeline/segmentation/backends.h), the
  // classes the quality is measured against; its model file's bytes.
  StageDeclaration seg{Stage::kSegmentation, "segmentation", "v3", {Stage::kFrames, Stage::kPoses},
                       {{"seed", nullptr}, {"probe", nullptr}, {"segmentation.backend", nullptr},
                        {"segmentation.classes", nullptr}},
                       {}};
  for (const SegmentationBackend& b : SegmentationBackends()) {
    const SegmentationBackendKind kind = b.kind;
    auto active = [kind](const Scenario& s) { return s.segmentation.backend == kind; };
    for (const std::string& key : b.reads) seg.reads.push_back({"segmentation." + key, active});
    if (b.external_inputs)
      seg.values.push_back({b.name + "_external_inputs",
                            {"segmentation"},
                            [kind, f = b.external_inputs](const Scenario& s, const RunOptions&) {
                              return s.segmentation.backend == kind ? f(s.segmentation) : std::string();
                            }});
  }
  // The python backend's function, named by the run's options (a new identity per call).
  seg.values.push_back({"python_segmenter",
                        {"segmentation.backend"},
                        [](const Scenario& s, const RunOptions& o) {
                          return s.segmentation.backend == SegmentationBackendKind::kPython ? o.segmenter_token
                                                                                            : std::string();
                        }});
  d.push_back(std::move(seg));
  // Erosion trees: what erosion computes before delta_s_px is known (pipeline/method/erosion_tree.h).
  d.push_back({Stage::kErosion, "erosion", "v3", {Stage::kSegmentation, Stage::kPoses},
               {{"pipeline.erosion_rule", nullptr},
                {"pipeline.erosion_stop", nullptr},
                {"pipeline.max_erosion_iterations", nullptr}},
               {}});
  // Detections: the walk over the erosion trees with the noise and separation thresholds.
  d.push_back({Stage::kDetection, "detection", "v3", {Stage::kErosion},
               {{"pipeline.delta_s_px", nullptr},
                {"pipeline.delta_n_px", nullptr},
                {"pipeline.erosion_vanishing", nullptr}},
               {}});
  // A method from outside (method.backend command or python): the recorded sweep it is given
  // (the poses, B-mode frames, the segmentation, the recorded force: scan.poses and the straight
  // sweep's modulated force, RecordedForces) and its own keys and files; BIFURC reads nothing here.
  StageDeclaration method{Stage::kMethod, "method", "v1", {Stage::kPoses, Stage::kFrames, Stage::kSegmentation},
                          {{"method.backend", nullptr},
                           {"scan.poses", OutsideMethod},
                           {"ultrasound.realism.enabled", OutsideMethod},
                           {"ultrasound.realism.compression", OutsideMethod}},
                          {{"python_method",
                            {"method.backend"},
                            [](const Scenario& s, const RunOptions& o) {
                              return s.method.backend == MethodBackendKind::kPython ? o.method_token : std::string();
                            }}}};
  for (const MethodBackend& m : MethodBackends()) {
    const MethodBackendKind kind = m.kind;
    auto active = [kind](const Scenario& s) { return s.method.backend == kind; };
    for (const std::string& key : m.reads) method.reads.push_back({"method." + key, active});
    if (m.external_inputs)
      method.values.push_back({m.name + "_external_inputs",
                               {"method"},
                               [kind, f = m.external_inputs](const Scenario& s, const RunOptions&) {
                                 return s.method.backend == kind ? f(s.method) : std::string();
                               }});
  }
  d.push_back(std::move(method));
  // The needle: the plan from BIFURC's result (every pipeline key; the stages it runs on), the
  // site images (rendered and segmented as the sweep's frames are: through the frames and
  // segmentation stages' keys), the scan and robot that execute it, the needle's own keys.
  // v2 (issue 41): robot sweeps check the UR3e at the insertion pose and carry its pose error.
  d.push_back({Stage::kNeedle, "needle", "v2",
               {Stage::kAnatomy, Stage::kPoses, Stage::kFrames, Stage::kSegmentation, Stage::kDetection, Stage::kMethod},
               {{"needle", nullptr},
                {"pipeline", nullptr},
                {"seed", nullptr},
                {"scan", nullptr},
                {"robot", RobotPoses}},
               {{"kept_needle_frames", {}, [](const Scenario&, const RunOptions& o) {
                   return std::string(o.keep_needle_frames ? "f" : "");
                 }}}});
  for (size_t i = 0; i < d.size(); ++i) {
    BIFURC_CHECK_MSG(static_cast<size_t>(d[i].stage) == i, "StageDeclarations: stage " << d[i].name << " out of order");
    for (Stage a : d[i].after) BIFURC_CHECK_MSG(static_cast<size_t>(a) < i, d[i].name << " reads a later stage");
  }
  BIFURC_CHECK(d.size() == kNumStages);
  return d;
}

// `a` and `b` overlap: one is the other or lies under it.
bool Overlap(const std::string& a, const std::string& b) {
  const std::string& shorter = a.size() < b.size() ? a : b;
  const std::string& longer = a.size() < b.size() ? b : a;
  return longer.compare(0, shorter.size(), shorter) == 0 &&
         (longer.size() == shorter.size() || longer[shorter.size()] == '.');
}

}  // namespace

const std::vector<StageDeclaration>& StageDeclarations() {
  static const std::vector<StageDeclaration> kList = MakeDeclarations();
  return kList;
}

const StageDeclaration& DeclarationOf(Stage stage) { return StageDeclarations()[static_cast<size_t>(stage)]; }

std::string StageKeyText(const StageDeclaration& d, const Scenario& s, const RunOptions& o, const StageKeys& upstream) {
  std::string text = d.version + "|" + d.name + "|";
  for (Stage a : d.after) text += DeclarationOf(a).name + "=" + HashHex(upstream[a]) + "|";
  std::vector<std::string> paths;
  for (const StageRead& r : d.reads)
    if (!r.when || r.when(s)) paths.push_back(r.path);
  text += KeyValueText::Of(s, paths);
  for (const StageValue& v : d.values) {
    const std::string t = v.text(s, o);
    if (!t.empty()) text += v.name + "=" + std::to_string(t.size()) + ":" + t + "\n";
  }
  return text;
}

uint64_t KeyOf(Stage stage, const Scenario& s, const RunOptions& o, const StageKeys& upstream) {
  return HashText(StageKeyText(DeclarationOf(stage), s, o, upstream));
}

StageKeys KeysFrom(const Scenario& s, const RunOptions& o, const StageKeys& base, Stage first) {
  StageKeys k = base;
  for (const StageDeclaration& d : StageDeclarations())
    if (d.stage >= first) k[d.stage] = KeyOf(d.stage, s, o, k);
  return k;
}

StageKeys KeysOf(const Scenario& s, const RunOptions& o) { return KeysFrom(s, o, StageKeys{}, Stage::kAnatomy); }
StageKeys KeysOf(const Scenario& s) { return KeysOf(s, RunOptions{}); }

std::vector<Stage> StagesThatMayRead(const std::string& path) {
  std::vector<Stage> out;
  for (const StageDeclaration& d : StageDeclarations()) {
    bool reads = false;
    for (const StageRead& r : d.reads) reads = reads || Overlap(r.path, path);
    for (const StageValue& v : d.values)
      for (const std::string& f : v.from) reads = reads || Overlap(f, path);
    if (reads) out.push_back(d.stage);
  }
  return out;
}

}  // namespace bifurc
